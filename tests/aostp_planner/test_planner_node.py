"""The planner node in an in-process executor with probe nodes (scenario 5, solve-only mode).

The probe plays controller and estimator: AT_PICKUP -> a verified stage-0 SplineTrajectory
(tag, start_time = T + dwell), its PlannerVerdict (REFERENCE, same trajectory_id) and a
JointTrajectory; a NaN estimate -> no stage 1, NO_CORRECTION (INPUT_REJECTED) and a status
saying principle 2; a good estimate -> a verified stage 1 at t_0 + t_1; a late one ->
INPUT_LATE; a heavy bag -> MANUAL_HANDLING (OVER_LIMIT); a re-sent AT_PICKUP -> the same
answer, no second plan; NodeReady STARTING until the inputs have publishers, then READY; the
PlanTrajectory service answers a valid request and refuses a malformed one with success=false.
Also: scenario 6 without any vision correction (the watchdog's "no correction"), lockstep
(sim time standing still: wall-clock input timeouts, scenarios 5 and 7), and a node that builds
its own service with a missing database and require_databases false (solve-only mode,
scenario 2).
"""

from __future__ import annotations

import math
import time

import pytest
from ros_fixtures import spin_until

from aostp_common import topics
from aostp_common.verdicts import Cause, Method, NodeState, Verdict
from aostp_planner.conversions import msg_to_trajectory
from aostp_planner.planner_node import PlannerNode, StartupError
from aostp_planner.planner_service import PRINCIPLE_2

TAG = "0220000042"
TAG2 = "0220000043"  # the next bag (tags are never reused in a cell)
DWELL = 1.25


def _solve_only_planner(ros_context, solver, scenario: int, *extra) -> PlannerNode:
    """A planner node of ``scenario`` around a solve-only service (no database); ``extra``:
    more rclpy Parameters."""
    from rclpy.parameter import Parameter

    from aostp_planner.planner_service import PlannerService, ServiceLimits

    # generous solve time limit: these tests judge the logic, also on a loaded machine
    service = PlannerService(solver.config, scenario, {}, solver=solver,
                             limits=ServiceLimits(solve_time_limit_s=120.0))
    return PlannerNode(context=ros_context, service=service, parameter_overrides=[
        Parameter("scenario", value=scenario), Parameter("require_databases", value=False),
        Parameter("pickup_dwell_s", value=DWELL), Parameter("status_period_s", value=0.2),
        *extra])


def _lockstep(timeout_s: float) -> list:
    """Parameters of a lockstep planner on a sim clock that never moves (no /clock: 0 s)."""
    from rclpy.parameter import Parameter

    return [Parameter("lockstep", value=True),
            Parameter("lockstep_input_timeout_s", value=timeout_s),
            Parameter("use_sim_time", value=True)]


@pytest.fixture
def planner(ros_context, ros_executor, solver):
    node = _solve_only_planner(ros_context, solver, 5)
    ros_executor.add_node(node)
    try:
        yield node
    finally:
        ros_executor.remove_node(node)
        node.destroy_node()


class Probe:
    def __init__(self, node) -> None:
        from diagnostic_msgs.msg import DiagnosticArray
        from trajectory_msgs.msg import JointTrajectory

        from aostp_msgs.msg import (
            BagEvent,
            MassEstimate,
            PlannerStatus,
            PlannerVerdict,
            SplineTrajectory,
        )

        self.node = node
        self.refs, self.joint, self.status, self.diag = [], [], [], []
        self.verdicts = []
        node.create_subscription(PlannerVerdict, topics.PLANNER_VERDICT, self.verdicts.append,
                                 topics.planner_verdict_qos())
        node.create_subscription(SplineTrajectory, topics.REFERENCE, self.refs.append,
                                 topics.reference_qos())
        node.create_subscription(JointTrajectory, topics.JOINT_TRAJECTORY, self.joint.append,
                                 topics.joint_trajectory_qos())
        node.create_subscription(PlannerStatus, topics.PLANNER_STATUS, self.status.append,
                                 topics.planner_status_qos())
        node.create_subscription(DiagnosticArray, topics.DIAGNOSTICS, self.diag.append,
                                 topics.diagnostics_qos())
        self.events = node.create_publisher(BagEvent, topics.BAG_EVENT, topics.bag_event_qos())
        self.estimates = node.create_publisher(MassEstimate, topics.MASS_ESTIMATE,
                                               topics.mass_estimate_qos())
        self.BagEvent, self.MassEstimate = BagEvent, MassEstimate

    def event(self, kind: int, t: float, tag: str = TAG) -> None:
        from aostp_common.stamps import s_to_stamp

        msg = self.BagEvent(tag_number=tag, event=kind, stamp=s_to_stamp(t))
        msg.header.stamp = s_to_stamp(t)
        self.events.publish(msg)

    def estimate(self, mean: float, se: float, stamp: float, tag: str = TAG) -> None:
        from aostp_common.stamps import s_to_stamp

        msg = self.MassEstimate(tag_number=tag, mean_kg=mean, standard_error_kg=se, valid=True)
        msg.header.stamp = s_to_stamp(stamp)
        self.estimates.publish(msg)

    def verdicts_of(self, tag: str = TAG, stage: int = 0) -> list:
        return [v for v in self.verdicts if v.tag_number == tag and v.stage == stage]


