"""Vision node: corrections before the motion (scenario 7), mid-motion (scenario 6), faults."""

from __future__ import annotations

import math
import time

import numpy as np
import pytest
from ros_fixtures import spin_until

pytest.importorskip("rclpy")

from aostp_planner import topics  # noqa: E402
from aostp_planner.config import default_config  # noqa: E402
from aostp_planner.model.kinematics import tcp_position  # noqa: E402

TAG = "0220000042"


def _setup(make_node, ros_context, ros_executor, **params):
    from rclpy.parameter import Parameter

    from aostp_msgs.msg import BagEvent, EndPositionCorrection
    from baggage_cell_sim.vision_node import VisionNode

    probe = make_node("vision_probe")
    got: list = []
    probe.create_subscription(EndPositionCorrection, topics.END_POSITION, got.append,
                              topics.end_position_qos())
    pub = probe.create_publisher(BagEvent, topics.BAG_EVENT, topics.bag_event_qos())
    node = VisionNode(context=ros_context,
                      parameter_overrides=[Parameter(k, value=v) for k, v in params.items()])
    ros_executor.add_node(node)
    assert spin_until(ros_executor, lambda: pub.get_subscription_count() > 0, 5.0)

    def event(code: int) -> None:
        msg = BagEvent(tag_number=TAG, event=code)
        msg.stamp = node.get_clock().now().to_msg()
        pub.publish(msg)

    return node, got, event


def test_scenario_7_correction_at_pickup(make_node, ros_context, ros_executor):
    node, got, event = _setup(make_node, ros_context, ros_executor, scenario=7, seed=5)
    try:
        event(1)                                 # PICKED: nothing in scenario 7
        event(0)                                 # AT_PICKUP
        assert spin_until(ros_executor, lambda: len(got) == 1, 5.0)
        c = got[0]
        assert c.tag_number == TAG and c.reachable and c.applies == c.BEFORE_START
        config = default_config()
        q = np.asarray(c.joint_target)
        assert np.all(np.abs(q - np.asarray(config.problem.nominal.theta_f)) <= 0.005 + 1e-9)
        point = np.asarray(tcp_position(config.robot, q)).ravel()
        assert np.allclose(point, [c.target_point.x, c.target_point.y, c.target_point.z],
                           atol=1e-9)
    finally:
        node.destroy_node()


def test_scenario_6_correction_after_t0(make_node, ros_context, ros_executor):
    node, got, event = _setup(make_node, ros_context, ros_executor, scenario=6, offset_s=0.1)
    try:
        event(0)
        started = time.monotonic()
        event(1)                                 # PICKED at t_0 = now
        assert spin_until(ros_executor, lambda: len(got) == 1, 5.0)
        assert time.monotonic() - started >= 0.09
        assert got[0].applies == got[0].MID_MOTION and got[0].reachable
    finally:
        node.destroy_node()


@pytest.mark.parametrize("fault, words", [("nan", "finite"), ("unreachable", "unreachable")])
def test_faults_reported_unreachable(make_node, ros_context, ros_executor, fault, words):
    node, got, event = _setup(make_node, ros_context, ros_executor, scenario=7, fault=fault)
    try:
        event(0)
        assert spin_until(ros_executor, lambda: len(got) == 1, 5.0)
        c = got[0]
        assert not c.reachable and words in c.reason
        assert all(math.isnan(v) for v in c.joint_target)
    finally:
        node.destroy_node()


def test_bad_box_refused(ros_context):
    from rclpy.parameter import Parameter

    from aostp_planner.node_params import ParameterError
    from baggage_cell_sim.vision_node import VisionNode

    with pytest.raises(ParameterError, match="box_rad"):
        VisionNode(context=ros_context, parameter_overrides=[
            Parameter("box_rad", value=[0.005, 0.005])])
