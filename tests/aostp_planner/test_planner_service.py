"""PlannerService in solve-only mode: every scenario path with real solves, bad inputs, service;
the PlanTrajectory service with the real database 2 (lookup or online solve); scenario 4 with
the real database 4 (principle 3: keep the previous trajectory).

Every outcome's typed ``cause`` (verdicts.Cause) is checked with its path: NONE for normal
answers, OVER_LIMIT, INPUT_REJECTED, INPUT_MISSING, INPUT_LATE, NO_VERIFIED_ANSWER.

One service per scenario per module (theta_0R costs about 1 s); the session solver is shared.
Where a test needs a solver or database that fails, a thin wrapper around the real one fails
on purpose (``_FailingSolver``, ``_Db4Stub``): that isolates the service's fallback logic.
"""

from __future__ import annotations

import dataclasses
import math

import pytest

from aostp_common.verdicts import Cause
from aostp_planner.database.lookup import TrajectoryDatabase
from aostp_planner.errors import InputError
from aostp_planner.inputs import MassEstimateInput
from aostp_planner.planner_service import PRINCIPLE_2, BsmNote, PlannerService, ServiceLimits

TAG = "0220000001"
UNLIMITED = ServiceLimits(solve_time_limit_s=3600.0)
"""Service limits without a practical wall-time limit on a solve [s]."""


@pytest.fixture(scope="module")
def services(solver):
    cache: dict[int, PlannerService] = {}

    def get(scenario: int) -> PlannerService:
        if scenario not in cache:
            # no wall-time limit that a loaded machine could reach: the outcome of these
            # tests must not depend on the machine's speed (the limit itself: below)
            cache[scenario] = PlannerService(solver.config, scenario, {}, solver=solver,
                                             limits=UNLIMITED)
        return cache[scenario]

    return get


def _bsm(tag: str, weight: float | None, valid: bool = True) -> dict:
    return {"tag_number": tag, "valid": valid, "weight_known": weight is not None,
            "weight_kg": math.nan if weight is None else weight, "category": 1,
            "reject_reason": "" if valid else "no .N element"}


def _assert_verified(out, stage: int = 0) -> None:
    assert out.publishes and out.verified and out.solution.verified, out.reason
    assert out.stage == stage
    assert out.solution.verification.max_violation <= 1e-6


class _FailingSolver:
    """The session solver for everything but ``solve``, which fails: it raises (as CasADi does
    on an IPOPT error) or returns an answer that did not verify. Isolates the service's logic
    from the solver (a genuinely infeasible request: ``test_plan_request_infeasible_...``)."""

    def __init__(self, real, failure: str, template) -> None:
        self._real, self.failure, self._template = real, failure, template
        self.calls: list[tuple] = []

    def __getattr__(self, name: str):
        return getattr(self._real, name)

    def solve(self, inp, **kwargs):
        self.calls.append((inp, kwargs))
        if self.failure == "raises":
            raise RuntimeError("Error in Function::call for 'aostp_cold' [IpoptInterface]")
        return dataclasses.replace(self._template, input=inp, success=False,
                                   status="Infeasible_Problem_Detected")


def test_unknown_scenario_refused(solver) -> None:
    with pytest.raises(InputError, match="scenario"):
        PlannerService(solver.config, 9, {}, solver=solver)


def test_theta_0r_is_robust_prior(services) -> None:
    svc = services(5)
    m = svc.theta_0r.input.mass
    assert (m.mean, m.sigma) == (7.5, 2.5) and svc.theta_0r.verified
    assert svc.mode == "solve"


def test_scenario1_solved_at_bsm_and_cached(services) -> None:
    svc = services(1)
    assert svc.on_bsm(_bsm(TAG, 8.2)) == ""
    out = svc.plan_stage0(TAG)
    _assert_verified(out)
    assert out.method == "CACHED_SOLVE" and out.mass_mean == 8.2 and out.mass_sigma == 0.0
    assert out.cause == Cause.NONE
    assert out.solution.input.mass.sigma == 0.0
    assert out.latency_s < 0.01  # no solve at pick-up


@pytest.mark.parametrize("weight, valid, note, cause", [
    (None, True, "bsm weight absent", Cause.INPUT_MISSING),
    (float("nan"), True, "not usable", Cause.INPUT_REJECTED),
    (-3.0, True, "not usable", Cause.INPUT_REJECTED),
    (0.0, True, "not usable", Cause.INPUT_REJECTED),
    (7.0, False, "bsm rejected", Cause.INPUT_REJECTED),
])
def test_scenario1_without_usable_weight_plans_on_prior(services, weight, valid, note,
                                                        cause) -> None:
    svc = services(1)
    tag = "0220000009"
    svc.bags.pop(tag, None)   # a fresh bag per case (repeated BSMs of a tag are duplicates)
    fields = _bsm(tag, weight, valid)
    if weight is not None:
        fields["weight_known"] = True
    assert note in svc.on_bsm(fields)
    out = svc.plan_stage0(tag)
    _assert_verified(out)
    assert out.method == "FALLBACK_REFERENCE" and out.fallback
    assert "robust on the category prior" in out.reason and note in out.reason
    assert (out.mass_mean, out.mass_sigma) == (7.5, 2.5)
    assert out.cause == cause


