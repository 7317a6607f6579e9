"""Same seed, quiet and busy machine: identical per-bag outcomes (docs/lockstep.md).

Two sim-time runs of scenario 5 (the one with the most timing in it: estimate, stage-1 lookup
and switch at t_1) with the same seed; during the second one two processes keep both cores
busy. Lockstep sim time makes every per-bag outcome a function of the inputs and the seed:
method, knowledge, stage-1 outcome, motion time and control effort must be equal to the last
bit, and every bag must be corrected at t_1. scripts/determinism_check.py runs the same
comparison for every scenario with 12 bags.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from cell_runs import assert_every_bag_has_one_record, run_cell

BAGS = 3
KEYS = ("tag", "method", "knowledge", "manual_cause", "stage1_outcome", "motion_time_s",
        "control_effort_total", "control_effort", "known_mass_mean_kg", "known_mass_stddev_kg")


def _outcomes(summary: dict) -> list[tuple]:
    return [tuple(repr(b[k]) for k in KEYS) for b in summary["bags"]]


@pytest.mark.timeout(900)
def test_same_seed_same_outcomes_on_a_busy_machine(tmp_path: Path) -> None:
    quiet, text = run_cell(tmp_path / "quiet", 5, BAGS, seed=7)
    hogs = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(2)]
    try:
        busy, text_busy = run_cell(tmp_path / "busy", 5, BAGS, seed=7)
    finally:
        for h in hogs:
            h.kill()
            h.wait()
    for summary, out in ((quiet, text), (busy, text_busy)):
        assert summary["exit_code"] == 0, out[-4000:]
        assert_every_bag_has_one_record(summary, BAGS)
        for b in summary["bags"]:
            assert b["stage1_outcome"] == "APPLIED" and not b["late_correction"], b
        assert summary["late_bags"] == [] and summary["manual_handling"] == 0
    assert _outcomes(quiet) == _outcomes(busy)
