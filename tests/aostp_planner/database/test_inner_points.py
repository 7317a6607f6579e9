"""Optima stored inside intervals: the lookup answers there without its fallback."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from aostp_planner.config import default_config
from aostp_planner.database.jumps import FALLBACK_METHODS, complete_intervals
from aostp_planner.database.lookup import INNER_REASON, TrajectoryDatabase
from aostp_planner.database.storage import (
    InnerPoints,
    default_path,
    load_database,
    write_inner_points,
)


def _midpoint(db: TrajectoryDatabase, left: int) -> dict[str, float]:
    c = db.contents
    return {"mass": float(0.5 * (c.inputs[left, 0] + c.inputs[left + 1, 0]))}


def _unanswered(db: TrajectoryDatabase) -> list[int]:
    """Intervals whose midpoint the database answers only by its fallback (or not at all)."""
    return [left for left in range(db.spec.size - 1)
            if (r := db.lookup(_midpoint(db, left), allow_solve=False)).method
            in FALLBACK_METHODS or not r.verified]


@pytest.fixture(scope="module")
def committed2() -> TrajectoryDatabase:
    return TrajectoryDatabase.load(2)


@pytest.fixture()
def scenario2(committed2: TrajectoryDatabase) -> TrajectoryDatabase:
    """The committed database 2 without its stored inner optima (the build before completion)."""
    c = committed2.contents
    stripped = dataclasses.replace(c, inner=InnerPoints.empty(c.x.shape[1],
                                                              c.inner.jacobian.shape[-1]))
    return TrajectoryDatabase(committed2.spec, committed2.config, stripped)


def test_every_midpoint_of_the_committed_database_2_is_answered_from_it(
        committed2: TrajectoryDatabase) -> None:
    assert len(committed2.contents.inner) > 0
    assert _unanswered(committed2) == []


def test_an_interval_whose_midpoint_needed_the_fallback_is_answered_after_completion(
        scenario2: TrajectoryDatabase, tmp_path: Path) -> None:
    db = scenario2
    unanswered = _unanswered(db)
    assert unanswered, "without its inner optima some midpoint needs the fallback"
    left = unanswered[0]
    counts = complete_intervals(db, checks=1, per_interval=1, only={left})
    assert counts == {"intervals": 1, "inner_points": 1, "unsolved": 0}
    result = db.lookup(_midpoint(db, left), allow_solve=False)
    assert result.verified and result.method == "neighbour" and result.reason == INNER_REASON
    # near the midpoint the stored optimum's first-order expansion verifies too
    near = {"mass": _midpoint(db, left)["mass"] + 1e-4}
    assert db.lookup(near, allow_solve=False).verified
    # stored, reloaded, used the same way; the other intervals are answered as before
    out = tmp_path / "scenario2.npz"
    write_inner_points(default_path(2), out, db.contents.inner)
    again = TrajectoryDatabase(db.spec, db.config, load_database(out, db.spec, db.config))
    second = again.lookup(_midpoint(db, left), allow_solve=False)
    assert second.reason == INNER_REASON
    np.testing.assert_array_equal(second.x, result.x)
    stored = set(TrajectoryDatabase.load(2).contents.inner.left.tolist()) | {left}
    other = next(i for i in range(db.spec.size - 1) if i not in stored)
    a = again.lookup(_midpoint(db, other), allow_solve=False)
    b = TrajectoryDatabase.load(2, default_config()).lookup(_midpoint(db, other),
                                                            allow_solve=False)
    assert a.method == b.method and np.array_equal(a.x, b.x)
