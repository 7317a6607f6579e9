"""Verified online solves in a file, and their merge into database 2 as inner optima."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from aostp_planner.config import default_config
from aostp_planner.database.lookup import INNER_REASON, TrajectoryDatabase
from aostp_planner.database.merge import merge_solved
from aostp_planner.database.storage import default_path, load_database, write_inner_points
from aostp_planner.planner_service import PlannerService
from aostp_planner.solve import Solution
from aostp_planner.solved_cache import SolvedCacheError, read_solved, write_solved

#: Between DB 2's nodes 7.30 and 7.31 kg; below its first node 0.15 kg.
INSIDE_KG, OUTSIDE_KG = 7.305, 0.12


@pytest.fixture(scope="module")
def db2() -> TrajectoryDatabase:
    if not default_path(2).exists():
        pytest.skip("no scenario-2 database")
    return TrajectoryDatabase.load(2)


def _deterministic(db: TrajectoryDatabase, mass: float, node: int) -> Solution:
    """A real deterministic stage-0 solve at ``mass`` [kg], warm from a stored node."""
    inp = db.solver.stage0_input(db.config.mass_model(mass, 0.0))
    warm = db._stored_solution(node, inp)
    sol = db.solver.solve(inp, warm=warm)
    assert sol.verified
    return sol


@pytest.fixture(scope="module")
def solves(db2: TrajectoryDatabase) -> list[tuple[str, Solution]]:
    return [("deterministic", _deterministic(db2, INSIDE_KG, 715)),
            ("deterministic", _deterministic(db2, OUTSIDE_KG, 0))]


def test_round_trip_keeps_inputs_and_solutions(solves, tmp_path: Path) -> None:
    path = tmp_path / "solved.npz"
    config = default_config()
    assert write_solved(path, config, solves) == 2
    back = read_solved(path, config)
    assert [c.kind for c in back] == ["deterministic", "deterministic"]
    for (_, sol), cached in zip(solves, back, strict=True):
        assert cached.input == sol.input
        np.testing.assert_array_equal(cached.x, sol.x)
        np.testing.assert_array_equal(cached.lam_g, sol.lam_g)
        np.testing.assert_array_equal(cached.lam_x, sol.lam_x)
        assert cached.margins == {k: v for k, v in sol.margins.items() if v != 0.0}
        assert (cached.objective, cached.duration, cached.energy) == (
            sol.objective, sol.duration, sol.energy)


def test_an_empty_cache_round_trips(tmp_path: Path) -> None:
    path = tmp_path / "empty.npz"
    assert write_solved(path, default_config(), []) == 0
    assert read_solved(path, default_config()) == []


def test_a_file_for_another_problem_definition_is_refused(solves, tmp_path: Path) -> None:
    path = tmp_path / "solved.npz"
    write_solved(path, default_config().with_problem(k_t=0.99, k_e=0.01), solves)
    with pytest.raises(SolvedCacheError, match="another problem definition"):
        read_solved(path, default_config())
    (tmp_path / "broken.npz").write_bytes(b"not a zip")
    with pytest.raises(SolvedCacheError, match="corrupt"):
        read_solved(tmp_path / "broken.npz", default_config())


def test_merge_stores_the_solve_inside_the_grid_and_the_lookup_answers_from_it(
        db2: TrajectoryDatabase, solves, tmp_path: Path) -> None:
    copy = tmp_path / "scenario2.npz"
    shutil.copy(default_path(2), copy)
    cache = tmp_path / "solved.npz"
    write_solved(cache, db2.config, solves)
    db = TrajectoryDatabase(db2.spec, db2.config, load_database(copy, db2.spec, db2.config))
    before = db.lookup({"mass": INSIDE_KG}, allow_solve=False)
    entries = merge_solved(db, read_solved(cache, db2.config))
    inside, outside = entries
    assert inside.added, inside.reason
    assert inside.objective < before.check.objective or not before.verified
    assert not outside.added and "outside" in outside.reason and "0.12" in outside.reason
    out = tmp_path / "merged.npz"
    write_inner_points(copy, out, db.contents.inner)
    merged = TrajectoryDatabase(db2.spec, db2.config, load_database(out, db2.spec, db2.config))
    assert len(merged.contents.inner) == len(db2.contents.inner) + 1
    answer = merged.lookup({"mass": INSIDE_KG}, allow_solve=False)
    assert answer.verified and answer.method == "neighbour" and answer.reason == INNER_REASON
    np.testing.assert_allclose(answer.x, solves[0][1].x, rtol=0, atol=1e-12)
    assert answer.check.objective == pytest.approx(solves[0][1].objective, rel=1e-9)
    # a second merge of the same solve finds nothing to improve
    again = merge_solved(merged, read_solved(cache, db2.config))
    assert not again[0].added and "answers there as well" in again[0].reason


def test_a_solve_for_another_target_or_a_robust_solve_is_skipped(
        db2: TrajectoryDatabase, solves, tmp_path: Path) -> None:
    import dataclasses

    sol = solves[0][1]
    other_target = dataclasses.replace(sol, input=dataclasses.replace(
        sol.input, theta_f=(2.3, 1.0, 0.7)))
    robust = dataclasses.replace(sol, input=dataclasses.replace(
        sol.input, mass=db2.config.mass_model(INSIDE_KG, 1.0)))
    cache = tmp_path / "solved.npz"
    write_solved(cache, db2.config, [("deterministic", other_target), ("robust", robust)])
    db = TrajectoryDatabase(db2.spec, db2.config, load_database(default_path(2), db2.spec,
                                                                db2.config))
    target, rob = merge_solved(db, read_solved(cache, db2.config))
    assert not target.added and "target theta_f" in target.reason
    assert not rob.added and "robust" in rob.reason
    assert len(db.contents.inner) == len(db2.contents.inner)


def test_the_service_returns_its_verified_cached_solves(db2: TrajectoryDatabase, solves
                                                       ) -> None:
    service = PlannerService(db2.config, 1, {}, solver=db2.solver)
    kinds = [k for k, _ in service.verified_solutions()]
    assert kinds == ["robust"]  # theta_0R
    service._det_cache[INSIDE_KG] = solves[0][1]
    held = service.verified_solutions()
    assert [k for k, _ in held] == ["deterministic", "robust"]
    assert held[0][1] is solves[0][1]


def test_the_node_writes_its_verified_solves_at_shutdown(ros_context, db2: TrajectoryDatabase,
                                                         solves, tmp_path: Path) -> None:
    from rclpy.parameter import Parameter

    from aostp_planner.planner_node import PlannerNode

    path = tmp_path / "solved.npz"
    service = PlannerService(db2.config, 1, {}, solver=db2.solver)
    service._det_cache[INSIDE_KG] = solves[0][1]
    node = PlannerNode(context=ros_context, service=service, parameter_overrides=[
        Parameter("scenario", value=1), Parameter("require_databases", value=False),
        Parameter("solved_cache_file", value=str(path))])
    node.destroy_node()
    back = read_solved(path, db2.config)
    assert [c.kind for c in back] == ["deterministic", "robust"]
    assert back[0].input == solves[0][1].input
