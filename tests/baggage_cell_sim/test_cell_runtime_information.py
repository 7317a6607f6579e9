"""CellRuntime: the CycleReport's typed knowledge fields (mass/target information of the final
trajectory, stage-0 mass information and latency) from the planner's verdicts; the per-bag
scenario's knowledge string from them (pure stepping, no ROS graph)."""

from __future__ import annotations

import math

import pytest
from cell_probes import reference_msg, solved_stage0

from aostp_common.verdicts import (
    MassInformation,
    Stage1Outcome,
    TargetInformation,
    Verdict,
)

pytest.importorskip("aostp_msgs")

TAG = "0220000077"


def _runtime(scenario: int):
    from aostp_planner.config import default_config
    from aostp_planner.return_motion import plan_return
    from baggage_cell_sim.cell_runtime import CellRuntime
    from baggage_cell_sim.cycle import load_cell_config

    config = default_config()
    rt = CellRuntime(cell=load_cell_config(), config=config,
                     return_trajectory=plan_return(config).trajectory, scenario=scenario,
                     t_start=10.0, seed=2, noise=False)
    rt.enqueue(TAG, 7.0)
    return rt


def _run(rt, on_event) -> object:
    """Step the runtime until the bag's report; ``on_event(event)`` answers like a planner."""
    for _ in range(200_000):
        events, _, reports = rt.step()
        for e in events:
            on_event(e)
        if reports:
            return reports[0]
    raise AssertionError("no report")


@pytest.mark.parametrize("late_stage0_verdict", [False, True])
def test_scenario_8_stage0_information_and_no_correction(late_stage0_verdict: bool) -> None:
    from baggage_cell_sim.cell_runtime import AT_PICKUP, PICKED

    rt = _runtime(8)
    sol = solved_stage0()

    def stage0_verdict() -> None:
        rt.on_verdict(TAG, 0, Verdict.REFERENCE, mass_information=MassInformation.BSM_AT_PICKUP,
                      target_information=TargetInformation.VISION_BEFORE_T0,
                      wall_latency_s=0.0042)

    def answer(e) -> None:
        if e.code == AT_PICKUP:
            rt.offer_reference(reference_msg(sol, TAG, e.t + rt.cell.cycle.pickup_dwell_s))
            if not late_stage0_verdict:
                stage0_verdict()
        elif e.code == PICKED:
            if late_stage0_verdict:          # after the motion started: still the bag's
                stage0_verdict()
            rt.on_verdict(TAG, 1, Verdict.NO_CORRECTION,
                          mass_information=MassInformation.ESTIMATE,
                          target_information=TargetInformation.VISION_BEFORE_T0,
                          wall_latency_s=0.002)

    r = _run(rt, answer)
    assert not r.manual_handling and r.stage1_outcome == Stage1Outcome.NO_CORRECTION
    assert r.stage0_mass_information is MassInformation.BSM_AT_PICKUP
    assert r.stage0_latency_s == 0.0042
    # the final trajectory is the stage-0 one: its information, not the stage-1 verdict's
    assert r.mass_information is MassInformation.BSM_AT_PICKUP
    assert r.target_information is TargetInformation.VISION_BEFORE_T0
    assert r.knowledge == "bsm weight (late), vision correction before t_0"


def test_applied_stage1_information_is_the_final_one() -> None:
    from baggage_cell_sim.cell_runtime import BagReport, VerdictInfo, _Bag

    rt = _runtime(8)
    bag = _Bag(TAG, 7.0, 10.0, stage1_outcome=Stage1Outcome.APPLIED,
               stage0_info=VerdictInfo(MassInformation.PRIOR, TargetInformation.NOMINAL, 0.01),
               stage1_info=VerdictInfo(MassInformation.ESTIMATE,
                                       TargetInformation.VISION_MID_MOTION, 0.003))
    report = BagReport(TAG, 8, 7.0)
    rt._fill_information(bag, report)
    assert (report.mass_information, report.target_information) == (
        MassInformation.ESTIMATE, TargetInformation.VISION_MID_MOTION)
    assert report.stage0_mass_information is MassInformation.PRIOR
    assert report.stage0_latency_s == 0.01
    assert report.knowledge == "estimate at t_1, vision correction at t_1"


def test_other_scenarios_keep_the_scenario_knowledge_and_no_verdict_means_nan() -> None:
    from baggage_cell_sim.cell_runtime import AT_PICKUP

    rt = _runtime(3)
    sol = solved_stage0()

    def answer(e) -> None:
        if e.code == AT_PICKUP:
            rt.offer_reference(reference_msg(sol, TAG, e.t + rt.cell.cycle.pickup_dwell_s))

    r = _run(rt, answer)
    assert r.knowledge == "flight statistics"
    assert math.isnan(r.stage0_latency_s)
    assert r.mass_information is MassInformation.PRIOR
