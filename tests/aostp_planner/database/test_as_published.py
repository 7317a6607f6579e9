"""The as-published build: one record per point that the storage reads back, failed points
kept as failed, continuation warm from the previous verified point of the line."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from planner_db_helpers import tiny_spec

from aostp_planner.config import default_config
from aostp_planner.database.as_published import build_as_published, solver_tolerance
from aostp_planner.database.build import STATUS_FAILED, STATUS_OK
from aostp_planner.database.storage import load_database, save_database
from aostp_planner.errors import InputError
from aostp_planner.problem import AostpProblem
from aostp_planner.solve import AostpSolver

FAIL_MASS = 7.02  # kg: the middle point of the tiny grid, made to fail in the spied builds


@pytest.fixture(scope="module")
def spied(request):
    """AostpSolver.solve wrapped: every call recorded as (mass, warm mass or None, x0 given),
    and the solve at FAIL_MASS returned unverified."""
    calls: list[tuple[float, float | None, bool]] = []
    original = AostpSolver.solve

    def solve(self, inp, **kwargs):
        warm = kwargs.get("warm")
        calls.append((round(inp.mass.mean, 6), None if warm is None
                      else round(warm.input.mass.mean, 6), kwargs.get("x0") is not None))
        sol = original(self, inp, **kwargs)
        if abs(inp.mass.mean - FAIL_MASS) < 1e-9:
            sol = dataclasses.replace(sol, success=False)
        return sol

    mp = pytest.MonkeyPatch()
    mp.setattr(AostpSolver, "solve", solve)
    request.addfinalizer(mp.undo)
    return calls


@pytest.fixture(scope="module")
def continuation(spied):
    spied.clear()
    spec = tiny_spec(2, 7.0, 7.04)
    result = build_as_published(spec, default_config(), "continuation")
    return spec, result, list(spied)


def test_continuation_warm_starts_from_the_previous_verified_point(continuation) -> None:
    spec, result, calls = continuation
    masses = [7.0, 7.01, 7.02, 7.03, 7.04]
    assert [c[0] for c in calls] == masses
    assert calls[0] == (7.0, None, True)                    # the line's first: fixed start
    assert [c[1] for c in calls[1:]] == [7.0, 7.01, 7.01, 7.03]  # 7.02 failed: skipped
    assert [r.method for r in result.records] == ["fixed_start"] + ["continuation"] * 4


def test_a_point_that_does_not_verify_is_recorded_failed(continuation) -> None:
    spec, result, _ = continuation
    status = [r.status for r in result.records]
    assert status == [STATUS_OK, STATUS_OK, STATUS_FAILED, STATUS_OK, STATUS_OK]
    assert np.all(np.isnan(result.records[2].jacobian))


def test_independent_records_are_saved_and_read_back(tmp_path) -> None:
    spec = tiny_spec(2, 7.05, 7.06)  # not FAIL_MASS: the spy of this module may be active
    config = default_config()
    result = build_as_published(spec, config, "independent")
    assert [r.flat for r in result.records] == list(range(spec.size))
    assert {r.method for r in result.records} == {"fixed_start"}
    assert all(r.status == STATUS_OK and r.cpu_s > 0.0 for r in result.records)
    path = tmp_path / "s2.npz"
    n_rows = len(AostpProblem(config).row_layout)
    save_database(path, spec, config, result.records, result.reference, n_rows, result.stats)
    back = load_database(path, spec, config)
    np.testing.assert_array_equal(back.x, np.stack([r.x for r in result.records]))
    assert back.manifest["as_published"] == "independent" and back.manifest["failed"] == 0


def test_bad_mode_and_tolerance_are_one_clear_error() -> None:
    with pytest.raises(InputError, match="mode"):
        build_as_published(tiny_spec(), default_config(), "best_of")
    with pytest.raises(InputError, match="tolerance"):
        solver_tolerance(default_config(), 0.0)
    loose = solver_tolerance(default_config(), 1e-4)
    assert loose.problem.solver.tol == 1e-4 and loose.problem_hash() != \
        default_config().problem_hash()
