"""Controller node: one bag in sim time against a probe planner answering with the real
solver's reference; doctored references go to manual handling without motion."""

from __future__ import annotations

import math

import pytest
from cell_probes import reference_msg, return_reference_msg, solved_stage0
from ros_fixtures import spin_until

pytest.importorskip("rclpy")

from aostp_common import topics  # noqa: E402

TAG = "0220000007"
TRUE_MASS = 9.3


class Probe:
    """Stands in for check-in (truth) and planner (reference at AT_PICKUP)."""

    def __init__(self, make_node, doctor=None, dwell=1.25):
        from rosgraph_msgs.msg import Clock
        from sensor_msgs.msg import JointState

        from aostp_msgs.msg import BagEvent, BagTruth, CycleReport, SplineTrajectory

        self.sol = solved_stage0()
        self.doctor = doctor or {}
        self.dwell = dwell
        node = make_node("controller_probe")
        self.node = node
        self.events: list = []
        self.reports: list = []
        self.joint_states: list = []
        self.clock: list = []
        truth = node.create_publisher(BagTruth, topics.BAG_TRUTH, topics.bag_truth_qos())
        truth.publish(BagTruth(tag_number=TAG, true_mass_kg=TRUE_MASS))
        self.ref_pub = node.create_publisher(SplineTrajectory, topics.REFERENCE,
                                             topics.reference_qos())
        self.return_pub = node.create_publisher(SplineTrajectory, topics.RETURN_REFERENCE,
                                                topics.return_reference_qos())
        self.return_pub.publish(return_reference_msg())
        node.create_subscription(BagEvent, topics.BAG_EVENT, lambda m: self._on_event(m),
                                 topics.bag_event_qos())
        node.create_subscription(CycleReport, topics.CYCLE_REPORT, self.reports.append,
                                 topics.cycle_report_qos())
        deep = topics.joint_states_qos()
        deep.depth = 2000          # the probe shares the executor with the controller
        node.create_subscription(JointState, topics.JOINT_STATES, self.joint_states.append, deep)
        node.create_subscription(Clock, topics.CLOCK, self.clock.append, topics.clock_qos())

    def _on_event(self, msg) -> None:
        self.events.append(msg)
        if msg.event == msg.AT_PICKUP:
            t = msg.stamp.sec + 1e-9 * msg.stamp.nanosec
            self.ref_pub.publish(reference_msg(self.sol, msg.tag_number, t + self.dwell,
                                               **self.doctor))


def _controller(ros_context, ros_executor, **params):
    from rclpy.parameter import Parameter

    from baggage_cell_sim.controller_node import ControllerNode

    defaults = {"scenario": 3, "bags": 1, "lockstep": True, "seed": 1}
    defaults.update(params)
    node = ControllerNode(context=ros_context, parameter_overrides=[
        Parameter(k, value=v) for k, v in defaults.items()])
    ros_executor.add_node(node)
    return node


def _t(stamp) -> float:
    return stamp.sec + 1e-9 * stamp.nanosec


