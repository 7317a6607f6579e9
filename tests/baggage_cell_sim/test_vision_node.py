"""Vision node: corrections before the motion (scenario 7), mid-motion (scenario 6), faults,
readiness on /cell/node_ready, re-sent events answered idempotently (docs/lockstep.md)."""

from __future__ import annotations

import math
import time

import numpy as np
import pytest
from ros_fixtures import node_ready_log, spin_until

pytest.importorskip("rclpy")

from aostp_common import topics  # noqa: E402
from aostp_planner.config import default_config  # noqa: E402
from aostp_planner.model.kinematics import tcp_position  # noqa: E402

TAG = "0220000042"
TAG_2 = "0220000043"
TAG_3 = "0220000044"
BOX_RAD = (0.005, 0.005, 0.005)
NODE_NAME = "aostp_vision"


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

    def event(code: int, tag: str = TAG) -> None:
        msg = BagEvent(tag_number=tag, event=code)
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

    from aostp_common.node_params import ParameterError
    from baggage_cell_sim.vision_node import VisionNode

    with pytest.raises(ParameterError, match="box_rad"):
        VisionNode(context=ros_context, parameter_overrides=[
            Parameter("box_rad", value=[0.005, 0.005])])


def _draws(seed: int, n: int) -> list:
    """The joint targets of the first ``n`` corrections of a model seeded ``seed`` (a run in
    which every bag's event came once)."""
    from baggage_cell_sim.vision import VisionModel

    model = VisionModel(default_config(), BOX_RAD, seed)
    return [model.next().joint_target for _ in range(n)]


def test_readiness_starting_until_bag_events_matched(make_node, ros_context, ros_executor):
    from aostp_msgs.msg import BagEvent, NodeReady
    from baggage_cell_sim.vision_node import VisionNode

    probe = make_node("vision_ready_probe")
    mine = node_ready_log(probe, NODE_NAME)
    node = VisionNode(context=ros_context)
    ros_executor.add_node(node)
    try:
        assert spin_until(ros_executor, lambda: mine(), 10.0)
        assert mine()[0].state == NodeReady.STARTING and topics.BAG_EVENT in mine()[0].reason
        probe.create_publisher(BagEvent, topics.BAG_EVENT, topics.bag_event_qos())
        assert spin_until(ros_executor, lambda: mine()[-1].state == NodeReady.READY, 10.0)
        assert mine()[-1].reason == ""
        assert {m.instance_id for m in mine()} == {node.announcer.instance_id}
    finally:
        node.destroy_node()


def test_scenario_7_resent_at_pickup_same_correction_no_new_draw(make_node, ros_context,
                                                                 ros_executor):
    node, got, event = _setup(make_node, ros_context, ros_executor, scenario=7, seed=5,
                              faults="3:nan")
    try:
        event(0, TAG)
        assert spin_until(ros_executor, lambda: len(got) == 1, 5.0)
        event(0, TAG)                            # re-sent by the controller while it waits
        event(0, TAG_2)
        event(0, TAG_3)                          # bag 3 (the re-send is no bag): the NaN fault
        assert spin_until(ros_executor, lambda: len(got) == 4, 5.0)
        assert [c.tag_number for c in got] == [TAG, TAG, TAG_2, TAG_3]
        assert got[1] == got[0]                  # the cached message, stamp included
        first, second = _draws(5, 2)
        assert not np.allclose(first, second)
        assert np.allclose(got[0].joint_target, first, rtol=0.0, atol=1e-12)
        assert np.allclose(got[2].joint_target, second, rtol=0.0, atol=1e-12)
        assert got[2].reachable and not got[3].reachable and "finite" in got[3].reason
    finally:
        node.destroy_node()


def test_scenario_6_resent_picked_pending_ignored(ros_context):
    """A PICKED re-sent while its correction is pending schedules nothing new (called
    directly: the node's own clock, which no /clock advances, holds the due time off)."""
    from rclpy.parameter import Parameter

    from aostp_msgs.msg import BagEvent
    from baggage_cell_sim.vision_node import VisionNode

    node = VisionNode(context=ros_context, parameter_overrides=[
        Parameter("scenario", value=6), Parameter("seed", value=3),
        Parameter("offset_s", value=0.1), Parameter("use_sim_time", value=True)])
    try:
        picked = BagEvent(tag_number=TAG, event=BagEvent.PICKED)
        picked.stamp.sec = 10
        node._on_event(picked)
        node._on_event(picked)                   # re-sent while pending: ignored
        assert node.pending == [(10.1, TAG)]
        assert not node.answers                  # sim time 0 < 10.1: nothing published yet
    finally:
        node.destroy_node()


