# A planned motion of the robot as B-splines over the path parameter s in [0, 1]
# (dissertation: path theta(s) and velocity profile beta(s) = (ds/dt)^2).
# Published on /planner/reference; the PlanTrajectory service answers with one.

# stage
uint8 STAGE_0=0        # decided at t_0 (start of the motion)
uint8 STAGE_1=1        # correction from t_1 on (after the mass estimate or vision correction)
uint8 STAGE_RETURN=2   # empty return motion after the drop-off

# method: how the trajectory was obtained
uint8 ORDER0=0                       # database lookup, nearest grid point (order 0)
uint8 ORDER1=1                       # database lookup with first-order sensitivity correction
uint8 SOLVE=2                        # online NLP solve (CasADi/IPOPT)
uint8 FALLBACK_KEEP_PREVIOUS=3       # no valid correction: keep the previous trajectory
uint8 FALLBACK_REFERENCE=4           # fall back to the reference (nominal) trajectory
uint8 NEIGHBOUR=5                    # solution of a neighbouring grid point, verified
uint8 APPROXIMATE_IN_SINGULARITY=6   # approximation near a sensitivity singularity
uint8 CACHED_SOLVE=7                 # result of an earlier online solve, from the cache

std_msgs/Header header                 # stamp: publication time
string tag_number                      # 10-digit bag tag number; empty for the empty return
uint64 trajectory_id                   # unique id of this trajectory within a planner run
uint8 stage                            # one of STAGE_*
uint8 scenario                         # scenario 1..8 the planner ran in (8: the mixed flight)
builtin_interfaces/Time start_time     # time t_j at which the trajectory starts (t_0 or t_1)
float64 start_path_parameter           # path parameter s_j at start_time, 1 (0 at stage 0)
float64 duration_s                     # motion time from start_time to the end, t_f - t_j, s
float64[] knots                        # B-spline knot vector over s, 1 (non-decreasing)
uint8 spline_order 5                   # B-spline order (degree + 1)
float64[] beta_coefficients            # B-spline coefficients of beta(s) = (ds/dt)^2, 1/s^2
float64[] theta1_coefficients          # B-spline coefficients of joint 1 path theta_1(s), rad
float64[] theta2_coefficients          # B-spline coefficients of joint 2 path theta_2(s), rad
float64[] theta3_coefficients          # B-spline coefficients of joint 3 path theta_3(s), rad
float64 mass_mean_kg                   # nominal payload mass distribution: mean, kg
float64 mass_stddev_kg                 # nominal payload mass distribution: std. deviation, kg
uint8 distribution                     # MassDistribution.NORMAL or MassDistribution.UNIFORM
uint8 method                           # one of the method constants above
bool verified                          # true if checked against all limits on the check grid
float64 max_violation                  # largest limit violation on the check grid, relative (0 = none)
float64 peak_torque_ratio              # max over joints and check points of |tau| / tau_max, 1
float64 objective                      # value of the NLP objective, 1
float64 energy                         # control effort, sum over joints of integral u^2 dt, V^2 s
uint32 check_points                    # number of points of the verification check grid
