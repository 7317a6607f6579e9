"""Estimator node: mass estimate at t_1 - delta from simulated joint states (the controller's
own runtime, measured states), NaN samples ignored; flight statistics published on change;
readiness on /cell/node_ready; re-sent events answered idempotently (docs/lockstep.md); the
``late`` fault's stamp."""

from __future__ import annotations

import math
from functools import lru_cache

import pytest
from cell_probes import solved_stage0
from ros_fixtures import node_ready_log, spin_until

pytest.importorskip("rclpy")

from aostp_common import topics  # noqa: E402

TAG = "0220000011"
OTHER_TAG = "0220000012"
TRUE_MASS = 10.5
NODE_NAME = "aostp_estimator"


@lru_cache(maxsize=1)
def _simulated_motion():
    """PICKED time and the joint samples of the first 0.25 s of a motion (CellRuntime)."""
    from cell_probes import reference_msg

    from aostp_planner.config import default_config
    from aostp_planner.return_motion import plan_return
    from baggage_cell_sim.cell_runtime import CellRuntime
    from baggage_cell_sim.cycle import load_cell_config

    config = default_config()
    rt = CellRuntime(cell=load_cell_config(), config=config,
                     return_trajectory=plan_return(config).trajectory, scenario=5, t_start=50.0,
                     seed=4)
    rt.enqueue(TAG, TRUE_MASS)
    t0 = None
    samples = []
    while t0 is None or rt.now < t0 + 0.25:
        events, new, _ = rt.step()
        for e in events:
            if e.code == 0:
                rt.offer_reference(reference_msg(solved_stage0(), TAG, e.t + 1.25))
            if e.code == 1:
                t0 = e.t
        samples += new
    return t0, [s for s in samples if s.t >= t0 - 0.05]


def _start(make_node, ros_context, ros_executor, **params):
    """Probe (estimates, joint-state and event publishers) and a matched estimator node."""
    from rclpy.parameter import Parameter
    from sensor_msgs.msg import JointState

    from aostp_estimator.estimator_node import EstimatorNode
    from aostp_msgs.msg import BagEvent, MassEstimate

    probe = make_node("estimator_probe")
    got: list = []
    probe.create_subscription(MassEstimate, topics.MASS_ESTIMATE, got.append,
                              topics.mass_estimate_qos())
    js = probe.create_publisher(JointState, topics.JOINT_STATES, topics.joint_states_qos())
    ev = probe.create_publisher(BagEvent, topics.BAG_EVENT, topics.bag_event_qos())
    node = EstimatorNode(context=ros_context,
                         parameter_overrides=[Parameter(k, value=v) for k, v in params.items()])
    ros_executor.add_node(node)
    assert spin_until(ros_executor, lambda: js.get_subscription_count() > 0
                      and ev.get_subscription_count() > 0, 5.0)
    return node, got, js, ev


def _event(ev, tag: str, code: int, t: float) -> None:
    from cell_probes import to_time

    from aostp_msgs.msg import BagEvent

    ev.publish(BagEvent(tag_number=tag, event=code, stamp=to_time(t)))


def _publish_samples(executor, js, samples) -> None:
    """The samples as JointStates, stamped with their sim time; spins between them."""
    from cell_probes import to_time
    from sensor_msgs.msg import JointState

    for s in samples:
        msg = JointState(name=list(topics.JOINT_NAMES), position=s.q.tolist(),
                         velocity=s.qd.tolist(), effort=s.tau.tolist())
        msg.header.stamp = to_time(s.t)
        js.publish(msg)
        for _ in range(3):
            executor.spin_once(timeout_sec=0.0)


def _seconds(stamp) -> float:
    return stamp.sec + 1e-9 * stamp.nanosec