def test_one_bag_in_sim_time(make_node, ros_context, ros_executor):
    probe = Probe(make_node)
    node = _controller(ros_context, ros_executor)
    try:
        assert spin_until(ros_executor, lambda: probe.reports, 20.0)
        assert node.done
        r = probe.reports[0]
        assert r.tag_number == TAG and r.scenario == 3 and r.true_mass_kg == TRUE_MASS
        assert not (r.manual_handling or r.protective_stop or r.late_correction), r.anomalies
        assert r.known_mass_mean_kg == 7.5 and r.known_mass_stddev_kg == 2.5
        assert r.method == 2                                           # SOLVE
        assert abs(r.motion_time_s - probe.sol.duration) < 0.005
        # pick-up dwell + motion + drop dwell + return (about 1.25 s)
        assert 1.25 + r.motion_time_s + 0.45 + 0.8 < r.cycle_time_s < 1.25 + r.motion_time_s + 2.5
        assert 0.0 < r.control_effort_total < 1.0 and len(r.control_effort) == 3
        assert max(abs(e) for e in r.final_position_error_rad) < 0.01
        assert 0.1 < r.peak_torque_ratio < 1.0
        codes = [e.event for e in probe.events]
        assert codes == [0, 1, 2]                                  # AT_PICKUP, PICKED, DROPPED
        t_pickup, t0, t_f = (_t(e.stamp) for e in probe.events)
        assert abs(t0 - (t_pickup + 1.25)) < 1e-6
        assert abs(t_f - t0 - r.motion_time_s) < 1e-6
        # 250 Hz joint states in sim time during the motion, effort = applied torque
        # the probe shares the executor with the controller, which publishes several joint
        # states per timer callback: let the probe take the rest of its queue first
        assert spin_until(ros_executor, lambda: probe.joint_states and _t(
            probe.joint_states[-1].header.stamp) >= t_f, 20.0), len(probe.joint_states)
        motion = [j for j in probe.joint_states if t0 <= _t(j.header.stamp) < t_f]
        # the publisher stamps every 4 ms (250 Hz) of sim time; a subscriber on a loaded
        # machine may still miss some, so the rate is judged by the stamps: all on the 4 ms
        # grid from t_0, consecutive ones 4 ms apart, and no more than 250 Hz allows
        stamps = sorted(_t(j.header.stamp) for j in motion)
        steps = [b - a for a, b in zip(stamps[:-1], stamps[1:], strict=True)]
        assert min(steps) == pytest.approx(0.004, abs=1e-6)
        assert all(abs((t - t0) / 0.004 - round((t - t0) / 0.004)) < 1e-3 for t in stamps)
        assert 0.25 * 250 * r.motion_time_s <= len(motion) <= 250 * r.motion_time_s + 3
        assert all(len(j.effort) == 3 and max(map(abs, j.effort)) > 1.0 for j in motion)
        assert probe.clock and _t(probe.clock[-1].clock) >= t_f
    finally:
        node.destroy_node()


def test_first_bag_waits_for_every_named_node_ready(make_node, ros_context, ros_executor):
    """wait_for_nodes: no bag (and no sim time) until each named node hears /cell/bag_event
    and has announced READY on /cell/node_ready; a subscription alone is not enough."""
    from aostp_common.readiness import ReadinessAnnouncer
    from aostp_msgs.msg import BagEvent

    probe = Probe(make_node)
    node = _controller(ros_context, ros_executor, wait_for_nodes="late_listener")
    try:
        assert not spin_until(ros_executor, lambda: probe.events, 2.0)
        assert not node.started
        late = make_node("late_listener")
        heard: list = []
        late.create_subscription(BagEvent, topics.BAG_EVENT, heard.append,
                                 topics.bag_event_qos())
        ready = {"reason": "loading"}
        ReadinessAnnouncer(late, lambda: ready["reason"], period_s=0.1)
        assert not spin_until(ros_executor, lambda: probe.events, 2.0)   # STARTING
        assert not node.started
        ready["reason"] = ""
        assert spin_until(ros_executor, lambda: probe.reports, 30.0)
        assert [e.event for e in heard][:1] == [0]         # the late node heard AT_PICKUP
    finally:
        ros_executor.remove_node(node)
        node.destroy_node()


