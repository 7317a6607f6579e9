"""The planner's fast message paths give the same numbers as the former code.

The time table (section 6.2, s~ = v (2 - v)) on a grid whose basis is evaluated once, the
trajectory's shared B-spline basis, the SplineTrajectory fill and the vectorised
JointTrajectory fill are compared with verbatim copies of the former implementations
(per-trajectory basis, ``basis.evaluate`` on every call, a Python loop over the points) on a
few trajectories, to 1e-12. The planner node publishes the JointTrajectory, status and
/diagnostics of a decision, and the /diagnostics entry of a refused PlanTrajectory request,
right after the deciding callback: nothing is lost, also at shutdown.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from ros_fixtures import spin_until

from aostp_common import topics
from aostp_common.stamps import s_to_ns, s_to_stamp
from aostp_planner import conversions as conv
from aostp_planner.solve import Solution
from aostp_planner.spline import BSplineBasis, gauss_legendre
from aostp_planner.trajectory import _CELL_NODES, _TABLE_CELLS, Trajectory

TOL = 1e-12


# -- the former implementations, verbatim but for names ------------------------------------------
def _former_time_table(traj: Trajectory) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    basis = BSplineBasis(traj.basis.intervals, traj.basis.order)   # a fresh one, as before

    def dt_dv(v: np.ndarray) -> np.ndarray:
        s = v * (2.0 - v)
        beta = basis.evaluate(s, 0) @ traj.gamma_beta
        one_minus = 1.0 - s
        end_slope = -(basis.evaluate(1.0, 1) @ traj.gamma_beta)[0]
        ratio = np.where(one_minus > 1e-12, beta / np.maximum(one_minus, 1e-300), end_slope)
        with np.errstate(invalid="ignore", divide="ignore"):
            return 2.0 / (traj.c * np.sqrt(ratio))

    edges = np.linspace(0.0, 1.0, _TABLE_CELLS + 1)
    x, w = gauss_legendre(_CELL_NODES, 0.0, 1.0)
    h = edges[1] - edges[0]
    nodes = edges[:-1, None] + h * x[None, :]
    cell = (dt_dv(nodes.ravel()).reshape(nodes.shape) * (h * w)[None, :]).sum(axis=1)
    times = np.concatenate([[0.0], np.cumsum(cell)])
    return edges, times, dt_dv(edges)


def _former_joint_trajectory(traj: Trajectory, start_time_s: float, mass_kg: float,
                             points: int = 100):
    from builtin_interfaces.msg import Duration
    from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

    msg = JointTrajectory()
    msg.header.stamp = s_to_stamp(start_time_s)
    msg.joint_names = list(topics.JOINT_NAMES)
    rel = np.linspace(0.0, traj.duration, max(2, points))
    s = traj.sample(traj.t_start + rel, mass_kg)
    for i, dt in enumerate(rel):
        p = JointTrajectoryPoint()
        p.positions = [float(v) for v in s["theta"][:, i]]
        p.velocities = [float(v) for v in s["thetadot"][:, i]]
        p.accelerations = [float(v) for v in s["thetaddot"][:, i]]
        p.effort = [float(v) for v in s["tau"][:, i]]
        ns = s_to_ns(float(dt))
        p.time_from_start = Duration(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)
        msg.points.append(p)
    return msg


def _former_spline_fields(traj: Trajectory) -> dict[str, list[float]]:
    return {"knots": [float(v) for v in traj.basis.knots],
            "beta_coefficients": [float(v) for v in traj.gamma_beta],
            "theta1_coefficients": [float(v) for v in traj.gamma_theta[0]],
            "theta2_coefficients": [float(v) for v in traj.gamma_theta[1]],
            "theta3_coefficients": [float(v) for v in traj.gamma_theta[2]]}


# -- trajectories ---------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def trajectories(deterministic: Solution, robust: Solution) -> list[Trajectory]:
    """Stage 0 deterministic and robust, and a stage-j trajectory (s_j = 0.1, t_j = 0.3 s)
    from the robust coefficients: c = 1/(1 - s_j) != 1 enters every sample."""
    r = robust.trajectory
    return [deterministic.trajectory, r,
            Trajectory(r.gamma_beta, r.gamma_theta, 0.3, 0.1, r.config)]


def _fresh(traj: Trajectory) -> Trajectory:
    """The same trajectory without any cached table."""
    return Trajectory(traj.gamma_beta, traj.gamma_theta, traj.t_start, traj.s_start,
                      traj.config)


def _close(a, b, tol: float = TOL) -> bool:
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return a.shape == b.shape and bool(np.all(np.abs(a - b) <= tol * np.maximum(1.0, np.abs(b))))


def test_time_table_equals_the_former_evaluation(trajectories) -> None:
    for traj in trajectories:
        new = _fresh(traj)._time_table
        for got, want in zip(new, _former_time_table(traj), strict=True):
            assert _close(got, want), np.max(np.abs(got - want))
    # the comparison can fail: a perturbed beta coefficient changes the table
    t = trajectories[0]
    bent = Trajectory(t.gamma_beta * (1.0 + 1e-9), t.gamma_theta, t.t_start, t.s_start, t.config)
    assert not _close(bent._time_table[1], _former_time_table(t)[1])


def test_trajectories_share_one_basis(trajectories) -> None:
    a, b = _fresh(trajectories[0]), _fresh(trajectories[1])
    assert a.basis is b.basis
    s = np.linspace(0.0, 1.0, 333)
    fresh = BSplineBasis(a.basis.intervals, a.basis.order)
    for d in (0, 1, 2):
        np.testing.assert_array_equal(a.basis.evaluate(s, d), fresh.evaluate(s, d))


@pytest.mark.parametrize("points", [2, 7, 100])
def test_joint_trajectory_fill_equals_the_former_loop(trajectories, points: int) -> None:
    for k, traj in enumerate(trajectories):
        start, mass = 12.25 + k, (7.5, 0.4, 14.9)[k]
        new = conv.joint_trajectory_msg(_fresh(traj), start, mass, points)
        old = _former_joint_trajectory(_fresh(traj), start, mass, points)
        assert new.header.stamp == old.header.stamp
        assert list(new.joint_names) == list(old.joint_names)
        assert len(new.points) == len(old.points) == max(2, points)
        for p, q in zip(new.points, old.points, strict=True):
            for field in ("positions", "velocities", "accelerations", "effort"):
                assert len(getattr(p, field)) == 3
                assert _close(getattr(p, field), getattr(q, field)), field
            assert p.time_from_start == q.time_from_start


def test_joint_trajectory_fill_is_the_sampled_state(trajectories) -> None:
    """The filled values are the trajectory's samples (a wrong transpose would fail)."""
    traj = _fresh(trajectories[2])
    msg = conv.joint_trajectory_msg(traj, 0.0, 3.0, 5)
    t = traj.t_start + np.linspace(0.0, traj.duration, 5)
    s = traj.sample(t, 3.0)
    for i, p in enumerate(msg.points):
        assert _close(p.positions, s["theta"][:, i])
        assert _close(p.effort, s["tau"][:, i])
    assert math.isclose(msg.points[-1].time_from_start.sec
                        + 1e-9 * msg.points[-1].time_from_start.nanosec, traj.duration,
                        abs_tol=1e-9)


