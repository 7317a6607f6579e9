"""The mixed flight (scenario 8): one planner service plans every bag from what is known about
it, with the real databases 2, 4, 5, 6, 7 and real solves (aostp_planner/scenario_policies.py
``MixedFlight``). Each test is one information case; the typed ``mass_info`` /
``target_info`` and the method say which plan it got."""

from __future__ import annotations

import math

import pytest

from aostp_common.verdicts import Cause, MassInformation, TargetInformation, VisionApplies
from aostp_planner.database.lookup import TrajectoryDatabase
from aostp_planner.inputs import MassEstimateInput
from aostp_planner.planner_service import PlannerService, ServiceLimits

NOMINAL = (2.35, 1.047, 0.785)
MOVED = (2.352, 1.045, 0.787)       # inside the grids of databases 6 and 7
UNLIMITED = ServiceLimits(solve_time_limit_s=3600.0)   # outcomes independent of machine speed


@pytest.fixture(scope="module")
def service(solver) -> PlannerService:
    dbs = {n: TrajectoryDatabase.load(n, solver.config, solver=solver) for n in (2, 4, 5, 6, 7)}
    return PlannerService(solver.config, 8, dbs, solver=solver, limits=UNLIMITED)


def _bsm(tag: str, weight: float | None) -> dict:
    return {"tag_number": tag, "valid": True, "weight_known": weight is not None,
            "weight_kg": math.nan if weight is None else weight, "category": 3,
            "reject_reason": ""}


def _vision(svc: PlannerService, tag: str, applies: VisionApplies,
            target: tuple[float, float, float] = NOMINAL) -> None:
    assert svc.on_vision(tag, list(target), True, int(applies)) == ""


def _estimate(tag: str, kg: float, se: float = 0.04) -> MassEstimateInput:
    return MassEstimateInput(mean_kg=kg, standard_error_kg=se, valid=True, late=False,
                             tag_number=tag)


def _stage0(svc: PlannerService, tag: str, *, weight: float | None, bsm_at: float,
            pickup_at: float = 10.0, before: VisionApplies = VisionApplies.CONFIRMED_BEFORE_START,
            target: tuple[float, float, float] = NOMINAL):
    if bsm_at < pickup_at:
        svc.record_bsm(_bsm(tag, weight), bsm_at)
        svc.at_pickup(tag, pickup_at)
    else:
        svc.at_pickup(tag, pickup_at)
        svc.record_bsm(_bsm(tag, weight), bsm_at)
    _vision(svc, tag, before, target)
    out = svc.plan_stage0(tag)
    assert out.publishes and out.solution.verified, out.reason
    return out


def test_weight_early_is_the_cached_solve_and_nothing_changes_at_t1(service) -> None:
    out = _stage0(service, "0220800001", weight=9.0, bsm_at=0.0)
    assert (out.method, out.mass_info, out.target_info) == (
        "CACHED_SOLVE", MassInformation.BSM_EARLY, TargetInformation.NOMINAL)
    assert out.mass_mean == 9.0 and out.mass_sigma == 0.0
    _vision(service, "0220800001", VisionApplies.CONFIRMED_MID_MOTION)
    assert service.stage1_owes("0220800001") == ""      # a weighed bag owes no estimate
    one = service.plan_stage1("0220800001")
    assert one.solution is None and one.cause == Cause.NONE and not one.fallback
    assert one.mass_info is MassInformation.BSM_EARLY


def test_weight_at_pickup_is_the_database_2_lookup(service) -> None:
    out = _stage0(service, "0220800002", weight=4.0, bsm_at=10.0)
    assert out.lookup and out.method in ("ORDER0", "ORDER1", "NEIGHBOUR")
    assert out.mass_info is MassInformation.BSM_AT_PICKUP
    assert out.solution.input.mass.mean == pytest.approx(4.0)


def test_nothing_known_is_theta_0r_then_database_5_on_the_estimate(service) -> None:
    tag = "0220800003"
    out = _stage0(service, tag, weight=None, bsm_at=0.0)
    assert out.solution is service.theta_0r and out.mass_info is MassInformation.PRIOR
    _vision(service, tag, VisionApplies.CONFIRMED_MID_MOTION)
    assert service.stage1_owes(tag) == "mass estimate"
    service.record_estimate(tag, _estimate(tag, 5.0))
    assert service.stage1_owes(tag) == ""
    one = service.plan_stage1(tag, _estimate(tag, 5.0))
    assert one.publishes and one.lookup and one.stage == 1, one.reason
    assert (one.mass_info, one.target_info) == (MassInformation.ESTIMATE,
                                                TargetInformation.NOMINAL)
    assert one.solution.trajectory.duration < service.theta_0r.trajectory.duration