def test_mass_estimate_at_t1(make_node, ros_context, ros_executor):
    from cell_probes import to_time
    from sensor_msgs.msg import JointState

    from aostp_msgs.msg import BagEvent

    t0, samples = _simulated_motion()
    node, got, js, ev = _start(make_node, ros_context, ros_executor)
    try:
        ev.publish(BagEvent(tag_number=TAG, event=BagEvent.PICKED, stamp=to_time(t0)))
        spin_until(ros_executor, lambda: node.t0 is not None, 2.0)
        for i, s in enumerate(samples):
            msg = JointState(name=list(topics.JOINT_NAMES), position=s.q.tolist(),
                             velocity=s.qd.tolist(), effort=s.tau.tolist())
            if i == 20:                          # a corrupt sample: ignored, counted
                msg.velocity = [math.nan, 0.0, math.inf]
            msg.header.stamp = to_time(s.t)
            js.publish(msg)
            for _ in range(3):
                ros_executor.spin_once(timeout_sec=0.0)
        assert spin_until(ros_executor, lambda: got, 5.0)
        est = got[0]
        assert len(got) == 1 and est.tag_number == TAG and est.valid
        assert abs(est.mean_kg - TRUE_MASS) < max(0.3, 4 * est.standard_error_kg)
        assert 0.0 < est.standard_error_kg < 0.25
        assert abs(est.elapsed_since_t0_s - 0.2) < 1e-9
        assert abs(est.estimate_time.sec + 1e-9 * est.estimate_time.nanosec - t0 - 0.2) < 1e-6
        # samples t_0 .. t_0 + t_1 - delta at 250 Hz, the NaN one rejected
        expected = round((0.2 - node.delta) * 250)
        assert expected - 4 <= est.sample_count <= expected + 2
        assert node.estimator.estimate().rejected == 1
    finally:
        node.destroy_node()


def test_flight_statistics_published_on_change(make_node, ros_context, ros_executor):
    from aostp_estimator.estimator_node import EstimatorNode
    from aostp_msgs.msg import BaggageSourceMessage, MassDistribution

    probe = make_node("stats_probe")
    got: list = []
    probe.create_subscription(MassDistribution, topics.FLIGHT_STATS, got.append,
                              topics.flight_stats_qos())
    bsm = probe.create_publisher(BaggageSourceMessage, topics.BSM, topics.bsm_qos())
    node = EstimatorNode(context=ros_context)
    ros_executor.add_node(node)
    try:
        assert spin_until(ros_executor, lambda: got, 5.0)        # the prior, transient local
        assert got[0].source == "category_prior" and got[0].mean_kg == 7.5
        weights = [10.0, 11.0, 12.0, 10.5, 11.5]
        msgs = [BaggageSourceMessage(tag_number=f"022000010{i}", valid=True, weight_known=True,
                                     weight_kg=w) for i, w in enumerate(weights)]
        msgs.insert(2, BaggageSourceMessage(tag_number="0220000100", valid=True,
                                            weight_known=True, weight_kg=99.0))  # duplicate tag
        msgs.insert(3, BaggageSourceMessage(tag_number="0220000200", valid=False,
                                            weight_known=False, weight_kg=math.nan))
        for m in msgs:
            bsm.publish(m)
        assert spin_until(ros_executor, lambda: len(got) >= 2, 5.0)
        last = got[-1]
        assert last.source == "flight_statistics" and last.sample_count == 5
        assert abs(last.mean_kg - 11.0) < 1e-9
        assert abs(last.stddev_kg - 0.790569415) < 1e-6
    finally:
        node.destroy_node()