def _matched(probe: Probe, planner) -> bool:
    """The probe's publishers reach the planner and the planner's verdicts reach the probe
    (volatile: a verdict published before the match would be lost)."""
    return (probe.events.get_subscription_count() > 0
            and probe.estimates.get_subscription_count() > 0
            and planner.pub_verdict.get_subscription_count() > 0)


def _seconds(stamp) -> float:
    return stamp.sec + 1e-9 * stamp.nanosec


def _ros_now(node) -> float:
    return node.get_clock().now().nanoseconds * 1e-9


def _assert_timing(v, budget_s: float) -> None:
    """wall_latency_s measured, wall_budget_s as given, deadline_missed = latency > budget."""
    assert v.wall_latency_s >= 0.0 and math.isfinite(v.wall_latency_s)
    if math.isnan(budget_s):
        assert math.isnan(v.wall_budget_s) and not v.deadline_missed
    else:
        assert v.wall_budget_s == pytest.approx(budget_s, abs=1e-6)
        assert v.deadline_missed == (v.wall_latency_s > v.wall_budget_s)


def test_pickup_nan_estimate_and_good_estimate(planner, make_node, ros_executor) -> None:
    from aostp_msgs.msg import SplineTrajectory

    probe = Probe(make_node("probe"))
    assert spin_until(ros_executor, lambda: _matched(probe, planner), 5.0)
    t_now = planner.get_clock().now().nanoseconds * 1e-9
    T = t_now + 0.0
    probe.event(probe.BagEvent.AT_PICKUP, T)
    assert spin_until(ros_executor, lambda: probe.refs and probe.joint, 10.0), "no reference"
    ref = probe.refs[0]
    assert ref.tag_number == TAG and ref.stage == SplineTrajectory.STAGE_0 and ref.verified
    assert ref.scenario == 5 and ref.max_violation <= 1e-6 and ref.check_points == 2000
    assert ref.start_time.sec + 1e-9 * ref.start_time.nanosec == pytest.approx(T + DWELL,
                                                                              abs=1e-6)
    assert (ref.mass_mean_kg, ref.mass_stddev_kg) == (7.5, 2.5)
    traj = msg_to_trajectory(ref, planner.config, time_origin_s=T + DWELL)
    assert traj.duration == pytest.approx(ref.duration_s)
    assert traj.verify((0.0, 15.0)).ok
    jt = probe.joint[0]
    assert list(jt.joint_names) == list(topics.JOINT_NAMES) and len(jt.points) == 100
    assert len(jt.points[-1].effort) == 3 and len(jt.points[0].accelerations) == 3
    # its verdict: REFERENCE with the reference's id and start, typed cause and method
    assert spin_until(ros_executor, lambda: probe.verdicts_of(TAG, 0), 5.0), "no verdict"
    v = probe.verdicts_of(TAG, 0)[0]
    assert v.verdict == Verdict.REFERENCE and v.cause == Cause.NONE
    assert v.method == ref.method == Method.CACHED_SOLVE    # theta_0R, solve-only mode
    assert v.trajectory_id == ref.trajectory_id != 0 and v.start_time == ref.start_time
    assert (v.mass_mean_kg, v.mass_stddev_kg) == (7.5, 2.5)
    _assert_timing(v, DWELL)
    assert v.reason.startswith(f"reference for tag {TAG}: stage 0 CACHED_SOLVE")

    # t_0 = T + dwell; a NaN estimate at t_0 + t_1 - 0.02: no stage 1, principle 2
    t_0 = T + DWELL
    probe.event(probe.BagEvent.PICKED, t_0)
    spin_until(ros_executor, lambda: False, 0.2)
    probe.estimate(math.nan, 0.03, t_0 + 0.18)
    assert spin_until(ros_executor, lambda: any(PRINCIPLE_2 in s.message for s in probe.status),
                      5.0), [s.message for s in probe.status]
    assert spin_until(ros_executor, lambda: any(
        PRINCIPLE_2 in st.message for d in probe.diag for st in d.status), 5.0)
    spin_until(ros_executor, lambda: False, 0.3)
    assert len(probe.refs) == 1, "a stage 1 was sent for a NaN estimate"
    status = probe.status[-1]
    assert status.fallbacks >= 1 and status.scenario == 5 and status.mode == "solve"
    assert status.bsms_planned == 0
    (v1,) = probe.verdicts_of(TAG, 1)
    assert v1.verdict == Verdict.NO_CORRECTION and v1.cause == Cause.INPUT_REJECTED
    assert v1.method == Method.FALLBACK_REFERENCE and v1.trajectory_id == 0
    assert math.isnan(v1.mass_mean_kg) and v1.mass_stddev_kg == 0.03
    _assert_timing(v1, 0.2 - 0.18)                   # t_0 + t_1 - the estimate's stamp
    assert v1.reason.startswith(f"no correction for tag {TAG}: {PRINCIPLE_2}")

    # next bag: a good estimate -> stage 1 at t_0 + t_1, from s_1
    probe.event(probe.BagEvent.DROPPED, t_0 + 1.5)
    # the next pickup from the clock as it is now (a loaded machine may have used up the
    # first bag's times), so the estimate below is never late in wall time
    T2 = max(t_0 + 3.0, planner.get_clock().now().nanoseconds * 1e-9 + 0.1)
    probe.event(probe.BagEvent.AT_PICKUP, T2, TAG2)
    assert spin_until(ros_executor, lambda: len(probe.refs) >= 2, 10.0)
    t_02 = T2 + DWELL
    probe.event(probe.BagEvent.PICKED, t_02, TAG2)
    spin_until(ros_executor, lambda: False, 0.2)
    probe.estimate(9.4, 0.03, t_02 + 0.18, TAG2)
    assert spin_until(ros_executor, lambda: len(probe.refs) >= 3, 60.0), " | ".join(
        [s.message for s in probe.status])
    s1 = probe.refs[2]
    assert s1.stage == SplineTrajectory.STAGE_1 and s1.verified and s1.tag_number == TAG2
    assert s1.start_time.sec + 1e-9 * s1.start_time.nanosec == pytest.approx(t_02 + 0.2,
                                                                             abs=1e-6)
    assert 0.0 < s1.start_path_parameter < 1.0 and s1.mass_mean_kg == 9.4
    assert s1.method == SplineTrajectory.SOLVE
    assert spin_until(ros_executor, lambda: probe.verdicts_of(TAG2, 1), 5.0)
    (v2,) = probe.verdicts_of(TAG2, 1)
    assert v2.verdict == Verdict.REFERENCE and v2.cause == Cause.NONE
    assert v2.method == Method.SOLVE and v2.trajectory_id == s1.trajectory_id
    assert v2.start_time == s1.start_time and v2.mass_mean_kg == 9.4
    _assert_timing(v2, 0.2 - 0.18)
    # one verdict per decision
    assert [(v.tag_number, v.stage) for v in probe.verdicts] == [
        (TAG, 0), (TAG, 1), (TAG2, 0), (TAG2, 1)]


