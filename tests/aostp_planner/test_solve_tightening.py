"""Verification tightening rounds by active-set Newton instead of warm IPOPT: same answers."""

from __future__ import annotations

from dataclasses import replace

import pytest

from aostp_planner.solve import AostpSolver, Solution


def test_newton_tightening_gives_the_warm_ipopt_answer(solver: AostpSolver,
                                                       deterministic: Solution) -> None:
    cfg = solver.config
    assert cfg.problem.solver.tightening_newton
    ipopt_only = AostpSolver(cfg.with_problem(
        solver=replace(cfg.problem.solver, tightening_newton=False)))
    before = ipopt_only.solve(deterministic.input)
    # the nominal input needs a tightening round (velocity of joint 1 between points)
    assert before.margins and deterministic.margins
    assert deterministic.status.startswith("Newton_Converged (first run: Solve_Succeeded")
    assert "Newton" not in before.status
    assert deterministic.verified and before.verified
    assert deterministic.objective == pytest.approx(before.objective, rel=1e-6)
    assert deterministic.iterations < before.iterations
    assert set(deterministic.margins) == set(before.margins)
    assert {(k, j, J) for k, j, J, _ in deterministic.active} == {
        (k, j, J) for k, j, J, _ in before.active}
