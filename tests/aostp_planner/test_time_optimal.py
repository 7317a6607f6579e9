"""Pure-time retiming along a fixed path (aostp_planner/time_optimal.py), its CLI and its
planner mode: exact knot insertion, a verified retiming that is at least as fast with the
start and end conditions kept, TOPP-RA on the same path as an independent time-optimal
computation, the remainder of a trajectory from t_1, and `aostp plan --kt 1`."""

from __future__ import annotations

import json

import numpy as np
import pytest

from aostp_planner.cli.main import main
from aostp_planner.config import default_config
from aostp_planner.solve import Solution
from aostp_planner.time_optimal import (
    cell_torque_limits,
    expected_energy,
    refine_coefficients,
    remainder,
    retime,
)
from aostp_planner.trajectory import Trajectory, shared_basis


def _interval(sol: Solution) -> tuple[float, float]:
    lo, hi = sol.input.mass.interval
    return max(lo, 0.0), hi


@pytest.fixture(scope="module")
def retimed(robust: Solution) -> Trajectory:
    return retime(robust.trajectory, robust.trajectory.config, _interval(robust))


def test_knot_insertion_is_exact() -> None:
    rng = np.random.default_rng(3)
    coarse = shared_basis(4, 5)
    gamma = rng.normal(size=(3, coarse.size))
    s = rng.uniform(0.0, 1.0, 200)
    for intervals in (8, 32, 128):
        fine = shared_basis(intervals, 5)
        refined = refine_coefficients(gamma, coarse, fine)
        assert refined.shape == (3, fine.size)
        for d in (0, 1, 2):
            np.testing.assert_allclose(refined @ fine.evaluate(s, d).T,
                                       gamma @ coarse.evaluate(s, d).T, atol=1e-9 * 10 ** d)
    with pytest.raises(ValueError, match="cannot refine"):
        refine_coefficients(gamma, coarse, shared_basis(6, 5))


def test_retimed_plan_is_verified_faster_on_the_same_path(robust: Solution,
                                                         retimed: Trajectory) -> None:
    assert retimed.basis.intervals == default_config().problem.time_optimal.intervals
    assert retimed.verify(_interval(robust)).ok
    assert retimed.duration < robust.trajectory.duration - 0.2   # 1.338 s -> 0.99 s measured
    # the same curve: theta at the same path parameter, start and end untouched
    s = np.linspace(0.0, 1.0, 101)
    np.testing.assert_allclose(retimed.path(s)[0], robust.trajectory.path(s)[0], atol=1e-9)
    assert retimed.gamma_beta[0] == pytest.approx(robust.trajectory.gamma_beta[0], abs=1e-12)
    assert retimed.gamma_beta[-1] == 0.0
    assert retimed.t_start == robust.trajectory.t_start
    assert retimed.s_start == robust.trajectory.s_start
    # it uses the limits up: some torque is at its bound
    assert retimed.verify(_interval(robust)).peak_torque_ratio > 0.999


def test_retimed_plan_matches_an_independent_time_optimal_computation(
        robust: Solution, retimed: Trajectory) -> None:
    """TOPP-RA (1000 grid points) on the same path with the torque limits at both ends of the
    chance interval and the velocity limits: equal within 0.5 % (measured: 0.2 % below it,
    TOPP-RA's grid converging from above)."""
    pytest.importorskip("toppra")
    import toppra.algorithm as algo
    import toppra.constraint as constraint

    from aostp_bench.peers import TrajectoryPath
    from aostp_planner.model.dynamics import inverse_dynamics

    config = robust.trajectory.config
    v, tau = np.asarray(config.limits.thetadot_max), np.asarray(config.limits.tau_max)
    cons = [constraint.JointVelocityConstraint(np.stack([-v, v], axis=1))]
    for m in _interval(robust):
        cons.append(constraint.JointTorqueConstraint(
            lambda q, qd, qdd, m=m: np.asarray(inverse_dynamics(
                config.robot, np.asarray(q, float), np.asarray(qd, float),
                np.asarray(qdd, float), m), dtype=float),
            np.stack([-tau, tau], axis=1), np.zeros(3),
            discretization_scheme=constraint.DiscretizationType.Interpolation))
    topp = algo.TOPPRA(cons, TrajectoryPath(retimed), gridpoints=np.linspace(0, 1, 1001),
                       parametrizer="ParametrizeConstAccel").compute_trajectory(0.0, 0.0)
    assert topp is not None
    assert retimed.duration == pytest.approx(topp.duration, rel=5e-3)


def test_bad_mass_interval_is_refused(robust: Solution) -> None:
    with pytest.raises(ValueError, match="mass interval"):
        retime(robust.trajectory, robust.trajectory.config, (-1.0, 2.0))


