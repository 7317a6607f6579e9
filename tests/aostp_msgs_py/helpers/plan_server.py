"""Helper process: a PlanTrajectory server whose answer is derived from the request.

Prints "ready" once the service exists, answers until SIGINT/SIGTERM, then exits 0.
The derivation is ``expected_trajectory`` in test_plan_service_multi_process.py.
"""

from __future__ import annotations

import os
import sys

import rclpy
from rclpy.executors import ExternalShutdownException

from aostp_msgs.msg import SplineTrajectory
from aostp_msgs.srv import PlanTrajectory


def answer(request: PlanTrajectory.Request, response: PlanTrajectory.Response,
           ) -> PlanTrajectory.Response:
    """Fill ``response`` from ``request`` (a stand-in for the planner)."""
    t = response.trajectory
    t.tag_number = f"tag-{request.scenario}-{request.stage}"
    t.trajectory_id = 1000 + request.stage
    t.stage = request.stage
    t.scenario = request.scenario
    t.start_time.sec = int(request.start_time_s)
    t.start_time.nanosec = int(round((request.start_time_s % 1.0) * 1e9))
    t.start_path_parameter = request.start_path_parameter
    t.duration_s = 1.5 - request.start_time_s
    t.knots = [0.0] * 5 + [0.5] + [1.0] * 5
    t.beta_coefficients = [request.start_beta] * 6
    angles = list(request.target_joint_angles) or [0.0, 0.0, 0.0]
    t.theta1_coefficients = [angles[0]] * 6
    t.theta2_coefficients = [angles[1]] * 6
    t.theta3_coefficients = [angles[2]] * 6
    t.mass_mean_kg = request.mass_mean_kg
    t.mass_stddev_kg = request.mass_stddev_kg
    t.distribution = request.distribution
    t.method = SplineTrajectory.SOLVE if request.stage == 0 else SplineTrajectory.ORDER1
    t.verified = True
    t.check_points = len(request.start_state_theta) + 100
    response.success = True
    response.message = f"echo of stage {request.stage}"
    return response


def main() -> int:
    """Serve /planner/plan until interrupted."""
    rclpy.init(domain_id=int(os.environ["ROS_DOMAIN_ID"]))
    node = rclpy.create_node("plan_server")
    node.create_service(PlanTrajectory, sys.argv[1] if len(sys.argv) > 1 else "/planner/plan",
                        answer)
    print("ready", flush=True)
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