def test_plan_service_valid_and_malformed(planner, make_node, ros_executor) -> None:
    from aostp_msgs.srv import PlanTrajectory

    client = make_node("plan_client").create_client(PlanTrajectory, topics.PLAN_SERVICE)
    assert spin_until(ros_executor, client.service_is_ready, 10.0)

    def call(req):
        future = client.call_async(req)
        assert spin_until(ros_executor, future.done, 20.0)
        return future.result()

    req = PlanTrajectory.Request(scenario=3, stage=0, mass_mean_kg=8.0, mass_stddev_kg=2.0,
                                 target_joint_angles=[2.35, 1.047, 0.785])
    res = call(req)
    assert res.success, res.message
    assert res.trajectory.verified and res.trajectory.mass_mean_kg == 8.0
    assert len(res.trajectory.beta_coefficients) == len(res.trajectory.knots) - 5

    bad = PlanTrajectory.Request(scenario=3, stage=0, mass_mean_kg=8.0, mass_stddev_kg=2.0,
                                 target_joint_angles=[2.35, 1.047])
    res = call(bad)
    assert not res.success and "target_joint_angles" in res.message
    res = call(PlanTrajectory.Request(scenario=3, stage=1, mass_mean_kg=float("nan")))
    assert not res.success and "mass_mean_kg" in res.message


def test_scenario6_without_vision_correction_keeps_stage0(ros_context, ros_executor, make_node,
                                                          solver) -> None:
    """Scenario 6 and no correction at all: the watchdog says "no correction" after
    t_0 + t_1 + grace (status and /diagnostics); no stage 1 is published."""
    from aostp_msgs.msg import SplineTrajectory

    node = _solve_only_planner(ros_context, solver, 6)
    ros_executor.add_node(node)
    try:
        probe = Probe(make_node("probe6"))
        assert spin_until(ros_executor, lambda: _matched(probe, node), 5.0)
        T = node.get_clock().now().nanoseconds * 1e-9
        probe.event(probe.BagEvent.AT_PICKUP, T)
        assert spin_until(ros_executor, lambda: probe.refs, 10.0), "no reference"
        ref = probe.refs[0]
        assert ref.stage == SplineTrajectory.STAGE_0 and ref.verified and ref.tag_number == TAG
        t_0 = T + DWELL
        probe.event(probe.BagEvent.PICKED, t_0)
        text = (f"no correction for tag {TAG}: keeping the stage-0 reference: no usable "
                "vision correction by t_0 + t_1; stage 1")
        assert spin_until(ros_executor, lambda: any(s.message == text for s in probe.status),
                          10.0), [s.message for s in probe.status]
        assert node.get_clock().now().nanoseconds * 1e-9 > t_0 + 0.2 + 0.1
        assert spin_until(ros_executor, lambda: any(
            st.message == text for d in probe.diag for st in d.status), 5.0)
        spin_until(ros_executor, lambda: False, 0.3)
        assert len(probe.refs) == 1, "a stage 1 was sent without a correction"
        assert probe.status[-1].fallbacks >= 1
        (v,) = probe.verdicts_of(TAG, 1)
        assert v.verdict == Verdict.NO_CORRECTION and v.cause == Cause.INPUT_MISSING
        assert v.method == Method.FALLBACK_REFERENCE and v.trajectory_id == 0
        assert v.reason == text
        _assert_timing(v, math.nan)                  # the watchdog: no input, no budget
    finally:
        ros_executor.remove_node(node)
        node.destroy_node()


