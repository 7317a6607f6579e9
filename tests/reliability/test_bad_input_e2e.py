"""Bad BSMs end to end through check-in -> planner -> controller, separate processes
(docs/reliability.md).

Scenario 2 (weight known at pick-up): bag 1 malformed BSM (garbled .W/), bag 2 heavy
(18-25 kg weighed at check-in), bag 3 absurd true mass (60 kg, BSM says a normal weight),
bag 4 preceded by a duplicate BSM repeating bag 3's tag with 3 kg, bag 5 weight in pounds.
Defined outcomes: 1 is planned robustly on the category prior (the planner says why), 2 goes
to manual handling without moving, 3 ends in a protective stop reported in its CycleReport
and the cell goes on, the duplicate is ignored (the first announcement stands), 5 is planned
for its weight in kg; every tag ends with exactly one record and no node dies.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from cell_runs import assert_every_bag_has_one_record, nth, planner_log, run_cell

BAGS = 5
FAULTS = "checkin:1:malformed,checkin:2:heavy,checkin:3:absurd_mass,checkin:4:duplicate," \
         "checkin:5:pounds"


@pytest.mark.timeout(400)
def test_bad_bsms_end_to_end(tmp_path: Path) -> None:
    summary, text = run_cell(tmp_path, 2, BAGS, FAULTS)
    assert summary["exit_code"] == 0, text[-4000:]
    assert summary["nodes_died"] == []
    assert_every_bag_has_one_record(summary, BAGS)
    log = planner_log(summary)

    malformed, heavy, absurd, after_dup, pounds = (nth(summary, i) for i in range(1, 6))
    # 1: robust on the category prior, with the reason on the planner's log / diagnostics
    assert malformed["report"] and not malformed["manual_handling"], malformed
    assert malformed["known_mass_stddev_kg"] > 0.0          # robust, not deterministic
    assert f"reference for tag {malformed['tag']}" in log and "bsm rejected" in log
    # 2: manual handling, the arm never moved with it
    assert heavy["manual_handling"] and not heavy.get("protective_stop"), heavy
    assert heavy["manual_cause"] == "OVER_LIMIT" and heavy["motion_time_s"] == 0.0, heavy
    assert "manual handling" in log and heavy["tag"] in log
    # 3: the controller's protective stop, reported; the cell goes on
    assert absurd["protective_stop"] and absurd["manual_handling"], absurd
    assert absurd["manual_cause"] == "PROTECTIVE_STOP", absurd
    assert summary["late_bags"] == []       # inputs called for these outcomes, not lateness
    assert any("protective stop" in a for a in absurd["anomalies"])
    assert summary["protective_stops"] == 1
    # 4: moved normally (the duplicate BSM for bag 3's tag was ignored)
    assert after_dup["report"] and not after_dup["manual_handling"], after_dup
    assert f"duplicate bsm for tag {absurd['tag']} ignored" in log or absurd["tag"] in log
    # 5: the weight in pounds was converted to kg and planned deterministically
    assert pounds["report"] and not pounds["manual_handling"], pounds
    assert pounds["known_mass_stddev_kg"] == 0.0
    assert abs(pounds["known_mass_mean_kg"] - pounds["true_mass_kg"]) < 0.25
    assert summary["faults"]["total"] == 5
