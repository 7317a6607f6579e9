"""Helpers of the multi-process reliability tests: run ``aostp cell`` and check its records."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path
from typing import Any

from ros_fixtures import child_env

from aostp_planner.database.storage import default_path


def run_cell(tmp_path: Path, scenario: int, bags: int, faults: str = "", *extra: str,
             seed: int = 4, timeout_s: float = 600.0) -> tuple[dict[str, Any], str]:
    """Run the cell (sim time) with ``faults``; (JSON summary, stdout + stderr)."""
    out = tmp_path / f"summary_s{scenario}.json"
    cmd = [str(Path(sys.executable).parent / "aostp"), "cell", "--scenario", str(scenario),
           "--bags", str(bags), "--sim-time", "--seed", str(seed), "--json", str(out),
           "--timeout", str(timeout_s), *extra]
    if faults:
        cmd += ["--faults", faults]
    if not default_path(scenario).exists():
        cmd.append("--allow-missing-databases")
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s + 120,
                          env=child_env())
    text = proc.stdout + proc.stderr
    assert out.exists(), text[-4000:]
    summary = json.loads(out.read_text())
    assert summary["exit_code"] == proc.returncode, text[-3000:]
    return summary, text


def assert_every_bag_has_one_record(summary: dict[str, Any], bags: int) -> dict[str, dict]:
    """Every tag: exactly one CycleReport or one manual-handling record; nothing lost."""
    assert summary["lost_bags"] == [], summary["lost_bags"]
    assert summary["duplicate_records"] == [], summary["duplicate_records"]
    assert summary["bags_finished"] == bags == len(summary["bags"])
    by_tag = {b["tag"]: b for b in summary["bags"]}
    assert len(by_tag) == bags
    for b in summary["bags"]:
        assert b["report"] or b["manual_handling"], b
    return by_tag


def planner_log(summary: dict[str, Any]) -> str:
    """Text of every planner log of the run (restarts included)."""
    logs = Path(summary["logs"])
    return "\n".join(p.read_text(errors="replace") for p in sorted(logs.glob("planner*.log")))


def nth(summary: dict[str, Any], n: int) -> dict[str, Any]:
    """The record of the n-th bag (1-based, pick-up order)."""
    return summary["bags"][n - 1]
