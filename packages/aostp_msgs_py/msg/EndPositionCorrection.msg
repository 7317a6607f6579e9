# A corrected end (drop-off) position measured by the vision system. Published on
# /vision/end_position.

uint8 BEFORE_START=0   # correction known before the motion starts (at t_0)
uint8 MID_MOTION=1     # correction arrives during the motion (at t_1)
uint8 CONFIRMED_BEFORE_START=2  # measured before t_0: the free place is the nominal one (no correction)
uint8 CONFIRMED_MID_MOTION=3    # measured during the motion: the place has not moved (no correction)

std_msgs/Header header             # stamp: time of the measurement; frame_id: robot base frame
string tag_number                  # 10-digit bag tag number the correction belongs to
geometry_msgs/Point target_point   # corrected target point in the robot base frame, m
float64[3] joint_target            # joint angles theta_1..theta_3 reaching target_point, rad
uint8 applies                      # one of BEFORE_START, MID_MOTION, CONFIRMED_*
bool reachable                     # false if target_point is outside the workspace or limits
string reason                      # why it is not reachable; empty when reachable