def test_heavy_bag_verdict_is_manual_handling(planner, make_node, ros_executor) -> None:
    """A BSM weight above the cell limit: MANUAL_HANDLING (OVER_LIMIT), no reference; the
    re-sent AT_PICKUP gets the same verdict and nothing is planned or counted again."""
    from aostp_msgs.msg import BaggageSourceMessage

    probe = Probe(make_node("probe_heavy"))
    bsm = probe.node.create_publisher(BaggageSourceMessage, topics.BSM, topics.bsm_qos())
    assert spin_until(ros_executor, lambda: _matched(probe, planner)
                      and bsm.get_subscription_count() > 0, 5.0)
    bsm.publish(BaggageSourceMessage(tag_number=TAG, valid=True, weight_known=True,
                                     weight_kg=17.5, category=1, pieces=1))
    assert spin_until(ros_executor, lambda: TAG in planner.service.bags, 5.0)
    T = _ros_now(planner)
    probe.event(probe.BagEvent.AT_PICKUP, T)
    assert spin_until(ros_executor, lambda: probe.verdicts_of(TAG, 0), 10.0)
    (v,) = probe.verdicts_of(TAG, 0)
    assert v.verdict == Verdict.MANUAL_HANDLING and v.cause == Cause.OVER_LIMIT
    assert v.method == Method.FALLBACK_REFERENCE and v.trajectory_id == 0
    assert (v.mass_mean_kg, v.mass_stddev_kg) == (17.5, 0.0)
    assert v.reason.startswith(f"manual handling for tag {TAG}: ")
    _assert_timing(v, DWELL)
    assert spin_until(ros_executor, lambda: any(s.bsms_planned == 1 for s in probe.status), 5.0)
    counters = planner.service.counters
    counted = (len(counters.latencies), dict(counters.methods), counters.fallbacks)
    probe.event(probe.BagEvent.AT_PICKUP, T)
    assert spin_until(ros_executor, lambda: len(probe.verdicts_of(TAG, 0)) == 2, 10.0)
    assert probe.verdicts_of(TAG, 0)[1] == v
    spin_until(ros_executor, lambda: False, 0.3)
    assert not probe.refs and len(probe.verdicts) == 2
    assert (len(counters.latencies), dict(counters.methods), counters.fallbacks) == counted


def test_late_estimate_verdict_is_input_late(planner, make_node, ros_executor) -> None:
    """An estimate stamped after t_0 + t_1: NO_CORRECTION with cause INPUT_LATE and a negative
    budget (missed). The pick-up is stamped ahead of the clock, so the ROS-time watchdog
    (t_0 + t_1 + grace) cannot decide first."""
    probe = Probe(make_node("probe_late"))
    assert spin_until(ros_executor, lambda: _matched(probe, planner), 5.0)
    T = _ros_now(planner) + 5.0
    probe.event(probe.BagEvent.AT_PICKUP, T)
    assert spin_until(ros_executor, lambda: probe.verdicts_of(TAG, 0), 10.0)
    t_0 = T + DWELL
    probe.event(probe.BagEvent.PICKED, t_0)
    spin_until(ros_executor, lambda: False, 0.2)
    probe.estimate(8.0, 0.03, t_0 + 0.25)
    assert spin_until(ros_executor, lambda: probe.verdicts_of(TAG, 1), 10.0)
    (v,) = probe.verdicts_of(TAG, 1)
    assert v.verdict == Verdict.NO_CORRECTION and v.cause == Cause.INPUT_LATE
    assert v.method == Method.FALLBACK_REFERENCE and v.trajectory_id == 0
    assert (v.mass_mean_kg, v.mass_stddev_kg) == (8.0, 0.03) and "(late)" in v.reason
    _assert_timing(v, 0.2 - 0.25)
    assert v.deadline_missed
    spin_until(ros_executor, lambda: False, 0.3)
    assert len(probe.refs) == 1 and len(probe.verdicts_of(TAG, 1)) == 1