def test_lockstep_holds_sim_time_until_a_slow_planner_answers(make_node, ros_context,
                                                              ros_executor):
    """The planner answers 3 s of wall time after AT_PICKUP (far past dwell + grace in free
    sim time): with lockstep the clock stands at the end of the dwell and the bag moves."""
    import time

    probe = Probe(make_node)
    delayed: list = []
    probe.ref_pub_now = probe.ref_pub.publish
    probe.ref_pub.publish = lambda msg: delayed.append((time.monotonic() + 3.0, msg))
    node = _controller(ros_context, ros_executor)
    try:
        assert spin_until(ros_executor, lambda: delayed, 20.0)
        t_pickup = _t(probe.events[0].stamp)
        spin_until(ros_executor, lambda: time.monotonic() > delayed[0][0], 10.0)
        assert node.runtime.now == pytest.approx(t_pickup + 1.25, abs=1e-6)   # held
        assert node.runtime.pause_reason == "stage-0 reference"
        # re-sent AT_PICKUP while waiting, same stamp
        pickups = [e for e in probe.events if e.event == 0]
        assert len(pickups) >= 2 and len({_t(e.stamp) for e in pickups}) == 1
        probe.ref_pub_now(delayed[0][1])
        assert spin_until(ros_executor, lambda: probe.reports, 30.0)
        r = probe.reports[0]
        assert not r.manual_handling and r.manual_cause == r.CAUSE_NONE, r.anomalies
    finally:
        ros_executor.remove_node(node)
        node.destroy_node()


def test_manual_handling_verdict_is_typed(make_node, ros_context, ros_executor):
    """A MANUAL_HANDLING verdict (OVER_LIMIT) sends the bag to manual handling with that
    cause, without waiting for the end of the dwell."""
    from aostp_msgs.msg import PlannerVerdict

    probe = Probe(make_node)
    pub = probe.node.create_publisher(PlannerVerdict, topics.PLANNER_VERDICT,
                                      topics.planner_verdict_qos())

    def answer(msg) -> None:
        probe.events.append(msg)
        if msg.event == msg.AT_PICKUP:
            pub.publish(PlannerVerdict(tag_number=msg.tag_number, stage=0,
                                       verdict=PlannerVerdict.MANUAL_HANDLING,
                                       cause=PlannerVerdict.CAUSE_OVER_LIMIT, reason="heavy"))
    probe._on_event = answer
    node = _controller(ros_context, ros_executor)
    try:
        assert spin_until(ros_executor, lambda: probe.reports, 30.0)
        r = probe.reports[0]
        assert r.manual_handling and r.manual_cause == r.CAUSE_OVER_LIMIT
        assert r.stage1_outcome == r.STAGE1_NONE
    finally:
        ros_executor.remove_node(node)
        node.destroy_node()


@pytest.mark.parametrize("doctor, reason", [
    ({"verified": False}, "verified = false"),
    ({"max_violation": 0.01}, "max_violation"),
    ("fast", "re-check failed"),
    ({"tag_number": "0220999999"}, "no reference"),
])

def test_doctored_reference_goes_to_manual_handling(make_node, ros_context, ros_executor,
                                                    doctor, reason):
    if doctor == "fast":          # twice as fast: breaks the velocity/torque limits
        sol = solved_stage0()
        doctor = {"beta_coefficients": [4.0 * b for b in sol.trajectory.gamma_beta]}
    probe = Probe(make_node, doctor, dwell=0.2)
    node = _controller(ros_context, ros_executor, lockstep=False, grace_s=0.1,
                       pickup_dwell_s=0.2)
    try:
        assert spin_until(ros_executor, lambda: probe.reports, 20.0)
        r = probe.reports[0]
        assert r.manual_handling and not r.protective_stop
        assert any(reason in a for a in r.anomalies), r.anomalies
        assert r.motion_time_s == 0.0 and r.control_effort_total == 0.0
        codes = [e.event for e in probe.events]
        assert codes == [0, 3]                                 # AT_PICKUP, MANUAL_HANDLING
        assert reason in probe.events[1].reason
        assert not math.isnan(r.true_mass_kg)
    finally:
        node.destroy_node()


def test_out_of_range_parameter_refused(ros_context):
    from rclpy.exceptions import InvalidParameterValueException
    from rclpy.parameter import Parameter

    from baggage_cell_sim.controller_node import ControllerNode

    with pytest.raises(InvalidParameterValueException, match="scenario"):
        ControllerNode(context=ros_context, parameter_overrides=[Parameter("scenario", value=0)])