def test_scenario_8_statistics_after_every_usable_weight(make_node, ros_context, ros_executor):
    """The mixed flight: one MassDistribution per usable weight, sample_count = the usable
    weights so far (first BSM of its tag; valid, weight known, finite, 0 < w <= 50 kg);
    unusable BSMs publish nothing. Small steps (< change_threshold) are published too."""
    from rclpy.parameter import Parameter

    from aostp_estimator.estimator_node import EstimatorNode
    from aostp_msgs.msg import BaggageSourceMessage, MassDistribution

    probe = make_node("stats8_probe")
    got: list = []
    probe.create_subscription(MassDistribution, topics.FLIGHT_STATS, got.append,
                              topics.flight_stats_qos())
    bsm = probe.create_publisher(BaggageSourceMessage, topics.BSM, topics.bsm_qos())
    node = EstimatorNode(context=ros_context,
                         parameter_overrides=[Parameter("scenario", value=8)])
    ros_executor.add_node(node)

    def weighed(tag: int, w: float, valid: bool = True, known: bool = True):
        return BaggageSourceMessage(tag_number=f"{220000000 + tag:010d}", valid=valid,
                                    weight_known=known, weight_kg=w)

    try:
        assert spin_until(ros_executor, lambda: got and bsm.get_subscription_count() > 0, 5.0)
        assert got[-1].sample_count == 0
        usable = [weighed(1, 7.5), weighed(2, 7.5), weighed(3, 7.52), weighed(4, 15.0),
                  weighed(5, 20.0), weighed(6, 50.0)]
        unusable = [weighed(1, 9.0), weighed(7, 0.0), weighed(8, math.nan), weighed(9, 50.1),
                    weighed(10, math.inf), weighed(11, -3.0), weighed(12, 8.0, valid=False),
                    weighed(13, 8.0, known=False),
                    weighed(13, 8.0)]           # the first BSM of a tag decides: no weight
        for n, m in enumerate(usable, start=1):
            bsm.publish(m)
            assert spin_until(ros_executor, lambda n=n: got[-1].sample_count == n, 5.0), n
        count = len(got)
        for m in unusable:
            bsm.publish(m)
        spin_until(ros_executor, lambda: False, 0.3)
        assert len(got) == count and node.stats.count == len(usable)
        bsm.publish(weighed(14, 7.0))
        assert spin_until(ros_executor, lambda: got[-1].sample_count == 7, 5.0)
        assert got[-1].source == "flight_statistics"
        assert abs(got[-1].mean_kg - (7.5 + 7.5 + 7.52 + 15 + 20 + 50 + 7) / 7) < 1e-9
    finally:
        node.destroy_node()


def test_parameter_defaults_come_from_the_configuration(ros_context):
    """t_1 from cell_constants.yaml, delta and window_samples from estimator.yaml (node:)."""
    from aostp_common.config_schema import cell_constants
    from aostp_estimator.config import default_estimator_config
    from aostp_estimator.estimator_node import EstimatorNode

    cfg = default_estimator_config()
    node = EstimatorNode(context=ros_context)
    try:
        values = {name: node.get_parameter(name).value
                  for name in ("t_1", "delta", "window_samples")}
        assert values == {"t_1": cell_constants().t_1_s, "delta": cfg.node.delta_s,
                          "window_samples": cfg.node.window_samples}
        assert node.estimator.config.window_samples == cfg.node.window_samples
    finally:
        node.destroy_node()


def test_bad_window_refused(ros_context):
    from rclpy.parameter import Parameter

    from aostp_common.node_params import ParameterError
    from aostp_estimator.estimator_node import EstimatorNode

    with pytest.raises(ParameterError, match="window_samples"):
        EstimatorNode(context=ros_context,
                      parameter_overrides=[Parameter("window_samples", value=10)])


def test_readiness_starting_until_inputs_matched(make_node, ros_context, ros_executor):
    from sensor_msgs.msg import JointState

    from aostp_estimator.estimator_node import EstimatorNode
    from aostp_msgs.msg import BagEvent, NodeReady

    probe = make_node("estimator_ready_probe")
    mine = node_ready_log(probe, NODE_NAME)
    node = EstimatorNode(context=ros_context)
    ros_executor.add_node(node)
    try:
        assert spin_until(ros_executor, lambda: mine(), 10.0)
        first = mine()[0]
        assert first.state == NodeReady.STARTING
        assert topics.JOINT_STATES in first.reason and topics.BAG_EVENT in first.reason
        probe.create_publisher(BagEvent, topics.BAG_EVENT, topics.bag_event_qos())
        assert spin_until(ros_executor, lambda: any(
            m.state == NodeReady.STARTING and topics.BAG_EVENT not in m.reason for m in mine()),
            10.0)                                # only the joint states are still missing
        assert all(topics.JOINT_STATES in m.reason for m in mine()
                   if m.state == NodeReady.STARTING)
        probe.create_publisher(JointState, topics.JOINT_STATES, topics.joint_states_qos())
        assert spin_until(ros_executor, lambda: mine()[-1].state == NodeReady.READY, 10.0)
        assert mine()[-1].reason == "" and node.announcer.ready
        assert {m.instance_id for m in mine()} == {node.announcer.instance_id}
        node.destroy_node()
        assert spin_until(ros_executor, lambda: mine()[-1].state == NodeReady.STOPPING, 10.0)
        assert mine()[-1].instance_id == node.announcer.instance_id
    finally:
        node.destroy_node()