def test_resent_at_pickup_gets_the_same_answer(planner, make_node, ros_executor,
                                               monkeypatch) -> None:
    """The controller re-sends AT_PICKUP while it waits (docs/lockstep.md): the same
    SplineTrajectory (same trajectory_id, same message) and verdict again, reference first;
    after the stage-1 decision that one too; a new stamp (a new dwell) re-times the reference
    without planning. Nothing is planned or counted twice."""
    order: list[tuple[str, int]] = []   # (publisher, trajectory_id) as published
    for name in ("pub_reference", "pub_verdict"):
        pub = getattr(planner, name)

        def publish(msg, _publish=pub.publish, _name=name) -> None:
            order.append((_name, msg.trajectory_id))
            _publish(msg)

        monkeypatch.setattr(pub, "publish", publish)
    probe = Probe(make_node("probe_resend"))
    assert spin_until(ros_executor, lambda: _matched(probe, planner), 5.0)
    T = _ros_now(planner) + 5.0
    probe.event(probe.BagEvent.AT_PICKUP, T)
    assert spin_until(ros_executor, lambda: probe.refs and probe.verdicts, 10.0)
    counters = planner.service.counters

    def counted() -> tuple:
        return (len(counters.latencies), dict(counters.methods), counters.lookups,
                counters.solves, counters.fallbacks, planner._trajectory_id)

    before = counted()
    for _ in range(2):
        probe.event(probe.BagEvent.AT_PICKUP, T)
    assert spin_until(ros_executor, lambda: len(probe.refs) == 3 and len(probe.verdicts) == 3,
                      10.0)
    spin_until(ros_executor, lambda: False, 0.3)
    assert len(probe.refs) == 3 and len(probe.verdicts) == 3
    first = probe.refs[0]
    assert all(r == first for r in probe.refs)          # the same message, stamp included
    assert all(v == probe.verdicts[0] for v in probe.verdicts)
    assert probe.verdicts[0].trajectory_id == first.trajectory_id
    assert order == [("pub_reference", first.trajectory_id),
                     ("pub_verdict", first.trajectory_id)] * 3
    assert counted() == before

    # in motion, stage 1 decided (NaN estimate): a re-send repeats both stages' answers
    t_0 = T + DWELL
    probe.event(probe.BagEvent.PICKED, t_0)
    spin_until(ros_executor, lambda: False, 0.2)
    probe.estimate(math.nan, 0.03, t_0 + 0.18)
    assert spin_until(ros_executor, lambda: probe.verdicts_of(TAG, 1), 10.0)
    before = counted()
    probe.event(probe.BagEvent.AT_PICKUP, T)
    assert spin_until(ros_executor, lambda: len(probe.verdicts_of(TAG, 1)) == 2
                      and len(probe.refs) == 4, 10.0)
    again = probe.verdicts_of(TAG, 1)
    assert (again[1].header.stamp, again[1].wall_latency_s, again[1].cause) == (
        again[0].header.stamp, again[0].wall_latency_s, Cause.INPUT_REJECTED)
    assert len(probe.refs) == 4 and probe.refs[3] == first and counted() == before

    # another bag whose dwell starts again (a new stamp): re-timed, not re-planned
    probe.event(probe.BagEvent.AT_PICKUP, T + 10.0, TAG2)
    assert spin_until(ros_executor, lambda: probe.verdicts_of(TAG2, 0) and len(probe.refs) == 5,
                      10.0)
    before = counted()
    probe.event(probe.BagEvent.AT_PICKUP, T + 13.0, TAG2)
    assert spin_until(ros_executor, lambda: len(probe.verdicts_of(TAG2, 0)) == 2
                      and len(probe.refs) == 6, 10.0)
    old, new = probe.verdicts_of(TAG2, 0)
    assert new.trajectory_id == old.trajectory_id + 1 and new.verdict == Verdict.REFERENCE
    assert _seconds(new.start_time) == pytest.approx(T + 13.0 + DWELL, abs=1e-6)
    assert probe.refs[-1].trajectory_id == new.trajectory_id
    assert probe.refs[-1].beta_coefficients == probe.refs[-2].beta_coefficients
    assert counted()[:-1] == before[:-1]                # a new id, no new plan


def test_readiness_starting_until_the_inputs_have_publishers(planner, make_node,
                                                             ros_executor) -> None:
    """NodeReady: STARTING naming the unmatched inputs (scenario 5: bag events and
    estimates), READY once both have a publisher; the instance is the announcer's."""
    from aostp_msgs.msg import BagEvent, MassEstimate, NodeReady

    node = make_node("readiness_probe")
    heard: list = []
    node.create_subscription(NodeReady, topics.NODE_READY, heard.append,
                             topics.node_ready_reader_qos())

    def latest():
        mine = [m for m in heard if m.node_name == planner.get_name()]
        return mine[-1] if mine else None

    assert spin_until(ros_executor, lambda: latest() is not None, 10.0)
    first = latest()
    assert first.state == NodeState.STARTING and first.instance_id == \
        planner.announcer.instance_id
    assert topics.BAG_EVENT in first.reason and topics.MASS_ESTIMATE in first.reason
    node.create_publisher(BagEvent, topics.BAG_EVENT, topics.bag_event_qos())
    assert spin_until(ros_executor, lambda: latest().reason ==
                      f"waiting for publishers of {topics.MASS_ESTIMATE}", 10.0), latest()
    assert latest().state == NodeState.STARTING
    node.create_publisher(MassEstimate, topics.MASS_ESTIMATE, topics.mass_estimate_qos())
    assert spin_until(ros_executor, lambda: latest().state == NodeState.READY, 10.0), latest()
    assert latest().reason == "" and planner.announcer.ready
    assert latest().instance_id == first.instance_id


