# Periodic status of the planner node. Published on /planner/status.

std_msgs/Header header     # stamp: publication time
uint8 scenario             # scenario 1..8 the planner runs in (8: the mixed flight)
string mode                # operating mode, e.g. "database", "solve", "starting"
bool database_loaded       # true if the trajectory database is loaded
uint64 lookups             # number of database lookups since start
uint64 solves              # number of online NLP solves since start
uint64 fallbacks           # number of fallback answers since start
float64 latency_p50_s      # median planning latency since start, s
float64 latency_p99_s      # 99th percentile planning latency since start, s
uint8 last_method          # method of the last answer, SplineTrajectory.ORDER0..
uint32 bsms_planned        # BSMs planned so far (scenario 1: solved at arrival; others: read)
string message             # human-readable state, empty when all is well