def test_spline_fields_equal_the_former_fill(trajectories) -> None:
    for traj in trajectories:
        msg = conv.trajectory_to_msg(traj, 1.5)
        for field, want in _former_spline_fields(traj).items():
            assert list(getattr(msg, field)) == want, field
        assert msg.duration_s == _former_time_table(traj)[1][-1]
        back = conv.msg_to_trajectory(msg, traj.config, time_origin_s=1.5 - traj.t_start)
        assert _close(back.gamma, traj.gamma)


# -- the node: deferred publications --------------------------------------------------------------
@pytest.fixture
def planner5(ros_context, ros_executor, solver):
    """A scenario-5 planner node around a solve-only service."""
    from rclpy.parameter import Parameter

    from aostp_planner.planner_node import PlannerNode
    from aostp_planner.planner_service import PlannerService, ServiceLimits

    service = PlannerService(solver.config, 5, {}, solver=solver,
                             limits=ServiceLimits(solve_time_limit_s=120.0))
    node = PlannerNode(context=ros_context, service=service, parameter_overrides=[
        Parameter("scenario", value=5), Parameter("require_databases", value=False)])
    ros_executor.add_node(node)
    yield node
    if node in ros_executor.get_nodes():        # not yet destroyed by the test
        ros_executor.remove_node(node)
        node.destroy_node()


