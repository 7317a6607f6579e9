"""`aostp db merge`: cached solves into a copy of database 2; refusals exit 2 with one line."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from aostp_planner.cli.main import main
from aostp_planner.config import default_config
from aostp_planner.database.lookup import INNER_REASON, TrajectoryDatabase
from aostp_planner.database.storage import default_path, load_database, read_manifest
from aostp_planner.solved_cache import write_solved


@pytest.fixture(scope="module")
def cache_file(tmp_path_factory) -> Path:
    if not default_path(2).exists():
        pytest.skip("no scenario-2 database")
    db = TrajectoryDatabase.load(2)
    solves = []
    for mass, node in ((7.305, 715), (0.12, 0)):
        inp = db.solver.stage0_input(db.config.mass_model(mass, 0.0))
        sol = db.solver.solve(inp, warm=db._stored_solution(node, inp))
        assert sol.verified
        solves.append(("deterministic", sol))
    path = tmp_path_factory.mktemp("solved") / "solved.npz"
    write_solved(path, db.config, solves)
    return path


def test_merge_writes_a_database_that_answers_from_the_merged_optimum(
        cache_file: Path, tmp_path: Path, capsys) -> None:
    copy, out = tmp_path / "scenario2.npz", tmp_path / "merged.npz"
    shutil.copy(default_path(2), copy)
    code = main(["db", "merge", "--scenario", "2", "--from", str(cache_file), "--path",
                 str(copy), "--output", str(out), "--json"])
    result = json.loads(capsys.readouterr().out)
    assert code == 0 and result["added"] == 1 and result["solves"] == 2
    first, second = result["entries"]
    assert first["added"] and first["values"] == {"mass": 7.305}
    assert not second["added"] and "outside" in second["reason"]
    assert read_manifest(out)["merged_solves"] == 1
    assert read_manifest(copy).get("merged_solves") is None  # the source is left as it was
    spec = TrajectoryDatabase.load(2).spec
    merged = TrajectoryDatabase(spec, default_config(), load_database(out, spec,
                                                                      default_config()))
    answer = merged.lookup({"mass": 7.305}, allow_solve=False)
    assert answer.verified and answer.reason == INNER_REASON
    # the summary names every solve
    main(["db", "merge", "--scenario", "2", "--from", str(cache_file), "--path", str(out),
          "--output", str(tmp_path / "again.npz")])
    text = capsys.readouterr().out
    assert "0 of 2 cached solves merged" in text and "skipped: mass = 0.12" in text


def test_a_cache_of_another_problem_or_a_missing_file_exits_2(
        cache_file: Path, tmp_path: Path, capsys) -> None:
    other = tmp_path / "other.npz"
    write_solved(other, default_config().with_problem(k_t=0.99, k_e=0.01), [])
    out = tmp_path / "merged.npz"
    for source, says in ((other, "another problem definition"),
                         (tmp_path / "missing.npz", "is missing")):
        code = main(["db", "merge", "--scenario", "2", "--from", str(source), "--output",
                     str(out)])
        err = capsys.readouterr().err
        assert code == 2 and err.count("\n") == 1 and err.startswith("aostp: error:")
        assert says in err
    assert not out.exists()