def test_record_bsm_is_typed(services) -> None:
    """record_bsm: the note with its cause and whether the tag repeated (no prose parsed);
    every BSM counts once in bsms_processed."""
    svc = services(5)
    counted = svc.bsms_processed
    assert svc.record_bsm(_bsm("0220000011", 8.0)) == BsmNote("", Cause.NONE)
    heavy = svc.record_bsm(_bsm("0220000013", 17.5))
    assert heavy.cause == Cause.OVER_LIMIT and not heavy.duplicate and heavy.text
    again = svc.record_bsm(_bsm("0220000011", 5.0))
    assert again.duplicate and again.cause == Cause.NONE and "ignored" in again.text
    absent = svc.record_bsm(_bsm("0220000014", None))
    assert absent.cause == Cause.INPUT_MISSING and absent.text == "bsm weight absent"
    assert svc.plan_stage0("0220000015").cause == Cause.NONE   # scenario 5: theta_0R
    svc.forget("0220000011")
    assert svc.finished("0220000011") and not svc.finished("0220000014")
    late = svc.record_bsm(_bsm("0220000011", 5.0))
    assert late.duplicate and "already handled" in late.text
    assert svc.bsms_processed == counted + 5


@pytest.mark.parametrize("scenario", [1, 2, 5])
def test_heavy_bag_goes_to_manual_handling(services, scenario) -> None:
    svc = services(scenario)
    tag = "0220000666"
    assert "manual handling" in svc.on_bsm(_bsm(tag, 17.5))
    out = svc.plan_stage0(tag)
    assert out.manual_handling and not out.publishes and out.solution is None
    assert "above the cell limit" in out.reason
    assert out.cause == Cause.OVER_LIMIT and out.method == "FALLBACK_REFERENCE"


def test_scenario2_warm_solve_from_nearest(services) -> None:
    svc = services(2)
    svc.on_bsm(_bsm("0220000201", 6.0))
    first = svc.plan_stage0("0220000201")
    _assert_verified(first)
    assert first.method == "SOLVE" and "solve-only" in first.reason
    svc.on_bsm(_bsm("0220000202", 6.4))
    second = svc.plan_stage0("0220000202")
    _assert_verified(second)
    assert second.solution.input.mass.mean == 6.4
    assert second.solution.t_f != first.solution.t_f


def test_scenario3_one_solve_per_distribution(services) -> None:
    svc = services(3)
    prior = svc.plan_stage0("0220000301")
    _assert_verified(prior)
    assert prior.method == "CACHED_SOLVE" and prior.source == "category_prior"
    assert svc.on_flight_stats(8.0, 2.0, 30) == ""
    solves = svc.counters.solves
    a = svc.plan_stage0("0220000302")
    b = svc.plan_stage0("0220000303")
    _assert_verified(a)
    assert a.solution is b.solution and b.method == "CACHED_SOLVE"
    assert (a.mass_mean, a.mass_sigma) == (8.0, 2.0)
    assert svc.counters.solves == solves  # solved at the flight_stats, not at pick-up


@pytest.mark.parametrize("mean, std", [(math.nan, 2.0), (8.0, math.inf), (-1.0, 2.0),
                                       (8.0, -0.5), (8.0, 50.0), (40.0, 2.0)])
def test_bad_flight_statistics_ignored(services, mean, std) -> None:
    svc = services(3)
    before = svc.flight
    assert "flight statistics ignored" in svc.on_flight_stats(mean, std, 3)
    assert svc.flight == before


def test_scenario4_running_statistics(services) -> None:
    svc = services(4)
    svc.on_flight_stats(7.0, 2.2, 12)
    out = svc.plan_stage0("0220000401")
    _assert_verified(out)
    assert out.solution.input.mass.mean == 7.0 and out.solution.input.mass.sigma == 2.2


def test_scenario4_failed_solve_keeps_the_previous_trajectory(services, monkeypatch) -> None:
    """Solve-only mode: the robust solve of new flight statistics fails -> principle 3."""
    svc = services(4)
    assert svc.on_flight_stats(6.8, 2.3, 20) == ""
    first = svc.plan_stage0("0220000411")
    _assert_verified(first)
    assert first.solution is not svc.theta_0r
    monkeypatch.setattr(svc, "solver", _FailingSolver(svc.solver, "raises", svc.theta_0r))
    assert svc.on_flight_stats(8.3, 2.1, 25) == ""
    out = svc.plan_stage0("0220000412")
    _assert_verified(out)
    assert out.method == "FALLBACK_KEEP_PREVIOUS" and out.fallback and not out.solved
    assert out.solution is first.solution
    assert (out.mass_mean, out.mass_sigma) == (6.8, 2.3)
    assert "solve failed" in out.reason and "principle 3" in out.reason
    assert first.cause == Cause.NONE and out.cause == Cause.NO_VERIFIED_ANSWER


