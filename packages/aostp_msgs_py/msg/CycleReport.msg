# The result of one bag's handling cycle. Published once per bag on /cell/cycle_report.

# manual_cause: why the bag went to manual handling (CAUSE_NONE: it was moved)
uint8 CAUSE_NONE=0                 # the bag was moved (no manual handling)
uint8 CAUSE_OVER_LIMIT=1           # the planner refused it: BSM weight above the cell's limit
uint8 CAUSE_PLANNER_REFUSED=2      # the planner said manual handling for another reason
uint8 CAUSE_NO_REFERENCE=3         # no stage-0 reference in time (the system was late, or a node failed)
uint8 CAUSE_REFERENCE_REJECTED=4   # the controller's own check rejected the reference
uint8 CAUSE_PROTECTIVE_STOP=5      # a protective stop during the motion
uint8 CAUSE_DEADLINE_MISSED=6      # enforced wall deadlines: the planner answered after the real-time deadline

# stage1_outcome: what happened at t_1 (scenarios 5, 6)
uint8 STAGE1_NONE=0                # no stage 1 in this scenario, or the bag did not reach t_1
uint8 STAGE1_APPLIED=1             # the stage-1 reference took over at t_1
uint8 STAGE1_NO_CORRECTION=2       # the planner said no correction is coming (e.g. a bad estimate)
uint8 STAGE1_LATE=3                # no decision by t_1: kept stage 0 (the system was late)
uint8 STAGE1_REJECTED=4            # the controller's check rejected the stage-1 reference
uint8 STAGE1_DEADLINE_MISSED=5     # enforced wall deadlines: the answer missed the real-time deadline
uint8 STAGE1_NODE_RESTARTED=6      # a node the correction needs restarted during the motion

std_msgs/Header header                 # stamp: publication time (end of the cycle)
string tag_number                      # 10-digit bag tag number
uint8 scenario                         # scenario 1..8 the cell ran in (8: the mixed flight)
float64 true_mass_kg                   # true bag mass in the simulation, kg (NaN if unknown)
float64 known_mass_mean_kg             # mass mean the final trajectory was planned for, kg
float64 known_mass_stddev_kg           # mass standard deviation it was planned for, kg
string knowledge                       # what the planner knew, e.g. "bsm weight", "estimate at t_1"
uint8 mass_information                 # PlannerVerdict.MASS_* of the final trajectory (stage 0 or the applied stage 1)
uint8 target_information               # PlannerVerdict.TARGET_* of the final trajectory
uint8 stage0_mass_information          # PlannerVerdict.MASS_* of the stage-0 answer
float64 stage0_latency_s               # wall time the planner took for the stage-0 decision, s (NaN: none)
uint8 method                           # method of the final trajectory, SplineTrajectory.ORDER0..
float64 motion_time_s                  # time of the loaded motion t_f - t_0, s
float64 cycle_time_s                   # time of the whole cycle incl. drop-off and return, s
# The cycle's time budget per phase, s: cycle_time_s = pickup_dwell_s + reference_wait_s +
# motion_time_s + drop_dwell_s + return_wait_s + return_time_s. A phase the bag did not reach
# is 0; the phase it ended in (manual handling, protective stop) lasts until the report.
float64 pickup_dwell_s                 # strapping at the pick-up point (AT_PICKUP to the end of the dwell), s
float64 reference_wait_s               # end of the dwell to the motion start t_0 (waiting for the stage-0 reference), s
float64 drop_dwell_s                   # cutting the straps at the drop-off point, s
float64 return_wait_s                  # end of the drop dwell to the start of the return (waiting for the return from the bag's target), s
float64 return_time_s                  # the empty return to theta_0, s
float64[3] control_effort              # per joint, integral of u_i^2 dt over the motion, V^2 s
float64 control_effort_total           # sum of control_effort, V^2 s
float64[3] final_position_error_rad    # theta_i(t_f) - theta_i target per joint, rad
float64 peak_torque_ratio              # max over joints and time of |tau| / tau_max, 1
bool late_correction                   # true if the stage-1 trajectory arrived too late
bool protective_stop                   # true if a protective stop happened
bool manual_handling                   # true if the bag went to manual handling
uint8 manual_cause                     # one of CAUSE_*
uint8 stage1_outcome                   # one of STAGE1_*
string[] anomalies                     # anything unexpected, one short sentence each