def test_scenario_6_resent_picked_answered_with_the_same_correction(make_node, ros_context,
                                                                    ros_executor):
    """Every answer to a bag's (re-sent) PICKED is its one correction; the next bag gets the
    model's next draw. How many answers the first bag gets depends on whether its re-send
    came while the correction was pending (ignored) or after it (repeated): both are right."""
    node, got, event = _setup(make_node, ros_context, ros_executor, scenario=6, seed=3,
                              offset_s=0.1)
    try:
        event(0, TAG)
        event(1, TAG)
        event(1, TAG)                            # re-sent: pending (ignored) or repeated
        assert spin_until(ros_executor, lambda: len(got) >= 1, 5.0)
        event(1, TAG)                            # re-sent after the correction: the same again
        assert spin_until(ros_executor, lambda: len(got) >= 2, 5.0)
        event(0, TAG_2)
        event(1, TAG_2)
        assert spin_until(ros_executor, lambda: any(c.tag_number == TAG_2 for c in got), 5.0)
        tags = [c.tag_number for c in got]
        assert tags[-1] == TAG_2 and set(tags[:-1]) == {TAG} and len(tags) in (3, 4)
        assert all(c == got[0] for c in got[:-1])
        first, second = _draws(3, 2)
        assert np.allclose(got[0].joint_target, first, rtol=0.0, atol=1e-12)
        assert np.allclose(got[-1].joint_target, second, rtol=0.0, atol=1e-12)
    finally:
        node.destroy_node()


def test_scenario_6_correction_when_the_clock_already_stands_past_its_due_time(
        make_node, ros_context, ros_executor):
    """Lockstep: the clock may stand still at t_1 - delta before the node handles PICKED; the
    sim-time timer then never fires again, so the correction must go out at once, stamped
    with its due time t_0 + offset."""
    from rosgraph_msgs.msg import Clock

    from aostp_common.stamps import s_to_stamp, stamp_to_s
    from aostp_msgs.msg import BagEvent

    node, got, _ = _setup(make_node, ros_context, ros_executor, scenario=6, offset_s=0.1,
                          use_sim_time=True)
    try:
        probe = make_node("vision_clock_probe")
        clock = probe.create_publisher(Clock, topics.CLOCK, topics.clock_qos())
        events = probe.create_publisher(BagEvent, topics.BAG_EVENT, topics.bag_event_qos())
        assert spin_until(ros_executor, lambda: clock.get_subscription_count() > 0
                          and events.get_subscription_count() > 0, 5.0)
        clock.publish(Clock(clock=s_to_stamp(100.184)))          # stands still from here on
        assert spin_until(ros_executor,
                          lambda: node.get_clock().now().nanoseconds >= 100_184_000_000, 5.0)
        ros_executor.spin_once(timeout_sec=0.1)                   # the timer saw the jump
        picked = BagEvent(tag_number=TAG, event=BagEvent.PICKED, stamp=s_to_stamp(100.0))
        picked.header.stamp = picked.stamp
        events.publish(picked)
        assert spin_until(ros_executor, lambda: len(got) == 1, 5.0)
        assert got[0].applies == got[0].MID_MOTION
        assert abs(stamp_to_s(got[0].header.stamp) - 100.1) < 1e-9
    finally:
        node.destroy_node()


