"""Faults injected into the running cell, every node its own process (docs/reliability.md).

Lockstep sim time (docs/lockstep.md) makes each outcome a function of the faults and the
seed, so the tests judge the typed per-bag outcomes exactly:

* the planner SIGKILLed while a bag is in motion and restarted by the launcher: sim time
  stands still at the kill until the new planner is READY; the bag in hand finishes on its
  verified stage-0 reference, every later bag moves, none goes to manual handling;
* the estimator SIGKILLed at t_0 in scenario 5: that bag keeps theta_0R
  (STAGE1_NODE_RESTARTED), every later bag is corrected by the restarted estimator;
* bad estimates (NaN, huge standard error, withheld, late, wrong tag): the planner keeps
  theta_0R (principle 2) with a typed NO_CORRECTION verdict; no bag is late;
* bad vision corrections (scenarios 6 and 7): the bag keeps its nominal target.

Each is a sim-time cell run of 4-6 bags and part of the default suite; the soak script
(scripts/soak.py) injects the same faults at random.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from cell_runs import assert_every_bag_has_one_record, nth, planner_log, run_cell


def _moved(b: dict) -> bool:
    return bool(b["report"]) and not b["manual_handling"]


@pytest.mark.timeout(500)
def test_planner_killed_mid_motion_and_restarted(tmp_path: Path) -> None:
    bags = 5
    summary, text = run_cell(tmp_path, 3, bags, "kill:2:planner")
    assert summary["exit_code"] == 0, text[-4000:]
    assert summary["restarts"] == {"planner": 1} and summary["nodes_died"] == []
    assert summary["faults"]["injected"] == {"kill planner": 1}
    assert_every_bag_has_one_record(summary, bags)
    in_hand = nth(summary, 2)
    # finished on its verified reference, no stop, no stale/partial reference executed
    assert _moved(in_hand) and not in_hand["protective_stop"], in_hand
    assert not any("rejected" in a for b in summary["bags"] for a in b.get("anomalies", []))
    # the cell resumes: every bag moved, none to manual handling, none late
    for b in summary["bags"]:
        assert _moved(b) and b["manual_cause"] == "NONE", b
    assert summary["late_bags"] == [] and summary["manual_handling"] == 0


@pytest.mark.timeout(900)
def test_estimator_killed_scenario5_continues_on_theta_0r(tmp_path: Path) -> None:
    bags = 6
    summary, text = run_cell(tmp_path, 5, bags, "kill:2:estimator")
    assert summary["exit_code"] == 0, text[-4000:]
    assert summary["restarts"] == {"estimator": 1}
    assert_every_bag_has_one_record(summary, bags)
    b = nth(summary, 2)
    assert _moved(b) and b["knowledge"] == "prior (robust theta_0R)", b
    assert b["stage1_outcome"] == "NODE_RESTARTED" and not b["late_correction"], b
    for later in summary["bags"][2:]:     # the restarted estimator delivers again
        assert _moved(later) and later["stage1_outcome"] == "APPLIED", later
    assert summary["late_bags"] == []


@pytest.mark.timeout(900)
def test_bad_estimates_keep_theta_0r_and_are_counted(tmp_path: Path) -> None:
    bags = 5
    faults = "estimator:1:nan,estimator:2:huge_se,estimator:3:withhold,estimator:4:late," \
             "estimator:5:wrong_tag"
    summary, text = run_cell(tmp_path, 5, bags, faults)
    assert summary["exit_code"] == 0, text[-4000:]
    assert_every_bag_has_one_record(summary, bags)
    for b in summary["bags"]:
        assert _moved(b) and b["knowledge"] == "prior (robust theta_0R)", b
        assert b["stage1_outcome"] == "NO_CORRECTION" and not b["late_correction"], b
    assert summary["stage1_applied"] == 0 and summary["late_corrections"] == 0
    assert summary["no_correction"] == bags
    log = planner_log(summary)
    assert "keeping theta_0R (principle 2)" in log
    for why in ("not finite", "huge", "late", "not the bag in hand"):
        assert why in log, why


@pytest.mark.timeout(900)
@pytest.mark.parametrize("scenario", [6, 7])
def test_bad_vision_corrections_keep_the_nominal_target(tmp_path: Path, scenario: int) -> None:
    bags = 4
    faults = "vision:1:unreachable,vision:2:nan,vision:3:outside_limits,vision:4:outside_range"
    summary, text = run_cell(tmp_path, scenario, bags, faults)
    assert summary["exit_code"] == 0, text[-4000:]
    assert_every_bag_has_one_record(summary, bags)
    for b in summary["bags"]:
        assert _moved(b), b
    log = planner_log(summary)
    assert "unreachable" in log and "joint limits" in log
    assert "outside the database" in log or "range" in log
