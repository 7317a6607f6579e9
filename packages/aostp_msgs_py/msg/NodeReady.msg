# Readiness and liveness of one node of the cell. Published on /cell/node_ready (reliable,
# transient local) when the node starts, on every change, and every heartbeat_period_s of wall
# time. The controller holds the bag intake until every node a bag needs is READY and live
# (heard within a few heartbeat periods); a restarted process has a new instance_id.

uint8 STARTING=0   # the process runs but cannot act yet (loading, discovery); reason says what it waits for
uint8 READY=1      # its inputs are matched and its work can start (database loaded, solver warm)
uint8 STOPPING=2   # shutting down

std_msgs/Header header       # stamp: ROS time of publication
string node_name             # ROS node name, e.g. "aostp_planner"
uint64 instance_id           # unique per process start; a restart has a new one
uint8 state                  # one of the constants above
string reason                # what it still waits for (STARTING), empty when READY
float64 heartbeat_period_s   # wall time between periodic messages, s
