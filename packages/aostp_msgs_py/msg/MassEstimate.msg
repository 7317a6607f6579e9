# The payload-mass estimate of the bag in the gripper, from the recursive least-squares
# estimator on joint torques. Published on /estimator/mass (at t_1 - delta).

std_msgs/Header header                  # stamp: publication time
string tag_number                       # 10-digit bag tag number of the carried bag
float64 mean_kg                         # estimated bag mass, kg
float64 standard_error_kg               # standard error of mean_kg, kg
builtin_interfaces/Time estimate_time   # time the estimate refers to (t_1)
float64 elapsed_since_t0_s              # estimate_time - t_0 (start of the motion), s
uint32 sample_count                     # number of joint-state samples used
bool valid                              # false if the estimator could not give an estimate