@pytest.fixture(scope="module")
def db4_service(solver) -> PlannerService:
    """Scenario 4 with the package's database 4 (mean 6.0..9.0 kg, sigma 1.6..4.5 kg)."""
    db = TrajectoryDatabase.load(4, solver.config, solver=solver)
    return PlannerService(solver.config, 4, {4: db}, solver=solver, limits=UNLIMITED)


def test_scenario4_outside_db4_keeps_the_previous_trajectory(db4_service) -> None:
    """Flight statistics the cell accepts but DB 4 does not cover: no verified answer, so the
    previous stage-0 trajectory is kept (principle 3); before any bag that is theta_0R.
    (The first test on ``db4_service``: it needs a service that has planned nothing yet.)"""
    svc = db4_service
    mean_lo, mean_hi = svc.grid_range(4, "mass_mean")
    sigma_lo, sigma_hi = svc.grid_range(4, "mass_sigma")
    # accepted by the planner, outside the database (beyond the lookup's extrapolation, which
    # reaches a few grid steps; the sigma grid ends at 4.5 kg, 0.5 kg below the cell's limit)
    outside = [(mean_hi + 1.5, 2.0), (mean_lo - 1.0, 2.0), (7.5, sigma_lo - 0.8)]
    for mean, sigma in outside:
        assert 0.0 < mean <= svc.limits.max_mass_kg
        assert 0.0 <= sigma <= svc.limits.max_flight_sigma_kg
        assert not (mean_lo - 0.5 <= mean <= mean_hi + 0.5 and sigma_lo - 0.7 <= sigma)

    def plan(tag: str, mean: float, sigma: float):
        assert svc.on_flight_stats(mean, sigma, 40) == ""
        assert svc.flight[:2] == (mean, sigma)
        counted = (svc.counters.lookups, svc.counters.solves, svc.counters.fallbacks)
        out = svc.plan_stage0(tag)
        _assert_verified(out)
        return out, counted

    out, counted = plan("0220000421", *outside[0])
    assert out.method == "FALLBACK_KEEP_PREVIOUS" and out.solution is svc.theta_0r
    # in range: a verified lookup for the new distribution
    inside, _ = plan("0220000422", 7.23, 2.2)
    assert inside.method in ("ORDER0", "ORDER1", "NEIGHBOUR") and not inside.fallback
    assert inside.cause == Cause.NONE
    assert (inside.solution.input.mass.mean, inside.solution.input.mass.sigma) == (7.23, 2.2)
    for i, (mean, sigma) in enumerate(outside):
        out, counted = plan(f"02200004{30 + i}", mean, sigma)
        assert out.method == "FALLBACK_KEEP_PREVIOUS"
        assert out.solution is inside.solution      # the previous trajectory, not a new one
        assert (out.mass_mean, out.mass_sigma) == (7.23, 2.2)
        assert out.knowledge == "previous flight distribution"
        assert out.lookup and out.fallback and not out.solved
        assert "outside the database range" in out.reason
        assert "keeping the previous trajectory (principle 3)" in out.reason
        assert out.cause == Cause.NO_VERIFIED_ANSWER
        # one lookup, no solve, one fallback
        assert (svc.counters.lookups, svc.counters.solves, svc.counters.fallbacks) == (
            counted[0] + 1, counted[1], counted[2] + 1)


class _Db4Stub:
    """Database 4 whose lookup gives a fixed answer; the rest is the real database."""

    def __init__(self, real, answer) -> None:
        self._real, self._answer = real, answer

    def __getattr__(self, name: str):
        return getattr(self._real, name)

    def lookup(self, values, start=None, previous=None, allow_solve=True):
        return self._answer(values, previous)