def _diagnostics_probe(make_node) -> tuple[object, list[str]]:
    from diagnostic_msgs.msg import DiagnosticArray

    probe = make_node("diag_probe")
    texts: list[str] = []
    probe.create_subscription(
        DiagnosticArray, topics.DIAGNOSTICS,
        lambda msg: texts.extend(st.message for st in msg.status), topics.diagnostics_qos())
    return probe, texts


def test_refused_request_answers_first_then_diagnoses(planner5, make_node,
                                                      ros_executor) -> None:
    from aostp_msgs.srv import PlanTrajectory

    _, texts = _diagnostics_probe(make_node)
    assert spin_until(ros_executor,
                      lambda: planner5.diagnostics.publisher.get_subscription_count() > 0, 5.0)
    bad = PlanTrajectory.Request(scenario=5, stage=0, mass_mean_kg=float("nan"))
    res = planner5._on_plan(bad, PlanTrajectory.Response())
    assert not res.success and "mass_mean_kg" in res.message
    assert len(planner5._deferred) == 1          # the /diagnostics entry, not yet published
    assert spin_until(ros_executor, lambda: any("plan request refused" in t for t in texts),
                      5.0), texts
    assert planner5._deferred == []


def test_deferred_work_runs_in_order_and_at_shutdown(planner5, ros_executor) -> None:
    done: list[int] = []
    for k in range(3):
        planner5._defer(lambda k=k: done.append(k))
    assert done == []
    assert spin_until(ros_executor, lambda: len(done) == 3, 5.0)
    assert done == [0, 1, 2]
    planner5._defer(lambda: done.append(3))
    ros_executor.remove_node(planner5)
    planner5.destroy_node()                      # no executor turn: flushed here
    assert done == [0, 1, 2, 3]


# -- the watchdog runs only while a bag waits for an input ----------------------------------------
def test_scheduler_idle_while_nothing_is_owed() -> None:
    from aostp_common.scenarios import SCENARIOS
    from aostp_planner.stage1_scheduler import Stage1Scheduler

    sched = Stage1Scheduler(SCENARIOS[5], pickup_dwell_s=1.25, t_1=0.2, watchdog_grace_s=0.1,
                            lockstep=False, input_timeout_s=10.0, ros_now=lambda: 100.0,
                            wall_now=lambda: 5000.0)
    assert sched.idle()
    sched.at_pickup("a", 100.0)
    assert sched.idle()                         # the start time alone is no wait
    sched.await_stage0("a", 100.0, 5000.0)
    assert not sched.idle()
    sched.stop_awaiting("a")
    assert sched.idle()
    assert sched.picked("a", 101.25, 5000.0)
    assert not sched.idle()                     # stage 1 owed
    sched.pending("a").decided = True
    assert sched.idle()
    assert sched.picked("b", 101.25, 5000.0) and not sched.idle()
    sched.forget("b")
    assert sched.idle()


def test_watchdog_timer_paused_when_idle(planner5, make_node, ros_executor) -> None:
    """No bag: the 10 ms watchdog is off; PICKED turns it on; the watchdog's NO_CORRECTION
    (no estimate came) leaves nothing owed and turns it off again."""
    from aostp_common.stamps import s_to_stamp
    from aostp_msgs.msg import BagEvent, PlannerVerdict

    timer = planner5._watchdog_timer
    assert timer.is_canceled()
    probe = make_node("watch_probe")
    verdicts: list = []
    probe.create_subscription(PlannerVerdict, topics.PLANNER_VERDICT, verdicts.append,
                              topics.planner_verdict_qos())
    events = probe.create_publisher(BagEvent, topics.BAG_EVENT, topics.bag_event_qos())
    assert spin_until(ros_executor, lambda: events.get_subscription_count() > 0
                      and planner5.pub_verdict.get_subscription_count() > 0, 5.0)
    now = planner5.get_clock().now().nanoseconds * 1e-9
    t_0 = now - 0.25           # t_0 + t_1 + grace (0.1 s default) already past
    msg = BagEvent(tag_number="0220000099", event=BagEvent.PICKED, stamp=s_to_stamp(t_0))
    msg.header.stamp = s_to_stamp(t_0)
    events.publish(msg)
    assert spin_until(ros_executor, lambda: not timer.is_canceled() or verdicts, 5.0)
    assert spin_until(ros_executor, lambda: verdicts, 5.0)
    assert verdicts[0].stage == 1 and verdicts[0].cause != 0    # NO_CORRECTION by the watchdog
    assert spin_until(ros_executor, timer.is_canceled, 2.0)
