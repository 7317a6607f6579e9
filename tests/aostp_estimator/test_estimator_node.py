"""Estimator node: mass estimate at t_1 - delta from simulated joint states (the controller's
own runtime, measured states), NaN samples ignored; flight statistics published on change."""

from __future__ import annotations

import math

import pytest
from cell_probes import solved_stage0
from ros_fixtures import spin_until

pytest.importorskip("rclpy")

from aostp_planner import topics  # noqa: E402

TAG = "0220000011"
TRUE_MASS = 10.5


def _simulated_motion():
    """PICKED time and the joint samples of the first 0.25 s of a motion (CellRuntime)."""
    from cell_probes import reference_msg

    from aostp_planner.config import default_config
    from baggage_cell_sim.cell_runtime import CellRuntime
    from baggage_cell_sim.controller_node import return_trajectory
    from baggage_cell_sim.cycle import load_cell_config

    config = default_config()
    rt = CellRuntime(cell=load_cell_config(), config=config,
                     return_trajectory=return_trajectory(config), scenario=5, t_start=50.0,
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


def test_mass_estimate_at_t1(make_node, ros_context, ros_executor):
    from cell_probes import to_time
    from sensor_msgs.msg import JointState

    from aostp_estimator.estimator_node import EstimatorNode
    from aostp_msgs.msg import BagEvent, MassEstimate

    t0, samples = _simulated_motion()
    probe = make_node("estimator_probe")
    got: list = []
    probe.create_subscription(MassEstimate, topics.MASS_ESTIMATE, got.append,
                              topics.mass_estimate_qos())
    js = probe.create_publisher(JointState, topics.JOINT_STATES, topics.joint_states_qos())
    ev = probe.create_publisher(BagEvent, topics.BAG_EVENT, topics.bag_event_qos())
    node = EstimatorNode(context=ros_context)
    ros_executor.add_node(node)
    try:
        assert spin_until(ros_executor, lambda: js.get_subscription_count() > 0
                          and ev.get_subscription_count() > 0, 5.0)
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


def test_bad_window_refused(ros_context):
    from rclpy.parameter import Parameter

    from aostp_estimator.estimator_node import EstimatorNode
    from aostp_planner.node_params import ParameterError

    with pytest.raises(ParameterError, match="window_samples"):
        EstimatorNode(context=ros_context,
                      parameter_overrides=[Parameter("window_samples", value=10)])