@pytest.mark.parametrize("answer, why", [
    ("unverified", "candidate violates"),
    ("keep_previous", "no verified approximation"),
    ("raises", "lookup failed"),
])
def test_scenario4_no_verified_db4_answer_keeps_the_previous_trajectory(
        db4_service, monkeypatch, answer, why) -> None:
    """Inside the grid, but the lookup has no verified candidate (the database's own
    principle-3 answer, an unverified candidate, or an error): the previous trajectory."""
    from aostp_planner.database.lookup import LookupResult

    svc = db4_service
    assert svc.on_flight_stats(7.51, 2.4, 50) == ""
    previous = svc.plan_stage0("0220000441")
    _assert_verified(previous)
    assert previous.method != "FALLBACK_KEEP_PREVIOUS"

    def stub(values, prev):
        assert prev is previous.solution  # the service hands the database its previous answer
        if answer == "raises":
            raise RuntimeError("stub database error")
        if answer == "keep_previous":
            return LookupResult("keep_previous", prev.input, prev.x, None, prev.verified, 0.0,
                                reason="no verified approximation: keep the previous "
                                "trajectory (principle 3)", _solution=prev)
        return LookupResult("order1", prev.input, prev.x, None, False, 0.0,
                            reason="candidate violates the torque limit")

    monkeypatch.setattr(svc, "databases", {4: _Db4Stub(svc.database, stub)})
    assert svc.on_flight_stats(7.8, 2.5, 60) == ""
    out = svc.plan_stage0("0220000442")
    _assert_verified(out)
    assert out.method == "FALLBACK_KEEP_PREVIOUS" and out.fallback and out.lookup
    assert out.solution is previous.solution
    assert why in out.reason and "keeping the previous trajectory (principle 3)" in out.reason
    assert out.cause == Cause.NO_VERIFIED_ANSWER
    # reported with the distribution it was planned for, not the new statistics
    assert (out.mass_mean, out.mass_sigma) == (7.51, 2.4)
    assert out.knowledge == "previous flight distribution"


def test_scenario5_stage1_from_estimate(services) -> None:
    svc = services(5)
    svc.warm_up()
    s0 = svc.plan_stage0(TAG)
    _assert_verified(s0)
    assert s0.solution is svc.theta_0r
    s1 = svc.plan_stage1(TAG, estimate=MassEstimateInput(mean_kg=10.2, standard_error_kg=0.03,
                                                         valid=True, tag_number=TAG))
    _assert_verified(s1, stage=1)
    traj = s1.solution.trajectory
    assert traj.t_start == pytest.approx(svc.t_1)
    # built from theta_0R's state at t_1
    th_ref, qd_ref, _ = svc.theta_0r.trajectory.kinematic_state(svc.t_1)
    th, qd, _ = traj.kinematic_state(svc.t_1)
    assert th[:, 0] == pytest.approx(th_ref[:, 0], abs=1e-9)
    assert qd[:, 0] == pytest.approx(qd_ref[:, 0], abs=1e-6)
    assert traj.s_start == pytest.approx(svc.theta_0r.trajectory.global_path_parameter(0.2))
    assert s1.mass_mean == 10.2 and s1.mass_sigma == pytest.approx(0.03)
    assert s0.cause == Cause.NONE and s1.cause == Cause.NONE


@pytest.mark.parametrize("estimate, why", [
    ({"mean_kg": math.nan, "standard_error_kg": 0.03}, "not finite"),
    ({"mean_kg": math.inf, "standard_error_kg": 0.03}, "not finite"),
    ({"mean_kg": -2.0, "standard_error_kg": 0.03}, "outside"),
    ({"mean_kg": 22.0, "standard_error_kg": 0.03}, "outside"),
    ({"mean_kg": 8.0, "standard_error_kg": -0.1}, "negative"),
    ({"mean_kg": 8.0, "standard_error_kg": 4.0}, "huge"),
    ({"mean_kg": 8.0, "standard_error_kg": math.nan}, "not finite"),
    ({"mean_kg": 8.0, "standard_error_kg": 0.03, "late": True}, "late"),
    ({"mean_kg": 8.0, "standard_error_kg": 0.03, "valid": False}, "no valid estimate"),
    ({"mean_kg": 8.0, "standard_error_kg": 0.03, "tag_number": "0220009999"}, "not the bag"),
])
def test_scenario5_bad_estimate_keeps_theta_0r(services, estimate, why) -> None:
    svc = services(5)
    tag = "0220000501"
    svc.plan_stage0(tag)
    fallbacks = svc.counters.fallbacks
    out = svc.plan_stage1(tag, estimate=MassEstimateInput(**estimate))
    assert out is not None and out.solution is None and not out.publishes
    assert out.method == "FALLBACK_REFERENCE" and out.fallback
    assert out.reason.startswith(PRINCIPLE_2) and why in out.reason
    assert svc.counters.fallbacks == fallbacks + 1
    # a usable estimate stamped after t_0 + t_1 is late; any other refusal is a rejection
    assert out.cause == (Cause.INPUT_LATE if why == "late" else Cause.INPUT_REJECTED)
    assert svc.check_estimate(tag, estimate["mean_kg"], estimate["standard_error_kg"],
                              estimate.get("valid", True), estimate.get("late", False),
                              estimate.get("tag_number")) == (out.cause,
                                                              out.reason.split(": ", 1)[1])


def test_late_and_bad_estimate_is_rejected_not_late(services) -> None:
    """A late estimate that also fails a check: INPUT_REJECTED (the check comes first)."""
    cause, why = services(5).check_estimate(TAG, math.nan, 0.03, late=True)
    assert cause == Cause.INPUT_REJECTED and "not finite" in why