def test_lockstep_scenario5_without_estimate(ros_context, ros_executor, make_node,
                                             solver) -> None:
    """Lockstep, sim clock standing still (the controller holds it before t_1): with no
    estimate the stage-1 verdict is NO_CORRECTION (INPUT_MISSING) after
    lockstep_input_timeout_s of wall time from PICKED - not a ROS-time deadline, which a
    frozen clock never reaches."""
    timeout_s = 0.5
    node = _solve_only_planner(ros_context, solver, 5, *_lockstep(timeout_s))
    ros_executor.add_node(node)
    try:
        probe = Probe(make_node("probe_lockstep5"))
        assert spin_until(ros_executor, lambda: _matched(probe, node), 5.0)
        assert node.get_clock().now().nanoseconds == 0   # sim time, no /clock
        T = 1000.0
        probe.event(probe.BagEvent.AT_PICKUP, T)
        assert spin_until(ros_executor, lambda: probe.verdicts_of(TAG, 0), 10.0)
        assert probe.verdicts_of(TAG, 0)[0].verdict == Verdict.REFERENCE
        probe.event(probe.BagEvent.PICKED, T + DWELL)
        sent = time.monotonic()
        assert spin_until(ros_executor, lambda: probe.verdicts_of(TAG, 1), 10.0 + timeout_s)
        assert time.monotonic() - sent >= timeout_s
        (v,) = probe.verdicts_of(TAG, 1)
        assert v.verdict == Verdict.NO_CORRECTION and v.cause == Cause.INPUT_MISSING
        assert v.method == Method.FALLBACK_REFERENCE and v.trajectory_id == 0
        assert v.wall_latency_s >= timeout_s and "lockstep" in v.reason
        _assert_timing(v, math.nan)
        spin_until(ros_executor, lambda: False, 2 * timeout_s)
        assert len(probe.verdicts_of(TAG, 1)) == 1 and len(probe.refs) == 1
        assert node.get_clock().now().nanoseconds == 0   # the ROS clock never moved
    finally:
        ros_executor.remove_node(node)
        node.destroy_node()


def test_lockstep_estimate_that_overtakes_picked_is_used(ros_context, ros_executor, make_node,
                                                        solver) -> None:
    """An estimate taken by the executor before the bag's PICKED (another topic) is kept
    until PICKED comes and then planned, as if it had come after it: a stage-1 REFERENCE,
    not a NO_CORRECTION after the input timeout (the outcome must not depend on which
    subscription the executor serves first)."""
    node = _solve_only_planner(ros_context, solver, 5, *_lockstep(5.0))
    ros_executor.add_node(node)
    try:
        probe = Probe(make_node("probe_overtake"))
        assert spin_until(ros_executor, lambda: _matched(probe, node), 5.0)
        T = 1000.0
        probe.event(probe.BagEvent.AT_PICKUP, T)
        assert spin_until(ros_executor, lambda: probe.verdicts_of(TAG, 0), 10.0)
        probe.estimate(9.4, 0.03, T + DWELL + 0.18)
        spin_until(ros_executor, lambda: TAG in node._estimate_before_picked, 2.0)
        assert TAG in node._estimate_before_picked and not probe.verdicts_of(TAG, 1)
        probe.event(probe.BagEvent.PICKED, T + DWELL)
        assert spin_until(ros_executor, lambda: probe.verdicts_of(TAG, 1), 60.0)
        (v,) = probe.verdicts_of(TAG, 1)
        assert v.verdict == Verdict.REFERENCE and v.cause == Cause.NONE, v.reason
        assert v.mass_mean_kg == 9.4
    finally:
        ros_executor.remove_node(node)
        node.destroy_node()


