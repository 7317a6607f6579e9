"""KKT sensitivities (8.36) against central finite differences of warm re-solves."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from aostp_planner.problem import PlanningInput, StartState
from aostp_planner.sensitivity import sensitivities
from aostp_planner.solve import AostpSolver, Solution


def perturbed(inp: PlanningInput, component: str, delta: float) -> PlanningInput:
    m = inp.mass
    st = inp.start
    if component in ("mass", "mass_mean"):
        return PlanningInput(st, inp.theta_f, dataclasses.replace(m, mean=m.mean + delta))
    if component == "mass_sigma":
        return PlanningInput(st, inp.theta_f, dataclasses.replace(m, sigma=m.sigma + delta))
    index = int(component[-1]) - 1
    if component.startswith("theta_f"):
        tf = list(inp.theta_f)
        tf[index] += delta
        return PlanningInput(st, tuple(tf), m)
    field = "thetadot" if component.startswith("thetadot_j") else "theta"
    values = list(getattr(st, field))
    values[index] += delta
    start = StartState(**{**st.__dict__, field: tuple(values)})
    return PlanningInput(start, inp.theta_f, m)


def finite_difference(solver: AostpSolver, sol: Solution, component: str,
                      h: float = 1e-4) -> np.ndarray:
    plus = solver.solve(perturbed(sol.input, component, h), warm=sol)
    minus = solver.solve(perturbed(sol.input, component, -h), warm=sol)
    assert plus.margins == sol.margins and minus.margins == sol.margins
    assert [a[:3] for a in plus.active] == [a[:3] for a in sol.active]
    return (plus.x - minus.x) / (2 * h)


def relative_error(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.linalg.norm(a - b) / np.linalg.norm(b))


@pytest.mark.parametrize("component", ["mass", "theta_f1", "theta_f2", "theta_f3"])
def test_deterministic_stage0(solver: AostpSolver, deterministic: Solution,
                              component: str) -> None:
    sens = sensitivities(solver, deterministic, (component,))
    assert sens.weakly_active_rows == 0
    fd = finite_difference(solver, deterministic, component)
    assert relative_error(sens.derivatives[component], fd) < 1e-4


@pytest.mark.parametrize("component", ["mass_mean", "mass_sigma"])
def test_robust_stage0(solver: AostpSolver, robust: Solution, component: str) -> None:
    sens = sensitivities(solver, robust, (component,))
    fd = finite_difference(solver, robust, component)
    assert relative_error(sens.derivatives[component], fd) < 1e-4


@pytest.mark.parametrize("component", ["mass_mean", "mass_sigma", "theta_j3", "thetadot_j1"])
def test_stage1(solver: AostpSolver, robust: Solution, component: str) -> None:
    stage1 = solver.solve(solver.stage1_input(robust.trajectory, 0.2,
                                              solver.config.mass_model(7.5, 0.04)), x0=robust.x)
    sens = sensitivities(solver, stage1, (component,))
    fd = finite_difference(solver, stage1, component)
    assert relative_error(sens.derivatives[component], fd) < 1e-4


def test_first_order_prediction_beats_zeroth_order(solver: AostpSolver,
                                                   deterministic: Solution) -> None:
    sens = sensitivities(solver, deterministic, ("mass",))
    target = solver.solve(solver.stage0_input(solver.config.mass_model(7.55)),
                          warm=deterministic)
    zeroth = np.linalg.norm(deterministic.x - target.x)
    first = np.linalg.norm(deterministic.x + 0.05 * sens.derivatives["mass"] - target.x)
    assert first < 0.05 * zeroth