def test_stage1_without_stage0_or_in_other_scenarios(services) -> None:
    assert services(3).plan_stage1(TAG, estimate=MassEstimateInput(mean_kg=8.0)) is None
    out = services(5).plan_stage1("0220000599", estimate=MassEstimateInput(
        mean_kg=8.0, standard_error_kg=0.03))
    assert out.solution is None and "no stage-0 reference" in out.reason
    assert out.cause == Cause.NO_VERIFIED_ANSWER


def test_scenario6_vision_mid_motion(services) -> None:
    svc = services(6)
    tag = "0220000601"
    _assert_verified(svc.plan_stage0(tag))
    target = (2.352, 1.045, 0.788)
    assert svc.on_vision(tag, target, True, 1) == ""
    out = svc.plan_stage1(tag)
    _assert_verified(out, stage=1)
    assert out.solution.input.theta_f == pytest.approx(target)
    assert out.cause == Cause.NONE


@pytest.mark.parametrize("target, reachable, why", [
    ((2.352, 1.045, 0.788), False, "unreachable"),
    ((math.nan, 1.045, 0.788), True, "not 3 finite"),
    ((2.352, 1.045), True, "not 3 finite"),
    ((9.0, 1.045, 0.788), True, "joint limits"),
    ((2.40, 1.045, 0.788), True, "outside the database 6 range"),
])
def test_scenario6_bad_correction_keeps_stage0(services, target, reachable, why) -> None:
    svc = services(6)
    tag = "0220000602"
    svc.plan_stage0(tag)
    svc.on_vision(tag, target, reachable, 1, "beyond the cart")
    out = svc.plan_stage1(tag)
    assert out.solution is None and out.fallback
    assert why in out.reason and "nominal target" in out.reason
    assert out.cause == Cause.INPUT_REJECTED


@pytest.mark.parametrize("tag, before_t0", [("0220000603", False), ("0220000604", True)])
def test_scenario6_without_mid_motion_correction_keeps_stage0(services, tag, before_t0) -> None:
    """No vision correction at all (or only one for before t_0, which scenario 6 does not use):
    no stage 1, the bag finishes on its stage-0 reference to the nominal target, no solve."""
    svc = services(6)
    s0 = svc.plan_stage0(tag)
    _assert_verified(s0)
    assert s0.solution is svc.theta_0r
    assert s0.solution.input.theta_f == pytest.approx(svc.theta_f_nominal)
    if before_t0:
        assert svc.on_vision(tag, (2.352, 1.045, 0.788), True, 0) == ""
    counted = (svc.counters.solves, svc.counters.lookups, svc.counters.fallbacks)
    out = svc.plan_stage1(tag)
    assert out is not None and out.stage == 1 and out.tag == tag
    assert out.solution is None and not out.publishes and not out.verified
    assert out.method == "FALLBACK_REFERENCE" and out.fallback and not out.solved
    assert out.reason.startswith("keeping the stage-0 reference: ")
    assert "no mid-motion vision correction" in out.reason
    assert "bag keeps its nominal target" in out.reason
    assert out.cause == Cause.INPUT_MISSING
    assert (svc.counters.solves, svc.counters.lookups, svc.counters.fallbacks) == (
        counted[0], counted[1], counted[2] + 1)
    assert svc.bags[tag].stage0 is s0 and svc.bags[tag].stage1 is out


def test_scenario7_before_start(services) -> None:
    svc = services(7)
    tag = "0220000701"
    target = (2.347, 1.050, 0.782)
    assert svc.on_vision(tag, target, True, 0) == ""
    out = svc.plan_stage0(tag)
    _assert_verified(out)
    assert out.solution.input.theta_f == pytest.approx(target) and out.source == "vision"
    assert out.cause == Cause.NONE
    # none / unreachable: nominal target on theta_0R
    out = svc.plan_stage0("0220000702")
    _assert_verified(out)
    assert out.solution is svc.theta_0r and "no vision correction" in out.reason
    assert out.cause == Cause.INPUT_MISSING
    svc.on_vision("0220000703", target, False, 0, "occluded")
    out = svc.plan_stage0("0220000703")
    assert out.solution is svc.theta_0r and "unreachable" in out.reason
    assert out.cause == Cause.INPUT_REJECTED
    # outside the grid but inside the limits: solved warm (principle 1)
    svc.on_vision("0220000704", (2.30, 1.047, 0.785), True, 0)
    out = svc.plan_stage0("0220000704")
    _assert_verified(out)
    assert out.method == "SOLVE" and "principle 1" in out.reason
    assert out.cause == Cause.NO_VERIFIED_ANSWER


def test_counters_and_latency(services) -> None:
    c = services(5).counters
    assert c.solves >= 1 and c.fallbacks >= 1 and c.latencies
    assert 0.0 <= c.percentile(50) <= c.percentile(99)