def test_remainder_continues_the_trajectory_and_retimes_for_a_narrow_mass(
        robust: Solution, retimed: Trajectory) -> None:
    config = robust.trajectory.config
    t_1 = config.problem.nominal.t_1
    rest = remainder(retimed, t_1, config)
    th, qd, _ = retimed.kinematic_state(t_1)
    th1, qd1, _ = rest.kinematic_state(t_1)
    np.testing.assert_allclose(th1, th, atol=1e-9)
    np.testing.assert_allclose(qd1, qd, atol=1e-7)
    assert rest.t_end == pytest.approx(retimed.t_end, abs=1e-6)
    limits = cell_torque_limits(config)
    assert limits[0] < config.limits.tau_max[0]            # the motor's 945 N m on joint 1
    narrow = retime(rest, config, (9.4, 9.6), limits)
    assert narrow.verify((9.4, 9.6)).ok
    assert narrow.duration <= rest.duration
    np.testing.assert_allclose(narrow.kinematic_state(t_1)[1], qd, atol=1e-7)
    assert expected_energy(narrow, config, 9.5, 0.03) > 0.0
    with pytest.raises(ValueError, match="outside"):
        remainder(retimed, retimed.t_end + 1.0, config)


def test_energy_integral_matches_the_nlp(robust: Solution) -> None:
    config = robust.trajectory.config
    assert expected_energy(robust.trajectory, config, 7.5, 2.5) == pytest.approx(
        robust.energy, rel=1e-9)


def test_plan_kt_1_returns_the_retimed_pure_time_plan(capsys) -> None:
    code = main(["plan", "--mean", "7.5", "--sigma", "2.5", "--kt", "1", "--sample", "0.5"])
    out, _ = capsys.readouterr()
    assert code == 0
    result = json.loads(out)
    assert result["time_optimal_retimed"] is True
    assert result["verified"] is True
    assert result["t_f"] < result["nlp_t_f"] - 0.01           # 0.9689 s -> 0.9491 s measured
    assert result["duration"] == result["t_f"]
    config = default_config()
    k = config.problem.time_optimal.intervals + config.problem.order - 1
    assert len(result["gamma"]) == 4 * k
    beta, theta = np.asarray(result["gamma"][:k]), np.asarray(result["gamma"][k:]).reshape(3, k)
    traj = Trajectory(beta, theta, config=config)
    assert traj.duration == pytest.approx(result["t_f"], rel=1e-12)
    sample = traj.sample([0.5], 7.5)
    assert result["samples"][0]["theta"] == pytest.approx(sample["theta"][:, 0].tolist())


def test_planner_service_pure_time_mode_publishes_retimed_verified_references() -> None:
    """Scenario 5 in time_mode pure_time: stage 0 is theta_0R retimed (faster, verified for
    the prior's chance interval), stage 1 continues it from its own state at t_1, retimed for
    the estimate; the energy-weighted default is unchanged; a bad mode is refused."""
    from aostp_planner.errors import InputError
    from aostp_planner.inputs import MassEstimateInput
    from aostp_planner.node_startup import load_databases
    from aostp_planner.planner_service import PlannerService

    config = default_config()
    databases, _ = load_databases(5, config, "", True)
    with pytest.raises(InputError, match="time_mode"):
        PlannerService(config, 5, databases, time_mode="fastest")
    service = PlannerService(config, 5, databases, time_mode="pure_time")
    service.warm_up()
    tag = "0220000001"
    service.at_pickup(tag, 0.0)
    stage0 = service.plan_stage0(tag)
    assert stage0.verified and stage0.solution is not None
    energy_weighted = service.theta_0r
    assert stage0.solution.duration < energy_weighted.duration - 0.2
    assert stage0.solution.trajectory.verify(_interval(energy_weighted)).ok
    assert "pure time" in stage0.reason
    estimate = MassEstimateInput(mean_kg=9.5, standard_error_kg=0.05, valid=True, late=False,
                                 tag_number=tag)
    service.record_estimate(tag, estimate)
    stage1 = service.plan_stage1(tag, estimate)
    assert stage1 is not None and stage1.verified and stage1.solution is not None
    traj, t_1 = stage1.solution.trajectory, service.t_1
    assert traj.t_start == t_1
    assert traj.verify(stage1.solution.input.mass.interval).ok
    th0, qd0, _ = stage0.solution.trajectory.kinematic_state(t_1)
    th1, qd1, _ = traj.kinematic_state(t_1)
    np.testing.assert_allclose(th1, th0, atol=1e-9)
    np.testing.assert_allclose(qd1, qd0, atol=1e-7)
    assert traj.t_end <= stage0.solution.trajectory.t_end + 1e-9


def test_refined_intervals_are_a_multiple_of_the_nlp_intervals() -> None:
    from aostp_planner.config import default_config

    config = default_config()
    assert config.problem.refined_intervals == config.problem.time_optimal.intervals
    assert config.problem.refined_intervals % config.problem.intervals == 0
    assert config.with_problem(intervals=5).problem.refined_intervals % 5 == 0
    assert config.with_problem(intervals=5).problem.refined_intervals >= \
        config.problem.time_optimal.intervals