def test_scenario_8_every_bag_measured_twice_per_its_vision_case(
        make_node, ros_context, ros_executor):
    """The mixed flight: per bag a measurement at AT_PICKUP and one at t_0 + offset; the bag's
    vision case (seed 6: none, before_t0, mid_motion) says which one corrects; confirmations
    carry theta_f; re-sent events get the earlier messages again, with no new draw."""
    from rosgraph_msgs.msg import Clock

    from aostp_common.stamps import s_to_stamp, stamp_to_s
    from aostp_msgs.msg import BagEvent, EndPositionCorrection
    from baggage_cell_sim.flights import default_checkin_config
    from baggage_cell_sim.mixed_flight import VisionCase, mixed_bag

    E = EndPositionCorrection
    shares = default_checkin_config().mixed_flight
    cases = [mixed_bag(6, n, shares).vision for n in (1, 2, 3)]
    assert cases == [VisionCase.NONE, VisionCase.BEFORE_T0, VisionCase.MID_MOTION]
    node, got, _ = _setup(make_node, ros_context, ros_executor, scenario=8, seed=6,
                          offset_s=0.1, use_sim_time=True)
    try:
        probe = make_node("vision_mixed_probe")
        clock = probe.create_publisher(Clock, topics.CLOCK, topics.clock_qos())
        events = probe.create_publisher(BagEvent, topics.BAG_EVENT, topics.bag_event_qos())
        assert spin_until(ros_executor, lambda: clock.get_subscription_count() > 0
                          and events.get_subscription_count() > 0, 5.0)
        clock.publish(Clock(clock=s_to_stamp(500.0)))    # past every due time: at once
        assert spin_until(ros_executor,
                          lambda: node.get_clock().now().nanoseconds >= 500_000_000_000, 5.0)

        def send(code: int, tag: str, t: float) -> None:
            msg = BagEvent(tag_number=tag, event=code, stamp=s_to_stamp(t))
            msg.header.stamp = msg.stamp
            events.publish(msg)

        tags = (TAG, TAG_2, TAG_3)
        for k, tag in enumerate(tags):
            send(BagEvent.AT_PICKUP, tag, 100.0 * (k + 1))
            assert spin_until(ros_executor, lambda n=2 * k + 1: len(got) == n, 5.0)
            send(BagEvent.PICKED, tag, 100.0 * (k + 1) + 1.0)
            assert spin_until(ros_executor, lambda n=2 * k + 2: len(got) == n, 5.0)
        assert [m.tag_number for m in got] == [t for t in tags for _ in (0, 1)]
        assert [m.applies for m in got] == [
            E.CONFIRMED_BEFORE_START, E.CONFIRMED_MID_MOTION,     # none
            E.BEFORE_START, E.CONFIRMED_MID_MOTION,               # before_t0
            E.CONFIRMED_BEFORE_START, E.MID_MOTION]               # mid_motion
        assert all(m.reachable for m in got)
        theta_f = np.asarray(default_config().problem.nominal.theta_f)
        for m in got:
            q = np.asarray(m.joint_target)
            if m.applies in (E.CONFIRMED_BEFORE_START, E.CONFIRMED_MID_MOTION):
                assert np.array_equal(q, theta_f)
            else:
                assert np.any(q != theta_f) and np.all(np.abs(q - theta_f) <= 0.005 + 1e-9)
        # the mid-motion measurement is stamped with its due time t_0 + offset
        assert abs(stamp_to_s(got[5].header.stamp) - 301.1) < 1e-9
        draws = node.model.count
        assert draws == 2                                  # one per correction
        send(BagEvent.AT_PICKUP, TAG_2, 200.0)             # re-sent: the same answers again
        send(BagEvent.PICKED, TAG_3, 301.0)
        assert spin_until(ros_executor, lambda: len(got) == 8, 5.0)
        assert [got[6], got[7]] == [got[2], got[5]] and node.model.count == draws
    finally:
        node.destroy_node()


def test_scenario_8_mixed_shares_parameter(make_node, ros_context, ros_executor):
    """``mixed_shares`` overrides checkin.yaml's shares: every bag moved mid motion; a bad
    text is refused naming the parameter."""
    from rclpy.parameter import Parameter

    from aostp_common.node_params import ParameterError
    from baggage_cell_sim.vision_node import VisionNode

    with pytest.raises(ParameterError, match="mixed_shares"):
        VisionNode(context=ros_context, parameter_overrides=[
            Parameter("scenario", value=8), Parameter("mixed_shares", value="1,0,0/1,1,0")])
    node, got, event = _setup(make_node, ros_context, ros_executor, scenario=8, offset_s=0.0,
                              mixed_shares="1,0,0/0,0,1")
    try:
        event(0)
        event(1)
        assert spin_until(ros_executor, lambda: len(got) == 2, 5.0)
        assert [m.applies for m in got] == [got[0].CONFIRMED_BEFORE_START, got[0].MID_MOTION]
    finally:
        node.destroy_node()


def test_scenario_8_bag_number_from_the_truths_after_a_restart(make_node, ros_context,
                                                                ros_executor):
    """Scenario 8: STARTING until a truth arrived; an instance that starts before bag 3 (a
    restart) takes the bag number from /sim/bag_truth, not from the AT_PICKUPs it saw: seed
    6's bag 3 moves mid motion (bag 1, which a count from 1 would give, moves never)."""
    from aostp_msgs.msg import BagTruth, NodeReady

    probe = make_node("vision_truth_probe")
    mine = node_ready_log(probe, NODE_NAME)
    node, got, event = _setup(make_node, ros_context, ros_executor, scenario=8, seed=6,
                              offset_s=0.0)
    try:
        assert spin_until(ros_executor, lambda: mine(), 10.0)
        assert mine()[-1].state == NodeReady.STARTING and topics.BAG_TRUTH in mine()[-1].reason
        truth = probe.create_publisher(BagTruth, topics.BAG_TRUTH, topics.bag_truth_qos())
        for tag in (TAG, TAG_2, TAG_3):
            truth.publish(BagTruth(tag_number=tag, true_mass_kg=7.0))
        assert spin_until(ros_executor, lambda: len(node.truth_number) == 3, 5.0)
        assert spin_until(ros_executor, lambda: mine()[-1].state == NodeReady.READY, 10.0)
        event(0, TAG_3)
        event(1, TAG_3)
        assert spin_until(ros_executor, lambda: len(got) == 2, 5.0)
        assert [m.applies for m in got] == [got[0].CONFIRMED_BEFORE_START, got[0].MID_MOTION]
    finally:
        node.destroy_node()