# -- the PlanTrajectory service -----------------------------------------------------------------
def _request(**changes) -> dict:
    req = {"scenario": 5, "stage": 0, "mass_mean_kg": 7.0, "mass_stddev_kg": 1.0,
           "distribution": 0, "target_joint_angles": [], "start_time_s": 0.0,
           "start_state_theta": [], "start_state_thetadot": [], "start_path_parameter": 0.0,
           "start_beta": 0.0}
    req.update(changes)
    return req


def test_plan_request_stage0_valid(services) -> None:
    out = services(5).plan_request(**_request(target_joint_angles=[2.35, 1.05, 0.79]))
    _assert_verified(out)
    assert out.solution.input.theta_f == pytest.approx((2.35, 1.05, 0.79))
    assert out.cause == Cause.NONE


def test_plan_request_stage1_valid(services) -> None:
    svc = services(5)
    ref = svc.theta_0r.trajectory
    th, qd, _ = ref.kinematic_state(0.2)
    out = svc.plan_request(**_request(
        stage=1, mass_mean_kg=9.0, mass_stddev_kg=0.04, start_time_s=0.2,
        start_state_theta=list(th[:, 0]), start_state_thetadot=list(qd[:, 0]),
        start_path_parameter=ref.global_path_parameter(0.2), start_beta=ref.beta_at_time(0.2)))
    _assert_verified(out, stage=1)


MALFORMED = [
    ({"scenario": 9}, "scenario"),
    ({"stage": 2}, "stage"),
    ({"mass_mean_kg": math.nan}, "mass_mean_kg"),
    ({"mass_mean_kg": -1.0}, "mass_mean_kg"),
    ({"mass_mean_kg": 99.0}, "mass_mean_kg"),
    ({"mass_stddev_kg": math.inf}, "mass_stddev_kg"),
    ({"distribution": 7}, "distribution"),
    ({"target_joint_angles": [1.0, 2.0]}, "target_joint_angles"),
    ({"target_joint_angles": [1.0, math.nan, 0.5]}, "target_joint_angles"),
    ({"target_joint_angles": [9.0, 1.0, 0.5]}, "target_joint_angles"),
    ({"start_time_s": -1.0}, "start_time_s"),
    ({"start_path_parameter": 0.3}, "start_path_parameter"),
    ({"start_state_thetadot": [0.1, 0.0, 0.0]}, "start_state_thetadot"),
    ({"stage": 1, "start_state_theta": [0.1, 0.2]}, "start_state_theta"),
    ({"stage": 1, "start_state_theta": [0.1, 0.8, 1.5], "start_state_thetadot": [0, 0, 0],
      "start_path_parameter": 1.2, "start_beta": 1.0}, "start_path_parameter"),
    ({"stage": 1, "start_state_theta": [0.1, 0.8, 1.5], "start_state_thetadot": [0, 0, 0],
      "start_path_parameter": 0.2, "start_beta": -1.0}, "start_beta"),
]


@pytest.mark.parametrize("changes, field", MALFORMED)
def test_plan_request_malformed(services, changes, field) -> None:
    out = services(5).plan_request(**_request(**changes))
    assert not out.publishes and out.solution is None
    assert field in out.reason and out.cause == Cause.INPUT_REJECTED


def _stage1_request(svc, **changes) -> dict:
    ref = svc.theta_0r.trajectory
    th, qd, _ = ref.kinematic_state(0.2)
    return _request(**{"stage": 1, "mass_mean_kg": 9.0, "mass_stddev_kg": 0.04,
                       "start_time_s": 0.2, "start_state_theta": list(th[:, 0]),
                       "start_state_thetadot": list(qd[:, 0]),
                       "start_path_parameter": ref.global_path_parameter(0.2),
                       "start_beta": ref.beta_at_time(0.2), **changes})


NO_SOLUTION = "no verified solution for this request (solver failed)"


@pytest.mark.parametrize("stage", [0, 1])
@pytest.mark.parametrize("failure", ["raises", "unverified"])
def test_plan_request_without_a_verified_solution_is_refused(services, monkeypatch, stage,
                                                             failure) -> None:
    svc = services(5)
    failing = _FailingSolver(svc.solver, failure, svc.theta_0r)
    monkeypatch.setattr(svc, "solver", failing)
    req = _request(mass_mean_kg=8.1, mass_stddev_kg=1.5) if stage == 0 else \
        _stage1_request(svc, mass_mean_kg=8.1)
    counted = (svc.counters.lookups, svc.counters.solves, len(svc.counters.latencies))
    out = svc.plan_request(**req)
    assert not out.publishes and out.solution is None and not out.verified
    assert out.reason == NO_SOLUTION and out.cause == Cause.NO_VERIFIED_ANSWER
    assert out.stage == stage
    # it was tried on the request's input: stage 0 warm from the seeds (theta_0R among them),
    # then cold; stage 1 never warm from theta_0R (other coordinates) but from its remainder
    assert failing.calls
    assert "warm" not in failing.calls[-1][1]
    if stage == 0:
        assert len(failing.calls) >= 2
        assert any(kw.get("warm") is svc.theta_0r for _, kw in failing.calls)
    else:
        assert not any(kw.get("warm") is svc.theta_0r for _, kw in failing.calls)
        # from stage-1 seeds of earlier requests where there are any, else theta_0R's remainder
        assert any(kw.get("previous") is svc.theta_0r
                   or getattr(kw.get("warm"), "input", None) is not None
                   and kw["warm"].input.start.stage == 1 for _, kw in failing.calls)
    for inp, _ in failing.calls:
        assert inp.mass.mean == 8.1 and inp.start.stage == stage
    assert (svc.counters.lookups, svc.counters.solves, len(svc.counters.latencies)) == counted


