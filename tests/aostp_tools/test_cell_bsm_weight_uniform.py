"""``aostp cell --scenario 2 --bsm-weight-uniform``: every weighed bag is planned robustly for
the scale's uniform interval (planner.yaml bsm_weight: resolution 0.1 kg, no tolerance), the
run stays OK, and the reports carry the uniform's mean and standard deviation."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from cell_runs import assert_every_bag_has_one_record, run_cell

BAGS = 3


def test_scenario2_weighed_bags_planned_uniform(tmp_path: Path) -> None:
    summary, text = run_cell(tmp_path, 2, BAGS, "", "--bsm-weight-uniform", seed=3,
                             timeout_s=240.0)
    assert summary["exit_code"] == 0, text[-3000:]
    for bag in assert_every_bag_has_one_record(summary, BAGS).values():
        assert bag["method"] in ("SOLVE", "CACHED_SOLVE"), bag
        assert bag["known_mass_stddev_kg"] == pytest.approx(0.1 / math.sqrt(12.0))
        # the simulated check-in rounds the true mass to 0.1 kg: it lies in the interval
        assert abs(bag["true_mass_kg"] - bag["known_mass_mean_kg"]) <= 0.05 + 1e-9
        assert bag["peak_torque_ratio"] <= 1.0