def test_flight_statistics_from_enough_weighed_bags_are_the_database_4_lookup(solver) -> None:
    svc = PlannerService(solver.config, 8, {4: TrajectoryDatabase.load(4, solver.config,
                                                                         solver=solver)},
                         solver=solver, limits=UNLIMITED)
    svc.weights_received = svc.limits.min_flight_bags
    assert svc.on_flight_stats(7.0, 2.2, svc.limits.min_flight_bags - 1) == ""
    assert svc.on_flight_stats(math.nan, 2.2, svc.limits.min_flight_bags - 1) != ""
    svc.record_bsm(_bsm("0220800004", None), 0.0)
    assert svc.owes_flight_statistics("0220800004")   # lockstep: one weighed bag not counted
    assert svc.on_flight_stats(7.0, 2.2, svc.limits.min_flight_bags) == ""
    assert not svc.owes_flight_statistics("0220800004")
    svc.at_pickup("0220800004", 10.0)
    _vision(svc, "0220800004", VisionApplies.CONFIRMED_BEFORE_START)
    out = svc.plan_stage0("0220800004")
    assert out.publishes and out.lookup, out.reason
    assert out.mass_info is MassInformation.FLIGHT_STATISTICS
    assert (out.mass_mean, out.mass_sigma) == (7.0, 2.2)
    # the estimate at t_1 corrects a plan on the flight's statistics: a stage-1 solve
    _vision(svc, "0220800004", VisionApplies.CONFIRMED_MID_MOTION)
    assert svc.stage1_owes("0220800004") == "mass estimate"
    one = svc.plan_stage1("0220800004", _estimate("0220800004", 10.0))
    assert one.publishes and one.method == "SOLVE", one.reason
    assert (one.mass_info, one.target_info) == (MassInformation.ESTIMATE,
                                                TargetInformation.NOMINAL)
    assert one.solution.input.mass.mean == 10.0


def test_prior_and_a_correction_before_t0_is_the_database_7_lookup(service) -> None:
    out = _stage0(service, "0220800005", weight=None, bsm_at=0.0,
                  before=VisionApplies.BEFORE_START, target=MOVED)
    assert out.lookup and out.mass_info is MassInformation.PRIOR
    assert out.target_info is TargetInformation.VISION_BEFORE_T0
    assert tuple(out.solution.input.theta_f) == pytest.approx(MOVED)


def test_weight_and_a_correction_before_t0_are_solved_together(service) -> None:
    out = _stage0(service, "0220800006", weight=11.0, bsm_at=0.0,
                  before=VisionApplies.BEFORE_START, target=MOVED)
    assert out.method == "SOLVE" and out.solved
    assert (out.mass_info, out.target_info) == (MassInformation.BSM_EARLY,
                                                TargetInformation.VISION_BEFORE_T0)
    assert out.solution.input.mass.mean == 11.0 and out.solution.input.mass.sigma == 0.0
    assert tuple(out.solution.input.theta_f) == pytest.approx(MOVED)


def test_estimate_and_a_mid_motion_correction_are_solved_together(service) -> None:
    tag = "0220800007"
    _stage0(service, tag, weight=None, bsm_at=0.0)
    _vision(service, tag, VisionApplies.MID_MOTION, MOVED)
    one = service.plan_stage1(tag, _estimate(tag, 3.0))
    assert one.publishes and one.method == "SOLVE", one.reason
    assert (one.mass_info, one.target_info) == (MassInformation.ESTIMATE,
                                                TargetInformation.VISION_MID_MOTION)
    assert one.solution.input.mass.mean == 3.0
    assert tuple(one.solution.input.theta_f) == pytest.approx(MOVED)


def test_a_mid_motion_correction_with_an_unusable_estimate_is_the_database_6_lookup(
        service) -> None:
    tag = "0220800008"
    _stage0(service, tag, weight=None, bsm_at=0.0)
    _vision(service, tag, VisionApplies.MID_MOTION, MOVED)
    bad = MassEstimateInput(mean_kg=math.nan, standard_error_kg=0.04, valid=False, late=False,
                            tag_number=tag)
    one = service.plan_stage1(tag, bad)
    assert one.publishes and one.lookup, one.reason
    assert (one.mass_info, one.target_info) == (MassInformation.PRIOR,
                                                TargetInformation.VISION_MID_MOTION)


def test_a_weighed_bag_with_a_mid_motion_correction_is_solved_from_its_stage_0(
        service) -> None:
    tag = "0220800009"
    out = _stage0(service, tag, weight=6.0, bsm_at=10.0)
    _vision(service, tag, VisionApplies.MID_MOTION, MOVED)
    one = service.plan_stage1(tag)
    assert one.publishes and one.method == "SOLVE", one.reason
    assert (one.mass_info, one.target_info) == (MassInformation.BSM_AT_PICKUP,
                                                TargetInformation.VISION_MID_MOTION)
    assert one.solution.input.mass == out.solution.input.mass


def test_a_bag_without_an_estimate_keeps_theta_0r_by_principle_2(service) -> None:
    tag = "0220800010"
    _stage0(service, tag, weight=None, bsm_at=0.0)
    _vision(service, tag, VisionApplies.CONFIRMED_MID_MOTION)
    one = service.plan_stage1(tag, MassEstimateInput())
    assert one.solution is None and one.fallback
    assert one.cause in (Cause.INPUT_MISSING, Cause.INPUT_REJECTED)
