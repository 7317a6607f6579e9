"""The condensed primal-dual interior-point method as the cold-solve method (opt-in)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from aostp_planner.solve import AostpSolver, Solution


@pytest.fixture(scope="module")
def ipm_solver(solver: AostpSolver) -> AostpSolver:
    cfg = solver.config
    return AostpSolver(cfg.with_problem(
        solver=replace(cfg.problem.solver, cold_method="condensed_ipm")))


def test_condensed_ipm_returns_a_verified_kkt_point(ipm_solver: AostpSolver,
                                                    deterministic: Solution) -> None:
    inp = ipm_solver.stage0_input(ipm_solver.config.mass_model(7.5))
    sol = ipm_solver.solve(inp)
    assert sol.verified
    assert "Condensed_IPM_Converged" in sol.status
    p = inp.parameter_vector(ipm_solver.config.problem.k_t, ipm_solver.config.problem.k_e)
    sens = ipm_solver._sens(sol.x, p, sol.lam_g)
    _, grad = ipm_solver._newton._grad_f(sol.x, p)
    stationarity = grad.full().ravel() + sens[2].full().T @ sol.lam_g
    assert np.max(np.abs(stationarity)) < 1e-6
    lbg, ubg = ipm_solver.problem.constraint_bounds(sol.margins)
    g = np.asarray(ipm_solver.constraint_function(sol.x, p)).ravel()
    span = np.maximum(1.0, np.abs(np.where(sol.lam_g > 0, ubg, lbg)))
    bound = np.where(sol.lam_g > 0, ubg, lbg)
    active = np.abs(sol.lam_g) > 1e-6
    assert np.all(np.abs(g[active] - bound[active]) / span[active] < 1e-6)
    # on the nominal deterministic input it is IPOPT's optimum (elsewhere it may be another)
    assert sol.objective == pytest.approx(deterministic.objective, rel=1e-6)


def test_an_infeasible_start_falls_back_to_ipopt(ipm_solver: AostpSolver,
                                                 deterministic: Solution) -> None:
    inp = deterministic.input
    x0 = ipm_solver.problem.initial_guess(inp, bend=(4.0, 0.0, 0.0))  # joint 1 past its limit
    sol = ipm_solver.solve(inp, x0=x0)
    assert "condensed IPM: start point not strictly feasible" in sol.status
    assert sol.verified


def test_ipopt_stays_the_default_cold_method(solver: AostpSolver,
                                             deterministic: Solution) -> None:
    assert solver.config.problem.solver.cold_method == "ipopt"
    assert "Condensed" not in deterministic.status


def test_the_time_limit_holds_for_the_condensed_ipm(ipm_solver: AostpSolver,
                                                    deterministic: Solution) -> None:
    limited = ipm_solver.with_time_limit(1e-3)
    sol = limited.solve(deterministic.input)
    assert not sol.verified
    assert sol.status.startswith("Maximum_WallTime_Exceeded (condensed IPM)")
