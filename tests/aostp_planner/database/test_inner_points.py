"""Optima stored inside intervals: the lookup answers there without its fallback."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from aostp_planner.config import default_config
from aostp_planner.database.jumps import FALLBACK_METHODS, complete_intervals
from aostp_planner.database.lookup import INNER_REASON, TrajectoryDatabase
from aostp_planner.database.storage import default_path, load_database, write_inner_points


def _midpoint(db: TrajectoryDatabase, left: int) -> dict[str, float]:
    c = db.contents
    return {"mass": float(0.5 * (c.inputs[left, 0] + c.inputs[left + 1, 0]))}


@pytest.fixture(scope="module")
def scenario2() -> TrajectoryDatabase:
    path = default_path(2)
    if not path.exists():
        pytest.skip("no scenario-2 database")
    return TrajectoryDatabase.load(2)


def test_an_interval_whose_midpoint_needed_the_fallback_is_answered_after_completion(
        scenario2: TrajectoryDatabase, tmp_path: Path) -> None:
    db = scenario2
    unanswered = [left for left in range(db.spec.size - 1)
                  if (r := db.lookup(_midpoint(db, left), allow_solve=False)).method
                  in FALLBACK_METHODS or not r.verified]
    if not unanswered:
        pytest.skip("every midpoint of this database is answered from its nodes")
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
    other = 0 if left else 1
    a = again.lookup(_midpoint(db, other), allow_solve=False)
    b = TrajectoryDatabase.load(2, default_config()).lookup(_midpoint(db, other),
                                                            allow_solve=False)
    assert a.method == b.method and np.array_equal(a.x, b.x)
