"""Shared fixtures of the planner tests: one compiled solver per test session."""

from __future__ import annotations

import pytest

from aostp_planner.solve import AostpSolver, Solution


@pytest.fixture(scope="session")
def solver() -> AostpSolver:
    return AostpSolver()


@pytest.fixture(scope="session")
def deterministic(solver: AostpSolver) -> Solution:
    """Scenario 1: known mass 7.5 kg, nominal start and end of section 8.1."""
    return solver.solve(solver.stage0_input(solver.config.mass_model(7.5)))


@pytest.fixture(scope="session")
def robust(solver: AostpSolver) -> Solution:
    """Scenario 3 / theta_0R: mean 7.5 kg, sigma 2.5 kg, normal, alpha 0.9973."""
    return solver.solve(solver.stage0_input(solver.config.mass_model(7.5, 2.5)))