def test_lockstep_scenario7_waits_for_the_vision_correction(ros_context, ros_executor,
                                                            make_node, solver) -> None:
    """Lockstep scenario 7, sim clock standing still: stage 0 waits for the tag's vision
    correction (a re-sent AT_PICKUP meanwhile is ignored) and plans to it when it comes;
    without one it plans on the nominal target after lockstep_input_timeout_s of wall time
    (REFERENCE, INPUT_MISSING). Either latency counts from the AT_PICKUP."""
    from aostp_msgs.msg import EndPositionCorrection

    timeout_s = 2.0
    node = _solve_only_planner(ros_context, solver, 7, *_lockstep(timeout_s))
    ros_executor.add_node(node)
    try:
        probe = Probe(make_node("probe_lockstep7"))
        vision = probe.node.create_publisher(EndPositionCorrection, topics.END_POSITION,
                                             topics.end_position_qos())
        assert spin_until(ros_executor, lambda: _matched(probe, node)
                          and vision.get_subscription_count() > 0, 5.0)
        T = 1000.0
        probe.event(probe.BagEvent.AT_PICKUP, T)
        sent = time.monotonic()
        spin_until(ros_executor, lambda: False, 0.3)
        probe.event(probe.BagEvent.AT_PICKUP, T)                 # re-sent while waiting
        spin_until(ros_executor, lambda: False, 0.2)
        assert not probe.verdicts and not probe.refs, "did not wait for the correction"
        target = (2.347, 1.050, 0.782)
        vision.publish(EndPositionCorrection(
            tag_number=TAG, joint_target=list(target), reachable=True,
            applies=EndPositionCorrection.BEFORE_START))
        assert spin_until(ros_executor, lambda: probe.verdicts_of(TAG, 0) and probe.refs, 60.0)
        (v,) = probe.verdicts_of(TAG, 0)
        assert v.verdict == Verdict.REFERENCE and v.cause == Cause.NONE
        assert v.method == Method.SOLVE and v.trajectory_id == probe.refs[0].trajectory_id
        assert v.wall_latency_s >= 0.5                          # from the first AT_PICKUP
        assert v.wall_latency_s <= time.monotonic() - sent
        _assert_timing(v, DWELL)
        assert node.service.bags[TAG].stage0.solution.input.theta_f == pytest.approx(target)

        probe.event(probe.BagEvent.AT_PICKUP, T + 20.0, TAG2)    # no correction will come
        sent = time.monotonic()
        assert spin_until(ros_executor, lambda: probe.verdicts_of(TAG2, 0), 10.0 + timeout_s)
        assert time.monotonic() - sent >= timeout_s
        (v2,) = probe.verdicts_of(TAG2, 0)
        assert v2.verdict == Verdict.REFERENCE and v2.cause == Cause.INPUT_MISSING
        assert v2.method == Method.FALLBACK_REFERENCE and v2.wall_latency_s >= timeout_s
        assert "no vision correction before t_0" in v2.reason
        spin_until(ros_executor, lambda: False, 0.3)
        assert len(probe.verdicts) == 2 and len(probe.refs) == 2
        assert node.get_clock().now().nanoseconds == 0
    finally:
        ros_executor.remove_node(node)
        node.destroy_node()


def test_missing_database_not_required_is_solve_only_mode(ros_context, ros_executor, make_node,
                                                          tmp_path) -> None:
    """An empty database_dir: refused while required; with require_databases false the node
    builds its own service in solve-only mode, says so in its status, and answers a bag."""
    from rclpy.parameter import Parameter

    from aostp_msgs.msg import BaggageSourceMessage, PlannerStatus, SplineTrajectory

    params = [Parameter("scenario", value=2), Parameter("database_dir", value=str(tmp_path)),
              Parameter("pickup_dwell_s", value=DWELL), Parameter("status_period_s", value=0.2)]
    # lockstep: no wall-time budget for the online solve (a cold solve on a loaded machine
    # may take longer than the dwell; the test is about solve-only mode, not about time)
    node = PlannerNode(context=ros_context, parameter_overrides=[
        *params, Parameter("require_databases", value=False), Parameter("lockstep", value=True)])
    ros_executor.add_node(node)
    try:
        assert node.service.mode == "solve" and node.service.database is None
        assert "database 2 missing" in node.db_note and "solve-only mode" in node.db_note
        assert str(tmp_path) in node.db_note
        probe = Probe(make_node("probe2"))
        bsm = probe.node.create_publisher(BaggageSourceMessage, topics.BSM, topics.bsm_qos())
        assert spin_until(ros_executor, lambda: _matched(probe, node)
                          and bsm.get_subscription_count() > 0, 5.0)

        def periodic(s: PlannerStatus) -> bool:
            return s.message.startswith("solve mode") and node.db_note in s.message

        assert spin_until(ros_executor, lambda: any(periodic(s) for s in probe.status), 5.0), \
            [s.message for s in probe.status]
        weight = 6.3
        bsm.publish(BaggageSourceMessage(tag_number=TAG, valid=True, weight_known=True,
                                         weight_kg=weight, category=1, pieces=1))
        assert spin_until(ros_executor, lambda: TAG in node.service.bags, 5.0)
        T = node.get_clock().now().nanoseconds * 1e-9
        probe.event(probe.BagEvent.AT_PICKUP, T)
        assert spin_until(ros_executor, lambda: probe.refs, 30.0), [
            s.message for s in probe.status]
        ref = probe.refs[0]
        assert ref.tag_number == TAG and ref.stage == SplineTrajectory.STAGE_0 and ref.verified
        assert ref.method == SplineTrajectory.SOLVE and ref.scenario == 2
        assert (ref.mass_mean_kg, ref.mass_stddev_kg) == (weight, 0.0)
        assert ref.max_violation <= 1e-6
        assert ref.start_time.sec + 1e-9 * ref.start_time.nanosec == pytest.approx(T + DWELL,
                                                                                  abs=1e-6)
        traj = msg_to_trajectory(ref, node.config, time_origin_s=T + DWELL)
        assert traj.verify((weight, weight)).ok
        verdict = f"reference for tag {TAG}: stage 0 SOLVE"
        assert spin_until(ros_executor, lambda: any(
            s.message.startswith(verdict) for s in probe.status), 5.0)
        status = [s for s in probe.status if s.message.startswith(verdict)][-1]
        assert "solve-only mode (no database 2)" in status.message
        assert status.solves >= 1 and status.lookups == 0
        assert status.bsms_planned == 1
        assert all(s.mode == "solve" and not s.database_loaded for s in probe.status)
    finally:
        ros_executor.remove_node(node)
        node.destroy_node()
    # the same folder while the database is required (the default): refused, naming the file
    with pytest.raises(StartupError, match=r"database 2: .*missing") as refused:
        PlannerNode(context=ros_context, parameter_overrides=params)
    assert str(tmp_path) in str(refused.value)


