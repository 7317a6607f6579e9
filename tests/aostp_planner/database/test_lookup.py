"""Real-time lookup: exact at grid points, first order where it helps, verified, fallbacks."""

from __future__ import annotations

import numpy as np
import pytest

from aostp_planner.config import default_config
from aostp_planner.database.lookup import TrajectoryDatabase
from aostp_planner.database.storage import load_database
from aostp_planner.solve import AostpSolver


@pytest.fixture(scope="module")
def database(tiny, tiny_file) -> TrajectoryDatabase:
    spec, _, _ = tiny
    config = default_config()
    return TrajectoryDatabase(spec, config, load_database(tiny_file, spec, config))


def test_lookup_at_grid_points_returns_the_stored_solution(database, tiny) -> None:
    _, records, _ = tiny
    for rec, mass in zip(records, database.spec.axes[0].values, strict=True):
        result = database.lookup({"mass": float(mass)})
        assert result.verified
        assert result.method in ("order0", "order1")
        np.testing.assert_allclose(result.x, rec.x, atol=1e-12)
        assert result.check.objective == pytest.approx(rec.objective, rel=1e-7)


def test_first_order_beats_zeroth_order_off_grid(database) -> None:
    solver = AostpSolver()
    improved = 0
    for mass in (7.013, 7.027, 7.036):
        result = database.lookup({"mass": mass})
        assert result.verified and not result.singular
        truth = solver.solve(solver.stage0_input(solver.config.mass_model(mass)),
                             warm=result.solution)
        node = int(round((mass - 7.0) / 0.01))
        zeroth = database.contents.x[node]
        err0 = np.linalg.norm(zeroth - truth.x)
        err1 = np.linalg.norm(result.x - truth.x)
        assert err1 <= err0 + 1e-12
        improved += err1 < 0.2 * err0
    assert improved >= 2
    # and the answer is a feasible trajectory for the query's own mass
    assert result.check.max_violation <= 1e-6


def test_answer_is_checked_against_the_solver_verification(database) -> None:
    result = database.lookup({"mass": 7.024})
    full = result.solution.verification
    assert full.ok
    assert result.check.duration == pytest.approx(result.solution.trajectory.duration, rel=1e-7)


def test_out_of_range_and_nan_are_refused(database) -> None:
    for values in ({"mass": 9.0}, {"mass": 6.98}, {"mass": float("nan")}, {}):
        result = database.lookup(values)
        assert result.method == "out_of_range"
        assert not result.verified and result.x is None
        assert result.reason


def test_singular_interval_uses_the_verified_neighbour(database) -> None:
    database.singular[2] = True
    try:
        result = database.lookup({"mass": 7.025})
        assert result.singular
        assert result.method == "neighbour"
        assert result.verified
    finally:
        database.singular[2] = False


def test_fallback_solves_when_no_candidate_verifies(database, monkeypatch) -> None:
    from aostp_planner.fast_verify import QuickCheck

    def never_ok(*args, **kwargs):
        return QuickCheck(1.0, 2.0, 0.0, 1.0, 1.0, 1.0)

    monkeypatch.setattr(database, "_candidate", never_ok)
    result = database.lookup({"mass": 7.021})
    assert result.method == "solve"
    assert result.verified and result.solution.verified


def test_slightly_outside_the_grid_is_extrapolated_and_verified(database) -> None:
    """Up to 1.5 steps beyond the last node: expanded from the boundary node, verified."""
    result = database.lookup({"mass": 7.048})
    assert result.verified and result.method in ("order0", "order1")
    np.testing.assert_allclose(result.x, database.predict(4, {"mass": 7.048},
                                                          database.first_right[3]), atol=1e-12)


def test_database5_extrapolates_sigma_to_the_estimators_standard_error() -> None:
    """sigma beyond DB 5's 0.02-0.06 kg: first order from the edge is exact, up to 0.12 kg."""
    solver = AostpSolver()
    db = TrajectoryDatabase.load(5, solver=solver)
    query = {"mass_mean": 7.5, "mass_sigma": 0.10}
    result = db.lookup(query, allow_solve=False)
    assert result.verified and result.method == "order1"
    truth = solver.solve(db.input_for(query), warm=result.solution)
    assert truth.verified
    assert result.solution.objective == pytest.approx(truth.objective, rel=1e-9)
    beyond = db.lookup({"mass_mean": 7.5, "mass_sigma": 0.125}, allow_solve=False)
    assert beyond.method == "out_of_range" and not beyond.verified
