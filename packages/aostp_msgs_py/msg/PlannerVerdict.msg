# The planner's decision for one bag and stage: the typed answer the controller (the clock
# master in sim time) and the launcher act on. Published on /planner/verdict once per decision;
# a re-sent request (the same tag and stage) gets the same verdict again. PlannerStatus.message
# and /diagnostics carry the same decision as prose for people only.

# verdict
uint8 REFERENCE=0        # a verified reference was published on /planner/reference (trajectory_id)
uint8 NO_CORRECTION=1    # stage 1: no correction is coming; the controller keeps stage 0
uint8 MANUAL_HANDLING=2  # stage 0: no reference is coming; the bag goes to manual handling
uint8 REFUSED=3          # a /planner/plan request was refused (tag_number empty)

# cause: why the answer is not the scenario's normal one (CAUSE_NONE for a normal answer)
uint8 CAUSE_NONE=0                # the normal answer of the scenario
uint8 CAUSE_OVER_LIMIT=1          # the bag's BSM weight is above the cell's payload limit
uint8 CAUSE_INPUT_REJECTED=2      # the input (estimate, correction, request) failed its checks
uint8 CAUSE_INPUT_MISSING=3       # no input came (estimate or correction); lockstep: wall timeout
uint8 CAUSE_INPUT_LATE=4          # the input was stamped after its deadline (estimate after t_1)
uint8 CAUSE_NO_VERIFIED_ANSWER=5  # neither lookup nor solve gave a verified answer: fallback
uint8 CAUSE_NOT_FINISHED=6        # real time: planning had not finished by its deadline

# mass_information: what the answer knew about the bag's mass (every scenario fills it)
uint8 MASS_PRIOR=0                # nothing about this bag: the categories' prior (theta_0R)
uint8 MASS_BSM_EARLY=1            # the bag's BSM weight, solved when the BSM arrived
uint8 MASS_BSM_AT_PICKUP=2        # the bag's BSM weight, known only shortly before the pick-up
uint8 MASS_FLIGHT_DISTRIBUTION=3  # the flight's distribution (mean and spread), known early
uint8 MASS_FLIGHT_STATISTICS=4    # the flight's running statistics from the check-in weights
uint8 MASS_ESTIMATE=5             # the online estimate at t_1 (stage 1)
uint8 MASS_SERVICE_REQUEST=6      # the distribution a PlanTrajectory request named

# target_information: where the answer's end position came from
uint8 TARGET_NOMINAL=0            # the cell's nominal drop-off position
uint8 TARGET_VISION_BEFORE_T0=1   # the vision system's correction before the motion
uint8 TARGET_VISION_MID_MOTION=2  # the vision system's correction between t_0 and t_1
uint8 TARGET_REQUEST=3            # the target a PlanTrajectory request named

std_msgs/Header header                 # stamp: ROS time of the decision (sim time in sim-time runs)
string tag_number                      # 10-digit bag tag number; empty for a refused request
uint8 stage                            # SplineTrajectory.STAGE_0 or STAGE_1
uint8 verdict                          # one of the verdict constants above
uint8 cause                            # one of CAUSE_*
uint8 method                           # SplineTrajectory method constant of the answer
uint64 trajectory_id                   # REFERENCE: id of the published SplineTrajectory, else 0
builtin_interfaces/Time start_time     # REFERENCE: start time t_j of the reference
float64 mass_mean_kg                   # distribution the answer was planned for: mean, kg
float64 mass_stddev_kg                 # and standard deviation, kg
uint8 mass_information                 # one of MASS_*: what was known about the mass
uint8 target_information               # one of TARGET_*: where the end position came from
float64 wall_latency_s                 # wall time from receiving the triggering input to this decision, s
float64 wall_budget_s                  # real-time budget of the decision (stage 0: the pick-up dwell; stage 1: t_0 + t_1 - input stamp), s; NaN: none
bool deadline_missed                   # wall_latency_s > wall_budget_s: a real cell would not have had it in time
string reason                          # human-readable reason (never parsed)
