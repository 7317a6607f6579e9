"""``aostp bag replay-check`` end to end: a recorded lockstep run replays identically into a
fresh planner, and a changed planner parameter shows which decisions it would make otherwise.

Scenario 5 (stage 0 and a stage-1 correction from the estimate at t_1 per bag, 3 bags):
``stage1_start:=reference`` plans stage 1 from theta_0R(t_1) instead of the measured arm state
(the recording's default), which moves every stage-1 reference's coefficients; stage 0 is
unchanged.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from ros_fixtures import child_env

AOSTP = str(Path(sys.executable).parent / "aostp")


def _aostp(*args: str, timeout: float) -> subprocess.CompletedProcess[str]:
    return subprocess.run([AOSTP, *args], env=child_env(), capture_output=True, text=True,
                          timeout=timeout)


def test_a_missing_run_directory_is_exit_code_2(tmp_path: Path) -> None:
    done = _aostp("bag", "replay-check", str(tmp_path / "nothing"), timeout=60)
    assert done.returncode == 2, done.stderr
    assert "summary.json" in done.stderr
    done = _aostp("bag", "replay-check", str(tmp_path), "--param", "no-value", timeout=60)
    assert done.returncode == 2 and "NAME:=VALUE" in done.stderr


def test_replay_check_of_a_recorded_run(tmp_path: Path) -> None:
    run = tmp_path / "run"
    cell = _aostp("cell", "--scenario", "5", "--bags", "3", "--sim-time", "--seed", "1",
                  "--record", str(run), timeout=240)
    assert cell.returncode == 0, cell.stdout[-2000:] + cell.stderr[-2000:]

    same = _aostp("bag", "replay-check", str(run), "--json", str(tmp_path / "same.json"),
                  timeout=180)
    assert same.returncode == 0, same.stdout + same.stderr
    data = json.loads((tmp_path / "same.json").read_text())
    assert data["identical"] and data["recorded_decisions"] == 6   # 3 bags x 2 stages
    assert data["replayed_decisions"] == 6 and data["timeouts"] == []

    changed = _aostp("bag", "replay-check", str(run), "--param", "stage1_start:=reference",
                     "--json", str(tmp_path / "changed.json"), timeout=180)
    assert changed.returncode == 1, changed.stdout + changed.stderr
    data = json.loads((tmp_path / "changed.json").read_text())
    assert data["overrides"] == {"stage1_start": "reference"}
    stages = {(d["tag"], d["stage"]) for d in data["differing_decisions"]}
    assert len(stages) == 3 and {s for _, s in stages} == {1}
    assert any(d["field"].startswith("theta") for d in data["differences"])
    assert "3 of 6 recorded decision(s) differ" in changed.stdout
