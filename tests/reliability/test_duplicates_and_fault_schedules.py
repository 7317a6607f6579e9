"""Duplicate tag numbers in the planner, the fault schedules of the nodes, and the BSMs the
check-in node makes for each injected fault (in-process, fast)."""

from __future__ import annotations

import math

import pytest

from aostp_common.node_params import ParameterError, parse_fault_schedule
from aostp_planner.planner_service import PlannerService
from aostp_tools.errors import LaunchError
from aostp_tools.faults import parse_faults

TAG = "0220009001"


@pytest.fixture(scope="module")
def svc():
    return PlannerService(None, 2)


def _bsm(weight, valid=True, known=True, reason=""):
    return {"tag_number": TAG, "valid": valid, "weight_known": known, "weight_kg": weight,
            "category": 1, "reject_reason": reason}


def test_duplicate_bsm_does_not_erase_the_first(svc) -> None:
    svc.bags.clear()
    assert svc.on_bsm(_bsm(8.0)) == ""
    note = svc.on_bsm(_bsm(math.nan, valid=False, known=False, reason="element .W/: bad"))
    assert "duplicate bsm" in note and "first announcement stands" in note
    assert svc.bags[TAG].weight_kg == 8.0 and svc.bags[TAG].weight_note == ""


def test_heavy_weight_in_a_duplicate_is_sticky(svc) -> None:
    svc.bags.clear()
    svc.on_bsm(_bsm(8.0))
    assert "manual handling" in svc.on_bsm(_bsm(21.0))
    out = svc.plan_stage0(TAG)
    assert out.manual_handling and not out.publishes
    # and a heavy first BSM cannot be cleared by a later, lighter one
    svc.bags.clear()
    svc.on_bsm(_bsm(21.0))
    assert "ignored" in svc.on_bsm(_bsm(5.0))
    assert svc.plan_stage0(TAG).manual_handling


def test_bsm_for_a_finished_bag_is_ignored(svc) -> None:
    svc.bags.clear()
    svc.on_bsm(_bsm(8.0))
    svc.forget(TAG)
    assert "already handled" in svc.on_bsm(_bsm(9.0))
    assert TAG not in svc.bags


def test_fault_schedule_parser() -> None:
    assert parse_fault_schedule(" 3:nan, 5:late ,", ("nan", "late")) == {3: "nan", 5: "late"}
    assert parse_fault_schedule("", ("nan",)) == {}
    for bad in ("3", "0:nan", "x:nan", "3:banana", "3:nan,3:nan"):
        with pytest.raises(ParameterError, match="'faults'"):
            parse_fault_schedule(bad, ("nan",))


def test_launcher_fault_spec() -> None:
    nodes, kills = parse_faults("checkin:2:heavy,estimator:3:nan,kill:3:planner,"
                                "kill:5:estimator@pickup")
    assert nodes == {"checkin": {2: "heavy"}, "estimator": {3: "nan"}}
    assert kills == {3: [("planner", "picked")], 5: [("estimator", "pickup")]}
    for bad in ("checkin:2", "kill:2:controller", "planner:2:nan", "checkin:0:heavy",
                "checkin:2:heavy,checkin:2:malformed"):
        with pytest.raises(LaunchError):
            parse_faults(bad)


def test_checkin_fault_messages(ros_context) -> None:
    from rclpy.parameter import Parameter

    from baggage_cell_sim.checkin_node import ABSURD_MASS_KG, CheckinNode

    faults = ("1:malformed,2:truncated,3:non_ascii,4:duplicate,5:heavy,6:absurd_mass,"
              "7:pounds,8:absent_weight")
    node = CheckinNode(context=ros_context, parameter_overrides=[
        Parameter("scenario", value=2), Parameter("bags", value=8),
        Parameter("faults", value=faults)])
    try:
        items = node.items
        assert len(items) == 9                       # 8 bags + the duplicate BSM
        msgs = [m for m, _ in items]
        for i in (0, 1, 2):                          # malformed, truncated, non-ASCII
            assert not msgs[i].valid and msgs[i].reject_reason and msgs[i].tag_number
            assert not msgs[i].weight_known and math.isfinite(items[i][1])
        dup, dup_mass = items[3]
        assert dup.valid and dup.tag_number == msgs[2].tag_number and math.isnan(dup_mass)
        heavy, heavy_mass = items[5]
        assert heavy.valid and heavy.weight_known and heavy.weight_kg > 15.0
        assert heavy_mass == pytest.approx(heavy.weight_kg)
        assert items[6][1] == ABSURD_MASS_KG and items[6][0].weight_kg < 15.0
        pounds, pounds_mass = items[7]
        assert pounds.valid and ".W/L/" in pounds.raw_text
        assert pounds.weight_kg == pytest.approx(pounds_mass, abs=0.25)
        absent = items[8][0]
        assert absent.valid and not absent.weight_known
        assert len({m.tag_number for m in msgs}) == 8
    finally:
        node.destroy_node()
