"""The scenario table (aostp_common.scenarios): what each scenario knows when, its stage-1
trigger, database and fallback principle, as Tables 2.1/2.2 and section 8.1 say; the planner's
policy registry and grids.yaml agree with it."""

from __future__ import annotations

import pytest

from aostp_common.scenarios import (
    SCENARIOS,
    Fallback,
    MassKnowledge,
    Stage1Trigger,
    VisionCorrection,
    database_scenarios,
    scenario,
)


def test_seven_scenarios_and_the_mixed_flight_numbered_1_to_8() -> None:
    assert sorted(SCENARIOS) == [1, 2, 3, 4, 5, 6, 7, 8]
    assert all(SCENARIOS[n].number == n for n in SCENARIOS)
    assert scenario(3) is SCENARIOS[3]
    with pytest.raises(ValueError, match="1..8"):
        scenario(9)
    assert [n for n, s in SCENARIOS.items() if s.per_bag] == [8]


def test_what_is_known_when() -> None:
    known = {n: s.mass_knowledge for n, s in SCENARIOS.items()}
    assert known[1] is MassKnowledge.BSM_WEIGHT_EARLY
    assert known[2] is MassKnowledge.BSM_WEIGHT_AT_PICKUP
    assert known[3] is MassKnowledge.FLIGHT_DISTRIBUTION
    assert known[4] is MassKnowledge.RUNNING_FLIGHT_STATISTICS
    assert {known[n] for n in (5, 6, 7)} == {MassKnowledge.CATEGORY_PRIOR}
    assert known[8] is MassKnowledge.PER_BAG
    assert [n for n, s in SCENARIOS.items() if s.uses_bsm_weight] == [1, 2, 8]
    assert [n for n, s in SCENARIOS.items() if s.solves_at_bsm] == [1, 8]
    assert [n for n, s in SCENARIOS.items() if s.solves_at_flight_stats] == [3]
    assert [n for n, s in SCENARIOS.items() if s.wait_for_all_bsms] == [1, 3, 4, 8]


def test_vision_and_stage1() -> None:
    assert [n for n, s in SCENARIOS.items() if s.needs_vision] == [6, 7, 8]
    assert SCENARIOS[6].vision is VisionCorrection.MID_MOTION
    assert SCENARIOS[7].vision is VisionCorrection.BEFORE_T0
    assert [n for n, s in SCENARIOS.items() if s.stage0_waits_for_vision] == [7, 8]
    assert [n for n, s in SCENARIOS.items() if s.stage1_waits_for_vision] == [6, 8]
    assert [n for n, s in SCENARIOS.items() if s.has_stage1] == [5, 6, 8]
    assert SCENARIOS[5].stage1_trigger is Stage1Trigger.MASS_ESTIMATE
    assert SCENARIOS[6].stage1_trigger is Stage1Trigger.VISION_CORRECTION
    assert [n for n, s in SCENARIOS.items() if s.needs_mass_estimate] == [5, 8]
    assert [SCENARIOS[n].stage1_input_roles for n in (5, 6, 8)] == [
        ("estimator",), ("vision",), ("estimator", "vision")]
    assert all(s.report_knowledge_stage1 for s in SCENARIOS.values() if s.has_stage1)


def test_databases_and_fallbacks() -> None:
    assert database_scenarios() == (2, 4, 5, 6, 7)
    assert {n: (s.stage0_database, s.stage1_database) for n, s in SCENARIOS.items()} == {
        1: (None, None), 2: (2, None), 3: (None, None), 4: (4, None), 5: (None, 5),
        6: (None, 6), 7: (7, None), 8: (None, None)}
    assert {n: s.databases for n, s in SCENARIOS.items()} == {
        1: (), 2: (2,), 3: (), 4: (4,), 5: (5,), 6: (6,), 7: (7,), 8: (2, 4, 5, 6, 7)}
    assert {n: s.fallback for n, s in SCENARIOS.items()} == {
        1: Fallback.THETA_0R, 2: Fallback.SOLVE, 3: Fallback.THETA_0R,
        4: Fallback.KEEP_PREVIOUS, 5: Fallback.KEEP_THETA_0R, 6: Fallback.KEEP_STAGE0,
        7: Fallback.SOLVE, 8: Fallback.SOLVE}


def test_the_grids_agree_with_the_table() -> None:
    """grids.yaml: one grid per database, of the stage the table uses it at, with the same
    fallback principle (section 8.3.6)."""
    from aostp_planner.database.spec import default_grids

    grids = default_grids()
    assert sorted(grids) == list(database_scenarios())
    principle = {"solve": Fallback.SOLVE, "keep_previous": Fallback.KEEP_PREVIOUS,
                 "reference": Fallback.KEEP_THETA_0R, "approximate": Fallback.KEEP_STAGE0,
                 "none": Fallback.SOLVE}
    for n, spec in grids.items():
        s = SCENARIOS[n]
        assert spec.stage == (0 if s.stage0_database == n else 1)
        assert principle[spec.fallback] is s.fallback


def test_a_policy_per_scenario() -> None:
    from aostp_planner.scenario_policies import POLICIES, ScenarioPolicy

    assert sorted(POLICIES) == sorted(SCENARIOS)
    for n, policy in POLICIES.items():
        assert policy.number == n
        assert policy.stage0 is not ScenarioPolicy.stage0
        # a stage-1 answer exactly where the table has a stage-1 trigger
        assert (policy.stage1 is not ScenarioPolicy.stage1) == SCENARIOS[n].has_stage1
        assert (policy.stage1_seed_mass is not ScenarioPolicy.stage1_seed_mass) == \
            SCENARIOS[n].has_stage1


def test_invalid_rows_are_refused() -> None:
    import dataclasses

    with pytest.raises(ValueError, match="trigger"):
        dataclasses.replace(SCENARIOS[6], stage1_trigger=Stage1Trigger.NONE,
                            stage1_database=None)
    with pytest.raises(ValueError, match="stage-1 database"):
        dataclasses.replace(SCENARIOS[2], stage1_database=2)
