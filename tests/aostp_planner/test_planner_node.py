"""The planner node in an in-process executor with probe nodes (scenario 5, solve-only mode).

The probe plays controller and estimator: AT_PICKUP -> a verified stage-0 SplineTrajectory
(tag, start_time = T + dwell) and a JointTrajectory; a NaN estimate -> no stage 1 and a status
saying principle 2; a good estimate -> a verified stage 1 at t_0 + t_1; the PlanTrajectory
service answers a valid request and refuses a malformed one with success=false. Also: scenario 6
without any vision correction (the watchdog's "no correction"), and a node that builds its own
service with a missing database and require_databases false (solve-only mode, scenario 2).
"""

from __future__ import annotations

import math

import pytest
from ros_fixtures import spin_until

from aostp_planner import topics
from aostp_planner.planner_node import PlannerNode, StartupError, msg_to_trajectory
from aostp_planner.planner_service import PRINCIPLE_2

TAG = "0220000042"
TAG2 = "0220000043"  # the next bag (tags are never reused in a cell)
DWELL = 1.25


def _solve_only_planner(ros_context, solver, scenario: int) -> PlannerNode:
    """A planner node of ``scenario`` around a solve-only service (no database)."""
    from rclpy.parameter import Parameter

    from aostp_planner.planner_service import PlannerService, ServiceLimits

    # generous solve time limit: these tests judge the logic, also on a loaded machine
    service = PlannerService(solver.config, scenario, {}, solver=solver,
                             limits=ServiceLimits(solve_time_limit_s=120.0))
    return PlannerNode(context=ros_context, service=service, parameter_overrides=[
        Parameter("scenario", value=scenario), Parameter("require_databases", value=False),
        Parameter("pickup_dwell_s", value=DWELL), Parameter("status_period_s", value=0.2)])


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

        from aostp_msgs.msg import BagEvent, MassEstimate, PlannerStatus, SplineTrajectory

        self.node = node
        self.refs, self.joint, self.status, self.diag = [], [], [], []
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
        from aostp_planner.planner_node import seconds_to_time

        msg = self.BagEvent(tag_number=tag, event=kind, stamp=seconds_to_time(t))
        msg.header.stamp = seconds_to_time(t)
        self.events.publish(msg)

    def estimate(self, mean: float, se: float, stamp: float, tag: str = TAG) -> None:
        from aostp_planner.planner_node import seconds_to_time

        msg = self.MassEstimate(tag_number=tag, mean_kg=mean, standard_error_kg=se, valid=True)
        msg.header.stamp = seconds_to_time(stamp)
        self.estimates.publish(msg)


def _matched(probe: Probe, planner) -> bool:
    return (probe.events.get_subscription_count() > 0
            and probe.estimates.get_subscription_count() > 0)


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
    node = PlannerNode(context=ros_context, parameter_overrides=[
        *params, Parameter("require_databases", value=False)])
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
    from aostp_planner.config import load_config
    from aostp_planner.node_params import run_node

    folder = _broken_config_dir(tmp_path)
    assert run_node("aostp_test_node", lambda: load_config(folder), args=[]) == 2
    assert "aostp_test_node: configuration: config parameter 'limits.tau_max'" in \
        capsys.readouterr().err
