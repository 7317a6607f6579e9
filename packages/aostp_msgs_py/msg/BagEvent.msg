# A handling event of one bag in the cell. Published on /cell/bag_event by the controller.

uint8 AT_PICKUP=0         # the bag is at the pick-up position, the motion can be planned
uint8 PICKED=1            # the gripper holds the bag, the motion starts (t_0)
uint8 DROPPED=2           # the bag was released at the drop-off position (t_f)
uint8 MANUAL_HANDLING=3   # the bag was rejected to manual handling
uint8 PROTECTIVE_STOP=4   # the robot stopped because a limit was exceeded

std_msgs/Header header            # stamp: publication time
string tag_number                 # 10-digit bag tag number
uint8 event                       # one of the constants above
builtin_interfaces/Time stamp     # time the event happened
string reason                     # free text, e.g. why the bag went to manual handling
