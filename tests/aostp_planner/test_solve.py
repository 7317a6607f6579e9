"""The AOSTP NLP solved by IPOPT: Table 11.1, feasibility, optimality, chance constraints."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

from aostp_planner.config import default_config
from aostp_planner.errors import InputError
from aostp_planner.mass_model import MassModel, chance_interval
from aostp_planner.model.dynamics import torque_split
from aostp_planner.problem import PlanningInput, StartState
from aostp_planner.solve import AostpSolver, Solution

# Table 11.1 of the dissertation: run time [s], energy [V^2 s], objective.
TABLE_11_1 = {1: (1.349, 8.691, 2.084), 3: (1.350, 8.720, 2.088)}


def torque_ratio(solution: Solution, mass: float, points: int = 4000) -> np.ndarray:
    """max_t |tau_i(mass)| / tau_max_i per joint, on a grid finer than the check grid."""
    traj = solution.trajectory
    th, qd, qdd = traj.kinematic_state(np.linspace(traj.t_start, traj.t_end, points))
    tau0, tau1 = torque_split(traj.config.robot, th, qd, qdd)
    return np.max(np.abs(tau0 + mass * tau1), axis=1) / np.asarray(traj.config.limits.tau_max)


@pytest.mark.parametrize("scenario", [1, 3])
def test_table_11_1_is_reproduced(solver: AostpSolver, scenario: int,
                                  deterministic: Solution, robust: Solution) -> None:
    sol = deterministic if scenario == 1 else robust
    t_f, energy, objective = TABLE_11_1[scenario]
    assert sol.verified
    assert sol.objective <= objective
    assert sol.duration == pytest.approx(t_f, rel=0.01)
    assert sol.energy == pytest.approx(energy, rel=0.015)
    assert sol.objective == pytest.approx(0.9 * sol.duration + 0.1 * sol.energy, rel=1e-9)


def test_solution_satisfies_every_limit_on_the_check_grid(deterministic: Solution,
                                                          robust: Solution) -> None:
    for sol in (deterministic, robust):
        assert sol.verification.check_points >= 2000
        assert sol.verification.max_violation <= 1e-6
        assert sol.verification.min_beta > 0.0
        # the only active constraint at the dissertation's settings: thetadot_1 = 3 rad/s
        assert {(kind, joint) for kind, joint, _, _ in sol.active} == {("thetadot_sq", 0)}


def test_kkt_conditions_hold_at_the_solution(solver: AostpSolver, robust: Solution) -> None:
    x, p = solver.problem.symbols
    e = solver.problem.expressions
    lam = ca.MX.sym("lam", e["g"].shape[0])
    grad = ca.Function("grad", [x, p, lam], [ca.gradient(e["f"] + ca.dot(lam, e["g"]), x)])
    pv = robust.input.parameter_vector(0.9, 0.1)
    stationarity = np.asarray(grad(robust.x, pv, robust.lam_g)).ravel()
    assert np.max(np.abs(stationarity)) < 1e-7
    lbg, ubg = solver.problem.constraint_bounds(robust.margins)
    g = np.asarray(solver.constraint_function(robust.x, pv)).ravel()
    assert np.all(g <= ubg + 1e-7 * np.maximum(1, np.abs(ubg)))
    assert np.all(g >= lbg - 1e-7 * np.maximum(1, np.abs(lbg)))
    # sign of the multipliers: upper-bound rows >= 0, lower-bound rows <= 0 (CasADi convention)
    near_upper = np.abs(g - ubg) < np.abs(g - lbg)
    assert np.all(robust.lam_g[near_upper] >= -1e-8)
    assert np.all(robust.lam_g[~near_upper] <= 1e-8)


def test_robust_trajectory_differs_from_the_deterministic_one(deterministic: Solution,
                                                              robust: Solution) -> None:
    assert not np.allclose(deterministic.x, robust.x, atol=1e-4)
    assert robust.energy != pytest.approx(deterministic.energy, rel=1e-4)


def test_chance_interval_is_the_three_sigma_assignment() -> None:
    lo, hi = chance_interval(7.5, 2.5, "normal", 0.9973)
    assert (lo, hi) == pytest.approx((0.0, 15.0), abs=1e-3)
    lo, hi = chance_interval(7.5, 2.5, "uniform", 0.9973)
    assert hi - 7.5 == pytest.approx(np.sqrt(3) * 2.5 * 0.9973)
    assert chance_interval(4.0, 0.0, "normal", 0.9973) == (4.0, 4.0)


def test_chance_constraint_binds_and_protects_the_whole_interval() -> None:
    """With a tight joint-3 torque limit the robust plan keeps it at both interval ends,
    while the plan for the mean mass alone breaks it for heavy bags."""
    config = default_config().with_limits(tau_max=(1134.0, 1890.0, 170.0))
    solver = AostpSolver(config)
    mass = config.mass_model(10.0, 1.5)
    lo, hi = mass.interval
    robust = solver.solve(solver.stage0_input(mass))
    assert robust.verified
    assert ("tau_hi", 2) in {(k, j) for k, j, _, _ in robust.active}
    assert torque_ratio(robust, hi)[2] == pytest.approx(1.0, abs=1e-4)
    assert torque_ratio(robust, lo)[2] < 1.0 + 1e-4
    assert torque_ratio(robust, 16.0)[2] > 1.01  # outside the interval nothing is promised
    mean_only = solver.solve(solver.stage0_input(solver.config.mass_model(10.0)))
    assert mean_only.verified
    assert torque_ratio(mean_only, hi)[2] > 1.05
    assert robust.duration > mean_only.duration  # the guarantee costs time


def test_stage_1_replans_from_the_state_at_t1(solver: AostpSolver, robust: Solution) -> None:
    inp = solver.stage1_input(robust.trajectory, 0.2, solver.config.mass_model(4.0, 0.04))
    sol = solver.solve(inp, x0=robust.x)
    assert sol.verified
    assert sol.input.start.stage == 1
    th0, qd0, _ = robust.trajectory.kinematic_state(0.2)
    th1, qd1, _ = sol.trajectory.kinematic_state(0.2)
    np.testing.assert_allclose(th1, th0, atol=1e-12)
    np.testing.assert_allclose(qd1, qd0, atol=1e-9)
    assert sol.trajectory.t_start == 0.2
    assert sol.t_f == pytest.approx(0.2 + sol.duration)
    # a lighter bag than the prior: the corrected plan is not slower than the robust one
    assert sol.t_f <= robust.t_f + 1e-6


@pytest.mark.parametrize("delta", [0.01, 0.3])
def test_newton_fast_path_reaches_the_ipopt_optimum(solver: AostpSolver,
                                                    deterministic: Solution,
                                                    delta: float) -> None:
    inp = solver.stage0_input(solver.config.mass_model(7.5 + delta))
    fast = solver.solve(inp, warm=deterministic)
    ipopt = solver.solve(inp, warm=deterministic, newton=False)
    assert fast.status == "Newton_Converged"
    assert fast.verified and ipopt.verified
    np.testing.assert_allclose(fast.x, ipopt.x, atol=1e-6)
    assert fast.objective == pytest.approx(ipopt.objective, rel=1e-8)
    assert [a[:3] for a in fast.active] == [a[:3] for a in ipopt.active]


def test_newton_fast_path_refuses_a_changed_active_set(solver: AostpSolver) -> None:
    """From a plan whose torque row is active, a much lighter bag frees that row: the
    Newton step must notice (a multiplier changes sign) and IPOPT must answer."""
    config = default_config().with_limits(tau_max=(1134.0, 1890.0, 170.0))
    tight = AostpSolver(config)
    heavy = tight.solve(tight.stage0_input(config.mass_model(10.0, 1.5)))
    assert ("tau_hi", 2) in {(k, j) for k, j, _, _ in heavy.active}
    light = tight.solve(tight.stage0_input(config.mass_model(2.0, 1.5)), warm=heavy)
    assert light.status != "Newton_Converged"
    assert light.verified
    assert ("tau_hi", 2) not in {(k, j) for k, j, _, _ in light.active}


@pytest.mark.parametrize(
    ("mass", "message"),
    [
        (default_config().mass_model(-1.0), "mass mean"),
        (default_config().mass_model(float("nan")), "mass mean"),
        (default_config().mass_model(7.5, -0.1), "standard deviation"),
        (default_config().mass_model(7.5, float("inf")), "standard deviation"),
        (default_config().mass_model(7.5, 1.0, "cauchy"), "distribution"),
    ],
)
def test_invalid_mass_is_refused(solver: AostpSolver, mass: MassModel, message: str) -> None:
    with pytest.raises(InputError, match=message):
        solver.solve(solver.stage0_input(mass))


def test_target_outside_the_joint_limits_is_refused(solver: AostpSolver) -> None:
    inp = PlanningInput(StartState((0.0, 0.785, 1.57)), (3.1, 1.0, 0.7),
                        solver.config.mass_model(7.5))
    with pytest.raises(InputError, match="target joint 1"):
        solver.solve(inp)