@pytest.mark.slow
def test_plan_request_infeasible_is_refused(services) -> None:
    """A well-formed stage-1 request no trajectory satisfies: joint 1 at its limit moving
    outward at its speed limit. Real solver (IPOPT gives up after about 30 s per attempt)."""
    svc = services(5)
    lim = svc.config.limits
    theta = [lim.theta_max[0], 0.8, 1.5]
    thetadot = [lim.thetadot_max[0], 0.0, 0.0]
    counted = (svc.counters.lookups, svc.counters.solves)
    out = svc.plan_request(**_stage1_request(svc, start_state_theta=theta,
                                             start_state_thetadot=thetadot))
    assert not out.publishes and out.solution is None
    assert out.reason == NO_SOLUTION
    assert (svc.counters.lookups, svc.counters.solves) == counted


# -- the PlanTrajectory service with database 2 ---------------------------------------------------
@pytest.fixture(scope="module")
def db_service(solver) -> PlannerService:
    """Scenario 2 with the package's database 2 (known mass 0.15..15.10 kg, nominal target)."""
    db = TrajectoryDatabase.load(2, solver.config, solver=solver)
    return PlannerService(solver.config, 2, {2: db}, solver=solver, limits=UNLIMITED)


def _known_mass(**changes) -> dict:
    return _request(**{"scenario": 2, "mass_stddev_kg": 0.0, **changes})


def test_plan_request_in_db2_range_answered_by_lookup(services, db_service) -> None:
    svc = db_service
    before = (svc.counters.lookups, svc.counters.solves)
    req = _known_mass(mass_mean_kg=3.337, start_time_s=2.5)
    out = svc.plan_request(**req)
    _assert_verified(out)
    assert out.method in ("ORDER0", "ORDER1", "NEIGHBOUR"), out.method
    assert out.lookup and not out.solved and not out.fallback and out.reason == ""
    assert out.cause == Cause.NONE
    assert (svc.counters.lookups, svc.counters.solves) == (before[0] + 1, before[1])
    assert svc.counters.last_method == out.method
    assert out.latency_s < 0.5  # a lookup with its verification, no solve (about 1 s)
    sol = out.solution
    m = sol.input.mass
    assert (m.mean, m.sigma) == (3.337, 0.0) and sol.input.theta_f == svc.theta_f_nominal
    # the trajectory starts at start_time_s, as on the solve path
    assert sol.trajectory.t_start == pytest.approx(2.5) and sol.input.start.t == 2.5
    assert sol.t_f == pytest.approx(2.5 + sol.duration)
    # the same request solved online (solve-only mode): the same answer
    online = services(2).plan_request(**req)
    _assert_verified(online)
    assert online.method == "SOLVE" and online.solved and not online.lookup
    assert online.solution.trajectory.t_start == pytest.approx(2.5)
    assert sol.objective == pytest.approx(online.solution.objective, rel=1e-3)
    assert sol.duration == pytest.approx(online.solution.duration, abs=5e-3)
    assert sol.objective <= online.solution.objective * (1.0 + 1e-5)


@pytest.mark.parametrize("changes", [
    {"target_joint_angles": [2.35, 1.047, 0.785]},     # the nominal target, given
    {"start_state_theta": [0.0, 0.785, 1.57]},         # the nominal start, given
    {"distribution": 1, "mass_mean_kg": 11.02},        # sigma 0: the distribution does not enter
    {"scenario": 5, "mass_mean_kg": 0.16},             # what is asked counts, not the label
])
def test_plan_request_covered_variants_answered_by_lookup(db_service, changes) -> None:
    out = db_service.plan_request(**_known_mass(**changes))
    _assert_verified(out)
    assert out.method != "SOLVE" and out.lookup and not out.solved
    m = out.solution.input.mass
    assert m.sigma == 0.0 and m.mean == changes.get("mass_mean_kg", 7.0)
    assert m.distribution == ("uniform" if changes.get("distribution") else "normal")


