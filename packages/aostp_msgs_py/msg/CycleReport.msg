# The result of one bag's handling cycle. Published once per bag on /cell/cycle_report.

std_msgs/Header header                 # stamp: publication time (end of the cycle)
string tag_number                      # 10-digit bag tag number
uint8 scenario                         # scenario 1..7 the cell ran in
float64 true_mass_kg                   # true bag mass in the simulation, kg (NaN if unknown)
float64 known_mass_mean_kg             # mass mean the final trajectory was planned for, kg
float64 known_mass_stddev_kg           # mass standard deviation it was planned for, kg
string knowledge                       # what the planner knew, e.g. "bsm weight", "estimate at t_1"
uint8 method                           # method of the final trajectory, SplineTrajectory.ORDER0..
float64 motion_time_s                  # time of the loaded motion t_f - t_0, s
float64 cycle_time_s                   # time of the whole cycle incl. drop-off and return, s
float64[3] control_effort              # per joint, integral of u_i^2 dt over the motion, V^2 s
float64 control_effort_total           # sum of control_effort, V^2 s
float64[3] final_position_error_rad    # theta_i(t_f) - theta_i target per joint, rad
float64 peak_torque_ratio              # max over joints and time of |tau| / tau_max, 1
bool late_correction                   # true if the stage-1 trajectory arrived too late
bool protective_stop                   # true if a protective stop happened
bool manual_handling                   # true if the bag went to manual handling
string[] anomalies                     # anything unexpected, one short sentence each