def test_resent_picked_answered_with_the_same_estimate(make_node, ros_context, ros_executor):
    from aostp_msgs.msg import BagEvent

    t0, samples = _simulated_motion()
    node, got, js, ev = _start(make_node, ros_context, ros_executor)
    resets: list[int] = []
    reset = node.estimator.reset
    node.estimator.reset = lambda: (resets.append(1), reset())[1]
    try:
        _event(ev, TAG, BagEvent.AT_PICKUP, t0 - 1.25)
        _event(ev, TAG, BagEvent.PICKED, t0)
        assert spin_until(ros_executor, lambda: node.t0 is not None, 5.0)
        half = len(samples) // 2
        _publish_samples(ros_executor, js, samples[:half])
        _event(ev, TAG, BagEvent.AT_PICKUP, t0 - 1.25)     # re-sent while estimating
        _event(ev, TAG, BagEvent.PICKED, t0)
        _publish_samples(ros_executor, js, samples[half:])
        assert spin_until(ros_executor, lambda: got, 5.0)
        first = got[0]
        assert first.tag_number == TAG and first.valid
        _event(ev, TAG, BagEvent.PICKED, t0)                 # re-sent after the estimate
        assert spin_until(ros_executor, lambda: len(got) >= 2, 5.0)
        # the cached message again (same mean, same header stamp), never a new estimate
        assert all(m == first for m in got)
        assert got[-1].mean_kg == first.mean_kg and got[-1].header.stamp == first.header.stamp
        assert len(resets) == 1                              # the first PICKED only
        assert node.at_pickup == 1                           # one tag, one bag
    finally:
        node.destroy_node()


def test_late_fault_stamped_after_t1_published_when_due(make_node, ros_context, ros_executor):
    from aostp_estimator.estimator_node import LATE_BY_S
    from aostp_msgs.msg import BagEvent

    t0, samples = _simulated_motion()
    # bag 2 is late; bag 1's AT_PICKUP is re-sent (one bag, counted once)
    node, got, js, ev = _start(make_node, ros_context, ros_executor, faults="2:late")
    try:
        _event(ev, OTHER_TAG, BagEvent.AT_PICKUP, t0 - 30.0)
        _event(ev, OTHER_TAG, BagEvent.AT_PICKUP, t0 - 30.0)
        _event(ev, TAG, BagEvent.AT_PICKUP, t0 - 1.25)
        _event(ev, TAG, BagEvent.PICKED, t0)
        assert spin_until(ros_executor, lambda: node.t0 is not None, 5.0)
        assert node.fault == "late"
        # lockstep sim time: no joint state at or after t_1 before the planner has decided
        _publish_samples(ros_executor, js, [s for s in samples if s.t < t0 + node.t_1 - 1e-6])
        assert spin_until(ros_executor, lambda: got, 5.0)
        est = got[0]
        assert est.tag_number == TAG and est.valid
        assert abs(_seconds(est.header.stamp) - (t0 + node.t_1 + LATE_BY_S)) < 1e-6
        assert abs(_seconds(est.estimate_time) - (t0 + node.t_1)) < 1e-6
    finally:
        node.destroy_node()
