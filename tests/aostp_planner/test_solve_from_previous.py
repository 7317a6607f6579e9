"""Stage 1 started from the remainder of the previous stage (remainder fit, multipliers)."""

from __future__ import annotations

import numpy as np
import pytest

from aostp_planner.solve import AostpSolver, Solution


def test_remainder_guess_continues_the_previous_path(solver: AostpSolver,
                                                     robust: Solution) -> None:
    inp = solver.stage1_input(robust.trajectory, 0.2, solver.config.mass_model(7.0, 0.04))
    x = solver.problem.remainder_guess(inp, robust.trajectory)
    guess = solver.trajectory(inp, x)
    sigma = np.linspace(0.0, 1.0, 301)
    s_global = inp.start.s + sigma * (1.0 - inp.start.s)
    prev = robust.trajectory.path(s_global)  # theta_0R starts at s = 0
    new = guess.path(sigma)
    # the knots of the two stages differ: the fit is close, not exact (measured 0.011 rad,
    # 0.017 1/s^2 against 0.78 rad, 1.77 1/s^2 for the default guess)
    np.testing.assert_allclose(new[0], prev[0], atol=0.02)       # theta [rad]
    np.testing.assert_allclose(new[3], prev[3], atol=0.04)       # beta [1/s^2]
    far = solver.trajectory(inp, solver.problem.initial_guess(inp)).path(sigma)
    assert np.max(np.abs(far[0] - prev[0])) > 0.2
    assert np.max(np.abs(far[3] - prev[3])) > 0.5


def test_multipliers_move_to_the_nearest_stage_1_point(solver: AostpSolver,
                                                       robust: Solution) -> None:
    inp = solver.stage1_input(robust.trajectory, 0.2, solver.config.mass_model(7.0, 0.04))
    lam = solver.problem.transfer_multipliers(inp, 0.0, robust.lam_g)
    layout = solver.problem.row_layout
    active = [r for r in np.nonzero(np.abs(robust.lam_g) > 1e-6)[0]
              if solver.problem.collocation[layout[r][2]] > inp.start.s]
    moved = {(layout[r][0], layout[r][1]) for r in np.nonzero(np.abs(lam) > 1e-6)[0]}
    assert {(layout[r][0], layout[r][1]) for r in active} <= moved
    kept = sum(robust.lam_g[r] for r in active)
    assert np.sum(lam[np.abs(lam) > 1e-6]) == pytest.approx(kept, rel=1e-6)


def test_stage_1_from_previous_reaches_the_optimum_of_the_stage_0_start(
        solver: AostpSolver, robust: Solution) -> None:
    inp = solver.stage1_input(robust.trajectory, 0.2, solver.config.mass_model(7.0, 0.04))
    fast = solver.solve(inp, previous=robust)
    before = solver.solve(inp, x0=robust.x)
    assert fast.verified and "remainder" in fast.status
    assert fast.objective == pytest.approx(before.objective, rel=1e-6)
    assert fast.iterations < before.iterations
    th0, qd0, _ = robust.trajectory.kinematic_state(0.2)
    th1, qd1, _ = fast.trajectory.kinematic_state(0.2)
    np.testing.assert_allclose(th1, th0, atol=1e-12)
    np.testing.assert_allclose(qd1, qd0, atol=1e-9)


def test_a_failed_start_from_previous_falls_back_to_the_cold_solve(
        solver: AostpSolver, robust: Solution, monkeypatch: pytest.MonkeyPatch) -> None:
    inp = solver.stage1_input(robust.trajectory, 0.2, solver.config.mass_model(7.0, 0.04))
    monkeypatch.setattr(solver.problem, "remainder_guess",
                        lambda inp, previous: np.full(21, np.nan))
    sol = solver.solve(inp, previous=robust)
    assert sol.verified
    assert "cold" in sol.status
    assert sol.objective == pytest.approx(solver.solve(inp).objective, rel=1e-9)


def test_previous_is_ignored_when_x0_is_given(solver: AostpSolver, robust: Solution) -> None:
    inp = solver.stage1_input(robust.trajectory, 0.2, solver.config.mass_model(4.0, 0.04))
    a = solver.solve(inp, x0=robust.x, previous=robust)
    assert "remainder" not in a.status and a.verified