@pytest.mark.parametrize("changes, why, looked_up", [
    ({"mass_mean_kg": 0.1}, "outside the database range", True),
    ({"mass_stddev_kg": 0.5}, "known masses", False),
    ({"target_joint_angles": [2.352, 1.045, 0.788]}, "nominal target only", False),
])
def test_plan_request_outside_db2_solved_online(db_service, changes, why, looked_up) -> None:
    svc = db_service
    solves = svc.counters.solves
    out = svc.plan_request(**_known_mass(**changes))
    _assert_verified(out)
    assert out.method == "SOLVE" and out.solved and svc.counters.solves == solves + 1
    assert why in out.reason and "solved online" in out.reason
    assert out.lookup == looked_up and out.fallback == looked_up
    # a lookup without a verified answer is a fallback; a request the database does not
    # describe is simply solved
    assert out.cause == (Cause.NO_VERIFIED_ANSWER if looked_up else Cause.NONE)
    m = out.solution.input.mass
    assert (m.mean, m.sigma) == (changes.get("mass_mean_kg", 7.0),
                                 changes.get("mass_stddev_kg", 0.0))


def test_plan_request_outside_db2_without_a_verified_solution(db_service, monkeypatch) -> None:
    """Outside the database and the online solve fails: refused, saying both."""
    failing = _FailingSolver(db_service.solver, "unverified", db_service.theta_0r)
    monkeypatch.setattr(db_service, "solver", failing)
    out = db_service.plan_request(**_known_mass(mass_mean_kg=0.1))
    assert not out.publishes and out.solution is None
    # why the database did not answer is kept after the refusal
    assert out.reason.startswith(NO_SOLUTION + "; database 2: outside the database range")
    assert failing.calls and failing.calls[0][0].mass.mean == 0.1


@pytest.mark.parametrize("changes, field", MALFORMED)
def test_plan_request_malformed_with_database(db_service, changes, field) -> None:
    counted = (db_service.counters.lookups, db_service.counters.solves)
    out = db_service.plan_request(**_known_mass(**changes))
    assert not out.publishes and out.solution is None
    assert field in out.reason
    assert (db_service.counters.lookups, db_service.counters.solves) == counted


@pytest.mark.parametrize("scenario, covered, outside", [
    (4, {"mass_mean_kg": 7.2, "mass_stddev_kg": 2.2},
     # (a uniform is queried at its equal-interval normal: tests/aostp_planner/
     # test_uniform_route.py)
     [({"mass_mean_kg": 7.2, "mass_stddev_kg": 2.2,
        "target_joint_angles": [2.347, 1.050, 0.782]}, "nominal target only")]),
    (7, {"mass_mean_kg": 7.5, "mass_stddev_kg": 2.5, "target_joint_angles": [2.347, 1.050, 0.782]},
     [({"mass_mean_kg": 7.0, "mass_stddev_kg": 2.5}, "differs from the fixed"),
      ({"mass_mean_kg": 7.5, "mass_stddev_kg": 0.0}, "differs from the fixed")]),
])
def test_plan_request_coverage_read_from_the_spec(solver, scenario, covered, outside) -> None:
    """DB 4 (mean, sigma; normal; nominal target), DB 7 (targets at 7.5/2.5 kg)."""
    db = TrajectoryDatabase.load(scenario, solver.config, solver=solver)
    svc = PlannerService(solver.config, scenario, {scenario: db}, solver=solver,
                         limits=UNLIMITED)
    out = svc.plan_request(**_request(scenario=scenario, **covered))
    _assert_verified(out)
    assert out.method != "SOLVE" and out.lookup and not out.solved
    target = covered.get("target_joint_angles")
    assert out.solution.input.theta_f == pytest.approx(target or svc.theta_f_nominal)
    assert out.solution.input.mass.sigma == covered["mass_stddev_kg"]
    for changes, why in outside:  # the decision only (each would be a 1 s solve)
        req = {**covered, **changes}
        mass = solver.config.mass_model(req["mass_mean_kg"], req["mass_stddev_kg"],
                                        "uniform" if req.get("distribution") else "normal")
        target = req.get("target_joint_angles")
        query = svc._request_query(mass, tuple(target) if target else None, None)
        assert isinstance(query, str) and why in query, query


def test_online_solves_stop_at_the_time_limit(solver) -> None:
    """An IPOPT run past solve_time_limit_s counts as failed: the request is refused."""
    svc = PlannerService(solver.config, 3, {}, solver=solver,
                         limits=ServiceLimits(solve_time_limit_s=0.05))
    out = svc.plan_request(**_request(mass_mean_kg=9.3, mass_stddev_kg=1.7))
    assert out.solution is None and "no verified solution" in out.reason
    relaxed = PlannerService(solver.config, 3, {}, solver=solver, limits=UNLIMITED)
    assert relaxed.plan_request(**_request(mass_mean_kg=9.3, mass_stddev_kg=1.7)).verified