@pytest.mark.parametrize("name, value, text", [
    ("scenario", 9, "'scenario'"),
    ("scenario", "five", "'scenario'"),
    ("t_1", -0.2, "'t_1'"),
    ("pickup_dwell_s", "long", "'pickup_dwell_s'"),
    ("lockstep", "yes", "'lockstep'"),
    ("lockstep_input_timeout_s", 0.01, "'lockstep_input_timeout_s'"),
    ("lockstep_input_timeout_s", 1000.0, "'lockstep_input_timeout_s'"),
])
def test_bad_parameters_refused(ros_context, name, value, text) -> None:
    from rclpy.parameter import Parameter

    with pytest.raises(StartupError, match=text):
        PlannerNode(context=ros_context, service=object(),
                    parameter_overrides=[Parameter(name, value=value)])


def _broken_config_dir(tmp_path):
    import shutil
    from pathlib import Path

    import aostp_planner.config as cfg

    folder = tmp_path / "config"
    shutil.copytree(Path(cfg.__file__).parent, folder)
    limits = folder / "limits.yaml"
    limits.write_text(limits.read_text().replace("tau_max:", "tau_max: lots #", 1))
    return folder


def test_planner_refuses_a_broken_configuration_with_one_line(tmp_path, monkeypatch, capsys):
    """A wrong value in the planner's YAML: exit 2 and a message naming it, no traceback."""
    import aostp_planner.planner_node as pn
    from aostp_planner.config import load_config

    folder = _broken_config_dir(tmp_path)
    monkeypatch.setattr(pn, "default_config", lambda: load_config(folder))
    assert pn.main(["--ros-args", "-p", "scenario:=2"]) == 2
    err = capsys.readouterr().err
    assert "configuration:" in err and "limits.tau_max" in err and "Traceback" not in err


def test_run_node_refuses_a_broken_configuration(tmp_path, capsys):
    """The other nodes (run_node): the same one-line refusal, exit 2."""
    from aostp_common.node_params import run_node
    from aostp_planner.config import load_config

    folder = _broken_config_dir(tmp_path)
    assert run_node("aostp_test_node", lambda: load_config(folder), args=[]) == 2
    assert "aostp_test_node: configuration: config parameter 'limits.tau_max'" in \
        capsys.readouterr().err


def test_lockstep_stage0_waits_for_the_bags_bsm(ros_context, ros_executor, make_node,
                                                solver) -> None:
    """Lockstep: the AT_PICKUP of a bag whose BSM has not arrived yet waits for it (the sim
    clock stands still, so what the planner knows must not depend on which message won the
    race); the BSM's weight is then planned for (scenario 2, solve-only: deterministic)."""
    from aostp_msgs.msg import BaggageSourceMessage

    node = _solve_only_planner(ros_context, solver, 2, *_lockstep(30.0))
    ros_executor.add_node(node)
    try:
        probe = Probe(make_node("probe_lockstep_bsm"))
        bsm = probe.node.create_publisher(BaggageSourceMessage, topics.BSM, topics.bsm_qos())
        assert spin_until(ros_executor, lambda: _matched(probe, node)
                          and bsm.get_subscription_count() > 0, 5.0)
        probe.event(probe.BagEvent.AT_PICKUP, 1000.0)
        spin_until(ros_executor, lambda: False, 1.0)
        assert not probe.verdicts and not probe.refs, "planned before the bag's BSM came"
        bsm.publish(BaggageSourceMessage(tag_number=TAG, valid=True, weight_known=True,
                                         weight_kg=6.3, category=1, pieces=1))
        assert spin_until(ros_executor, lambda: probe.verdicts_of(TAG, 0), 60.0)
        (v,) = probe.verdicts_of(TAG, 0)
        assert v.verdict == Verdict.REFERENCE and v.cause == Cause.NONE
        assert (v.mass_mean_kg, v.mass_stddev_kg) == (6.3, 0.0)
    finally:
        ros_executor.remove_node(node)
        node.destroy_node()
