"""The planner's brain: inputs, caches, the per-scenario policy and its fallbacks (no ROS).

:class:`PlannerService` holds the scenario (a row of :data:`aostp_common.scenarios.SCENARIOS`:
what is known when, which database, which fallback principle), the solver, the optional
trajectory database, the caches (by tag, by flight distribution) and the robust reference
trajectory theta_0R, and turns what is known about a bag into a verified trajectory or into a
defined fallback with a reason. How each scenario answers is its policy
(:mod:`aostp_planner.scenario_policies`, chosen by the scenario number); the service gives the
policies a narrow interface (lookup, solve, keep, reference outcomes) and verifies every
answer once more. The ROS node (``planner_node``) only converts messages and calls it.

Bad input and its defined outcome (every answer is verified before it is returned; theta_0R,
robust for mean 7.5 kg / sigma 2.5 kg at alpha 0.9973, i.e. for every bag the cell accepts,
is the universal safe stage-0 answer):

* BSM weight absent / invalid BSM / weight <= 0 or not finite (scenarios 1, 2): robust
  planning on the category prior, reason "bsm weight ... : robust on the category prior";
* BSM weight above the cell limit (``max_mass_kg``, 15 kg): **manual handling**. The planner
  publishes no reference for that tag (``PlanOutcome.manual_handling``; the node publishes a
  MANUAL_HANDLING ``PlannerVerdict`` and reports it on /planner/status and /diagnostics); the
  controller, which owns the bag events, sends the bag to manual handling. Publishing an
  unverified reference instead would put a trajectory on the wire that must never run.
* flight statistics NaN/inf/negative/huge: ignored, the previous distribution (or the prior)
  stays in force;
* mass estimate invalid, NaN/inf, negative, above the limit, standard error negative/huge,
  another tag, or published after t_0 + t_1 (late): no stage 1; "keeping theta_0R
  (principle 2)";
* vision correction unreachable, NaN, outside the joint limits or outside the database grid:
  scenario 6 keeps the stage-0 reference to the nominal target (no stage 1); scenario 7 plans
  to the nominal target (theta_0R) when unusable, and outside the grid (but within limits)
  solves warm (principle 1: the bag is not moving yet);
* a lookup whose answer does not verify, or a solve that fails: stage 0 falls back to
  theta_0R, stage 1 keeps stage 0.

Every outcome carries a typed ``PlanOutcome.cause`` (:class:`aostp_common.verdicts.Cause`,
equal to ``PlannerVerdict.CAUSE_*``): OVER_LIMIT for a weight above the limit, INPUT_REJECTED
for an input (BSM weight, estimate, correction, service request) that fails its checks,
INPUT_MISSING where none came, INPUT_LATE for an estimate stamped after t_0 + t_1,
NO_VERIFIED_ANSWER for a lookup or solve without a verified answer (its fallback), NONE for a
normal answer. ``reason`` is the same decision in prose, for people.

The PlanTrajectory service (:meth:`PlannerService.plan_request`) checks every field
(:mod:`aostp_planner.request_checks`), then answers a stage-0 request that the held database
describes by its verified lookup: DB 2 a known mass (mass_stddev_kg 0) to the nominal target
from the nominal start, DB 4 a normal distribution to the nominal target, DB 7 the fixed
7.5/2.5 kg distribution to a target (empty: the nominal one) - as read from the database's
spec (stage, axes, fixed values). Everything else (stage 1, other distributions or targets, a
lookup outside the range or without a verified answer) is solved online (SOLVE); a failed
solve is refused.

Every online solve (scenario 1 at the BSM, scenario 3 at new flight statistics, principle 1
at the pick-up, stage 1 without a database, service requests) starts warm from the nearest
verified point of the databases held that describe its input (:mod:`aostp_planner.warm_seeds`:
DB 2 a known mass, DB 4/5 a distribution, DB 7/6 a target), Newton first (tens of ms), then
IPOPT warm, then cold (seconds). At the pick-up in real time the solve has a wall-time budget
(``stage0_solve_budget_s``); past it the bag takes the scenario's fallback (cause
NOT_FINISHED), not manual handling.
"""

from __future__ import annotations

import math
import threading
import time
from collections import deque
from collections.abc import Mapping
from dataclasses import replace
from typing import Any

import numpy as np

from aostp_common.bsm import counts_in_flight_statistics
from aostp_common.config_schema import cell_constants
from aostp_common.scenarios import SCENARIO_TEXT, SCENARIOS, MassKnowledge, Stage1Trigger
from aostp_common.verdicts import Cause, VisionApplies
from aostp_planner.config import AostpConfig, default_config
from aostp_planner.errors import AostpError, InputError
from aostp_planner.inputs import (
    BsmInput,
    FlightDistribution,
    LookupQuery,
    MassEstimateInput,
    ServiceLimits,
    check_estimate,
    finite,
    vec3,
)
from aostp_planner.mass_model import MassModel
from aostp_planner.outcomes import (
    LOOKUP_METHODS,
    METHODS,
    PRINCIPLE_2,
    VERDICT_MANUAL,
    VERDICT_NO_CORRECTION,
    VERDICT_REFERENCE,
    BagRecord,
    BsmNote,
    Counters,
    PlanOutcome,
    information_defaults,
    keep_text,
    status_text,
)
from aostp_planner.problem import PlanningInput, StartState
from aostp_planner.request_checks import (
    CheckedRequest,
    PlanRequest,
    check_request,
    database_query,
)
from aostp_planner.scenario_policies import ESTIMATE_CORRECTS, LookupAnswer, policy_for
from aostp_planner.solve import AostpSolver, Solution, validate_input, validate_target
from aostp_planner.time_optimal import (
    ENERGY_WEIGHTED,
    PURE_TIME,
    TIME_MODES,
    RetimeError,
    cell_torque_limits,
    expected_energy,
    remainder,
    retime,
)
from aostp_planner.uniform_route import (
    BsmWeightSettings,
    WeighedBags,
    as_uniform,
    load_planner_settings,
)
from aostp_planner.warm_seeds import WarmSeeds

__all__ = ["LOOKUP_METHODS", "METHODS", "PRINCIPLE_2", "VERDICT_MANUAL", "VERDICT_NO_CORRECTION",
           "VERDICT_REFERENCE", "BagRecord", "BsmNote", "Counters", "PlanOutcome",
           "PlannerService", "ServiceLimits", "stage0_solve_budget", "status_text"]

FINISHED_TAGS_KEPT = 10000
"""How many finished tags the planner remembers (to ignore their late duplicate BSMs)."""
STAGE1_SEEDS_KEPT = 50
"""How many stage-1 solutions are kept as warm starts (solve-only mode)."""
EARLY_SOLVES_KEPT = 1000
"""How many wall times of solves at input arrival the status line summarises (newest)."""
RETIMED_KEPT = 64
"""How many retimed solutions pure-time mode memoises (theta_0R's, recent stage-1 answers)."""
SEEDS_TRIED = 3
"""How many seeds (nearest first) an online solve tries the active-set Newton step from
before IPOPT runs warm from the nearest."""
STAGE0_SOLVE_SHARE = 0.8
"""Share of the pick-up dwell (``pickup_dwell_s``, the stage-0 real-time budget) an online
solve at the pick-up may take in real time (:func:`stage0_solve_budget`); the rest is for
verifying, converting and publishing the answer."""


def stage0_solve_budget(pickup_dwell_s: float, lockstep: bool) -> float | None:
    """The ``stage0_solve_budget_s`` of a planner [s]: a share of the pick-up dwell on the
    wall clock, None (no budget) in lockstep sim time, where the clock waits for the answer
    and a bag's outcome must not depend on the machine's speed (docs/lockstep.md)."""
    return None if lockstep else STAGE0_SOLVE_SHARE * float(pickup_dwell_s)


class PlannerService:
    """Scenario logic, caches and fallbacks of the planner (thread-safe, no ROS).

    ``databases`` maps DB id (the scenario's ``database`` in the scenario table) -> loaded
    ``TrajectoryDatabase`` (or is empty: solve-only mode); databases other than the
    scenario's own only seed its online solves (:mod:`aostp_planner.warm_seeds`). ``t_1`` [s]
    is the stage-1 correction time on the motion clock (t_0 = 0). ``stage0_solve_budget_s``
    [s]: wall time an online solve at the pick-up may take before the bag takes the
    scenario's fallback (cause NOT_FINISHED); None: no budget (:func:`stage0_solve_budget`).
    """

    def __init__(self, config: AostpConfig | None, scenario: int,
                 databases: dict[int, Any] | None = None, *, t_1: float | None = None,
                 limits: ServiceLimits | None = None, solver: AostpSolver | None = None,
                 grids: dict[int, Any] | None = None,
                 stage0_solve_budget_s: float | None = None,
                 bsm_weight: BsmWeightSettings | None = None,
                 time_mode: str = ENERGY_WEIGHTED) -> None:
        if scenario not in tuple(SCENARIOS):
            raise InputError(f"scenario must be one of {SCENARIO_TEXT}, got {scenario!r}")
        if time_mode not in TIME_MODES:
            raise InputError(f"time_mode must be one of {', '.join(TIME_MODES)}, got "
                             f"{time_mode!r}")
        # pure_time: every published answer retimed along its path (_pure_time)
        self.time_mode = time_mode
        self._retimed: dict[int, tuple[Solution, Solution]] = {}
        self._bsms_processed = 0
        # BSM weights received that the flight statistics count (their sample_count is owed
        # them: aostp_common.bsm.counts_in_flight_statistics)
        self.weights_received = 0
        self.flight_statistics_count = 0     # sample_count of the newest flight statistics
        self.config = config or default_config()
        self.scenario = scenario
        self.spec = SCENARIOS[scenario]
        self.databases = dict(databases or {})
        self.limits = limits or ServiceLimits()
        nominal = self.config.problem.nominal
        self.t_1 = float(t_1 if t_1 is not None else nominal.t_1)
        self.prior = self.mass(nominal.prior_mean, nominal.prior_sigma)
        self.theta_f_nominal = tuple(float(v) for v in nominal.theta_f)
        self.solver = solver or AostpSolver(self.config)
        # every online solve starts warm from the nearest verified point of the databases
        # that describe its input (principle 1; aostp_planner.warm_seeds)
        self.warm_seeds = WarmSeeds(self.databases, self.solver) \
            if isinstance(self.solver, AostpSolver) else None
        self._limited: tuple[Any, Any] | None = None
        # wall time [s] a solve at the pick-up may take (inf: none, e.g. lockstep sim time,
        # where the clock waits and the outcome must not depend on the machine's speed)
        self.stage0_solve_budget_s = math.inf if stage0_solve_budget_s is None \
            else float(stage0_solve_budget_s)
        self._deadline: float | None = None      # perf_counter() [s] a stage-0 solve ends at
        # wall times [s] of the solves made when their input arrived (BSM, flight statistics)
        self.early_solve_s: deque[float] = deque(maxlen=EARLY_SOLVES_KEPT)
        self._out_of_time = False
        # the measured stage-1 start of the bag being planned (plan_stage1), None: theta_0R(t_1)
        self._stage1_start: StartState | None = None
        if grids is None:
            from aostp_planner.database.spec import default_grids
            grids = default_grids()
        self.grids = grids
        self._lock = threading.RLock()
        self.bags: dict[str, BagRecord] = {}
        self._finished: dict[str, None] = {}     # tags of finished bags, oldest first
        self.counters = Counters()
        self.flight = FlightDistribution(self.prior.mean, self.prior.sigma, 0, "category_prior")
        self._robust_cache: dict[tuple[float, float], Solution] = {}
        self._det_cache: dict[float, Solution] = {}
        self.stage1_seeds: list[Solution] = []
        self.previous_stage0: Solution | None = None
        # weighed bags: exact (deterministic) or uniform within the scale's resolution
        # (config/planner.yaml bsm_weight; aostp_planner.uniform_route)
        self.weighed_bags = WeighedBags(bsm_weight or load_planner_settings().bsm_weight)
        self.policy = policy_for(scenario, self)
        self.theta_0r = self._reference()
        self._robust_cache[self._key(self.prior.mean, self.prior.sigma)] = self.theta_0r

    # -- set-up -------------------------------------------------------------------------------
    @property
    def database(self) -> Any | None:
        return self.databases.get(self.spec.database)

    @property
    def has_database(self) -> bool:
        return self.database is not None

    @property
    def databases_loaded(self) -> bool:
        """Whether every database of the scenario (the table's ``databases``) is held."""
        return bool(self.spec.databases) and all(d in self.databases
                                                 for d in self.spec.databases)

    @property
    def mode(self) -> str:
        return "database" if self.databases_loaded else "solve"

    def mass(self, mean: float, sigma: float) -> MassModel:
        """The problem's mass model (distribution, alpha) for ``mean``/``sigma`` [kg]."""
        chance = self.config.problem
        return MassModel(float(mean), float(sigma), chance.distribution, chance.alpha_tau)

    @staticmethod
    def _key(mean: float, sigma: float) -> tuple[float, float]:
        return (round(float(mean), 3), round(float(sigma), 3))

    def _reference(self) -> Solution:
        """theta_0R: from a stage-1 database of the scenario when it has it (its stage-1
        points continue that theta_0R), else one solve (about 1 s)."""
        for db_id in self.spec.databases:
            db = self.databases.get(db_id)
            spec = self.grids.get(db_id)
            if db is None or spec is None or spec.stage != 1:
                continue
            try:
                sol = db.reference_solution()
            except Exception:  # noqa: BLE001 - a database without it: solve instead
                sol = None
            if sol is not None and sol.verified:
                return sol
        inp = self.solver.stage0_input(self.prior)
        sol = self.solver.solve(inp)
        if not sol.verified:
            sol = self.solver.solve(inp, multistart=True)
        if not sol.verified:
            raise AostpError("theta_0R (robust 7.5/2.5 kg) did not verify; refusing to plan")
        return sol

    def grid_range(self, scenario: int, name: str) -> tuple[float, float] | None:
        spec = self.grids.get(scenario)
        if spec is None:
            return None
        for axis in spec.axes:
            if axis.name == name:
                return (axis.start, axis.stop)
        return None

    def has_bsm(self, tag: str) -> bool:
        """Whether a BSM (valid or not) for the tag has been recorded."""
        with self._lock:
            bag = self.bags.get(tag)
            return bag is not None and bag.bsm_count > 0

    def has_correction(self, tag: str, stage: int | None = None) -> bool:
        """Whether a vision measurement (usable or not) for the tag has arrived (``stage``:
        one for that stage, 0 before t_0, 1 during the motion; None: any)."""
        with self._lock:
            bag = self.bags.get(tag)
            if bag is None:
                return False
            return bag.correction_applies is not None if stage is None \
                else stage in bag.vision_stages

    def at_pickup(self, tag: str, stamp_s: float) -> None:
        """The bag's AT_PICKUP stamp [s] (ROS time): a BSM stamped before it was known
        early (the mixed flight's information policy)."""
        with self._lock:
            bag = self._bag(tag)
            if bag.pickup_s is None:
                bag.pickup_s = float(stamp_s)

    def owes_flight_statistics(self, tag: str) -> bool:
        """Mixed flight, lockstep: whether an unweighed bag's stage 0 still waits for the
        flight statistics of every weighed BSM received (their ``sample_count``; the
        estimator counts the same BSMs, aostp_estimator.flight_stats)."""
        with self._lock:
            bag = self.bags.get(tag)
            return (self.spec.per_bag and bag is not None and bag.weight_kg is None
                    and self.flight_statistics_count < self.weights_received)

    def record_estimate(self, tag: str, estimate: MassEstimateInput) -> None:
        """Keep a bag's stage-1 mass estimate until its other stage-1 inputs came."""
        with self._lock:
            self._bag(tag).estimate = estimate

    def stage1_owes(self, tag: str) -> str:
        """Mixed flight: what the bag's stage 1 still waits for ("" = nothing): the
        mid-motion vision measurement of every bag, the estimate of a bag whose stage 0
        was planned without its weight (scenario_policies.ESTIMATE_CORRECTS)."""
        with self._lock:
            bag = self.bags.get(tag)
            if bag is None:
                return "stage 0"
            if 1 not in bag.vision_stages:
                return "mid-motion vision measurement"
            if bag.estimate is None and bag.stage0 is not None and \
                    bag.stage0.mass_info in ESTIMATE_CORRECTS:
                return "mass estimate"
            return ""

    def _bag(self, tag: str) -> BagRecord:
        bag = self.bags.get(tag)
        if bag is None:
            bag = self.bags[tag] = BagRecord(tag)
        return bag

    def forget(self, tag: str) -> None:
        """Drop what is kept about a finished bag (its tag is remembered, bounded)."""
        with self._lock:
            self.bags.pop(tag, None)
            if tag not in self._finished:
                self._finished[tag] = None
                while len(self._finished) > FINISHED_TAGS_KEPT:
                    del self._finished[next(iter(self._finished))]

    def finished(self, tag: str) -> bool:
        """Whether the bag was handled and forgotten (:meth:`forget`)."""
        with self._lock:
            return tag in self._finished

    @property
    def bsms_processed(self) -> int:
        """BSMs whose early planning (scenario 1: the bag's solve) is finished."""
        return self._bsms_processed

    def status_summary(self) -> str:
        """The periodic /planner/status line (prose): mode, methods so far, BSMs planned and,
        where the scenario solves when its input arrives (principle 1), those solves' wall
        times."""
        c = self.counters
        methods = ", ".join(f"{k} {v}" for k, v in sorted(c.methods.items()))
        text = (f"{self.mode} mode; methods: {methods or 'none yet'}; "
                f"bsms planned {self.bsms_processed}")
        times = sorted(self.early_solve_s)
        if times:
            text += (f"; early solves {len(times)}, p50 {1e3 * times[len(times) // 2]:.1f} ms, "
                     f"max {1e3 * times[-1]:.1f} ms")
        return text

    def count_no_correction(self) -> None:
        """Count a stage-1 NO_CORRECTION decided outside the service (no input in time)."""
        with self._lock:
            self.counters.fallbacks += 1

    # -- inputs -------------------------------------------------------------------------------
    def on_bsm(self, bsm: BsmInput | Mapping[str, Any]) -> str:
        """Record a BSM; returns a note ("" = usable weight or none needed).

        Where the scenario knows the weight early (``solves_at_bsm``) the bag is solved at once
        (deterministic, cached by tag). :meth:`record_bsm` gives the note typed.
        """
        return self.record_bsm(bsm).text

    def record_bsm(self, bsm: BsmInput | Mapping[str, Any], stamp_s: float | None = None
                   ) -> BsmNote:
        """:meth:`on_bsm` with the typed note (cause, duplicate); a mapping with the message's
        field names is taken as :meth:`BsmInput.from_fields`. ``stamp_s``: the BSM's ROS
        stamp [s] (the mixed flight: early if before the bag's AT_PICKUP)."""
        try:
            return self._on_bsm(bsm if isinstance(bsm, BsmInput) else BsmInput.from_fields(bsm),
                                stamp_s)
        finally:
            self._bsms_processed += 1

    def _on_bsm(self, bsm: BsmInput, stamp_s: float | None = None) -> BsmNote:
        tag = bsm.tag_number
        if not tag:
            return BsmNote("bsm without tag number ignored", Cause.INPUT_REJECTED)
        with self._lock:
            weight = bsm.weight_kg
            heavy = (bsm.valid and bsm.weight_known and finite(weight)
                     and weight > self.limits.max_mass_kg)
            if tag in self._finished:
                return BsmNote(f"duplicate bsm for tag {tag} ignored: the bag was already "
                               "handled", Cause.INPUT_REJECTED, duplicate=True)
            bag = self._bag(tag)
            bag.bsm_count += 1
            if bag.bsm_count == 1 and stamp_s is not None:
                bag.bsm_stamp_s = float(stamp_s)
            if bag.bsm_count > 1:
                # A repeated tag number: the first announcement stands (a later, possibly
                # malformed, message must not erase what is known) - except that a heavy
                # weight in any of them sends the bag to manual handling (conservative).
                if heavy:
                    bag.weight_kg = float(weight)
                    bag.weight_note = (f"duplicate bsm: weight {weight:g} kg above the cell "
                                       f"limit {self.limits.max_mass_kg:g} kg: manual handling")
                    bag.weight_cause = Cause.OVER_LIMIT
                    bag.cached = None
                    return BsmNote(bag.weight_note, Cause.OVER_LIMIT, duplicate=True)
                return BsmNote(f"duplicate bsm for tag {tag} ignored: the first announcement "
                               "stands" + (f" ({bag.weight_note})" if bag.weight_note else ""),
                               bag.weight_cause, duplicate=True)
            bag.category = bsm.category
            if not bsm.valid:
                bag.weight_kg, bag.weight_cause, bag.weight_note = None, Cause.INPUT_REJECTED, (
                    f"bsm rejected ({bsm.reject_reason or 'invalid'})")
            elif not bsm.weight_known:
                bag.weight_kg, bag.weight_cause, bag.weight_note = None, Cause.INPUT_MISSING, \
                    "bsm weight absent"
            elif not finite(weight) or weight <= 0.0:
                bag.weight_kg, bag.weight_cause, bag.weight_note = None, Cause.INPUT_REJECTED, \
                    f"bsm weight {weight!r} kg is not usable"
            elif weight > self.limits.max_mass_kg:
                bag.weight_kg, bag.weight_cause = float(weight), Cause.OVER_LIMIT
                bag.weight_note = (f"bsm weight {weight:g} kg above the cell limit "
                                   f"{self.limits.max_mass_kg:g} kg: manual handling")
            else:
                bag.weight_kg, bag.weight_cause, bag.weight_note = float(weight), Cause.NONE, ""
            if counts_in_flight_statistics(bsm.valid, bsm.weight_known, weight,
                                           cell_constants().flight_weight_max_kg):
                self.weights_received += 1
            # the mixed flight solves a weighed bag at its BSM unless the bag is already at
            # the pick-up (then the BSM came late: the policy looks it up, scenario 2)
            if self.spec.solves_at_bsm and bag.weight_kg is not None and not bag.weight_note \
                    and not (self.spec.per_bag and bag.pickup_s is not None):
                bag.cached = self.weighed(tag, bag.weight_kg, "bsm weight (early)")
                if bag.cached.method == "SOLVE" or bag.cached.fallback:
                    self.early_solve_s.append(bag.cached.latency_s)
            return BsmNote(bag.weight_note, bag.weight_cause)

    def on_flight_stats(self, mean: float, std: float, n: int, source: str = "flight_statistics",
                        distribution: str = "normal") -> str:
        """Update the running flight distribution; returns a note ("" = accepted).

        Where the scenario plans on the flight's distribution (``solves_at_flight_stats``) the
        robust trajectory of a new distribution is solved (and cached) at once.
        ``distribution``: the message's (MassDistribution); one other than the problem's
        (config/problem.yaml ``chance.distribution``, that of database 4) is ignored with a
        note, never planned as if it were the problem's.
        """
        lim = self.limits
        if isinstance(n, int) and not isinstance(n, bool):  # what they count, used or not
            self.flight_statistics_count = max(self.flight_statistics_count, n)
        if distribution != self.config.problem.distribution:
            return (f"flight statistics ignored: a {distribution} flight distribution, the "
                    f"flight policies plan {self.config.problem.distribution} ones")
        if not (finite(mean) and 0.0 < mean <= lim.max_mass_kg):
            return f"flight statistics ignored: mean {mean!r} kg not in (0, {lim.max_mass_kg:g}]"
        if not (finite(std) and 0.0 <= std <= lim.max_flight_sigma_kg):
            return (f"flight statistics ignored: standard deviation {std!r} kg not in "
                    f"[0, {lim.max_flight_sigma_kg:g}]")
        with self._lock:
            self.flight = FlightDistribution(float(mean), float(std), int(n), source)
            if self.spec.solves_at_flight_stats:
                started = time.perf_counter()
                if self.robust(float(mean), float(std))[1] == "SOLVE":
                    self.early_solve_s.append(time.perf_counter() - started)
        return ""

    def on_vision(self, tag: str, theta_f: Any, reachable: bool, applies: int,
                  reason: str = "") -> str:
        """Record a vision correction (joint target [rad]); returns a note ("" = usable)."""
        with self._lock:
            bag = self._bag(tag)
            bag.correction_applies = int(applies)
            try:
                kind = VisionApplies(int(applies))
            except ValueError:
                kind = None
            if kind is not None:
                bag.vision_stages.add(kind.stage)
            target = vec3(theta_f)
            note = ""
            if kind is None:
                note = f"vision measurement with unknown 'applies' {applies!r}"
            elif not kind.corrects:  # measured, the free place did not move
                bag.correction, bag.correction_note = None, ""
                return ""
            elif not reachable:
                note = f"vision correction unreachable ({reason or 'no reason given'})"
            elif target is None:
                note = f"vision correction not 3 finite joint angles: {list(theta_f)!r}"
            else:
                try:
                    validate_target(target, self.config)
                except InputError as exc:
                    note = f"vision correction outside the joint limits: {exc}"
            bag.correction = target if not note else None
            bag.correction_note = note
            return note

    def validate_estimate(self, tag: str, mean: Any, standard_error: Any, valid: bool = True,
                          late: bool = False, estimate_tag: str | None = None) -> str:
        """"" if a mass estimate is usable, else why not."""
        return self.check_estimate(tag, mean, standard_error, valid, late, estimate_tag)[1]

    def check_estimate(self, tag: str, mean: Any, standard_error: Any, valid: bool = True,
                       late: bool = False, estimate_tag: str | None = None
                       ) -> tuple[Cause, str]:
        """(cause, why) of a mass estimate: (NONE, "") if usable; INPUT_LATE for a usable
        estimate stamped after t_0 + t_1, INPUT_REJECTED for one that fails a check
        (:func:`aostp_planner.inputs.check_estimate`)."""
        return check_estimate(tag, mean, standard_error, valid, late, estimate_tag,
                              self.limits, self.t_1)

    # -- the policies' interface (scenario_policies.PlanningContext) --------------------------
    def _online_solver(self) -> Any:
        """self.solver limited to ``limits.solve_time_limit_s`` per IPOPT run (theta_0R is not).

        Online solves (a bag's principle-1 solve, a service request) must not block the
        planner: past the limit the solve counts as failed and the fallback applies.
        """
        if self._limited is None or self._limited[0] is not self.solver:
            s = self.solver
            limited = s.with_time_limit(self.limits.solve_time_limit_s) \
                if isinstance(s, AostpSolver) else s
            self._limited = (s, limited)
        return self._limited[1]

    def _solve(self, inp: PlanningInput, seeds: list[Solution], *,
               limited: bool = True) -> Solution | None:
        """Warm from the nearest verified database point and the given seeds, else cold;
        None if nothing verifies.

        Order (principle 1, section 8.3.6): the active-set Newton step from each of the
        first ``SEEDS_TRIED`` seeds (database points first, nearest first; milliseconds
        each), then IPOPT warm from the first seed, then cold from its x. A seed of the
        other stage (theta_0R for a stage-1 input) is no warm start; with no seed of the
        input's stage the solve starts from that trajectory's remainder
        (:meth:`AostpSolver.solve` ``previous``).
        limited: each IPOPT run stops at ``limits.solve_time_limit_s`` (start-up work such as
        the stage-1 seed of :meth:`warm_up` is not limited). During :meth:`plan_stage0` the
        whole solve also ends at its budget (``stage0_solve_budget_s`` from the pick-up): an
        IPOPT run gets what is left, and past it the solve gives up (None, and the stage-0
        answer's cause becomes NOT_FINISHED), so the bag takes the scenario's fallback in
        time instead of missing its dwell.
        """
        try:
            validate_input(inp, self.config)
        except InputError:
            return None
        if self.warm_seeds:
            seeds = self.warm_seeds.for_input(inp) + list(seeds)
        # A seed of another stage (theta_0R for a stage-1 input) has free coefficients in
        # other coordinates: not a warm start, but the trajectory this stage continues.
        previous = next((s for s in seeds if s.input.start.stage != inp.start.stage), None)
        seeds = [s for s in seeds if s.input.start.stage == inp.start.stage]
        solver = self._online_solver() if limited else self.solver
        deadline = self._deadline if limited else None

        def out_of_time() -> bool:
            if deadline is not None and time.perf_counter() >= deadline:
                self._out_of_time = True
            return self._out_of_time and deadline is not None

        def in_budget(s: Any) -> Any:
            """``s`` for an IPOPT run, limited to what is left of the budget."""
            left = math.inf if deadline is None else deadline - time.perf_counter()
            if isinstance(s, AostpSolver) and left < self.limits.solve_time_limit_s:
                return self.solver.with_time_limit(max(left, 1e-3))
            return s

        if isinstance(solver, AostpSolver):
            for seed in seeds[:SEEDS_TRIED]:
                if out_of_time():
                    return None
                try:
                    sol = solver._newton_from(inp, seed)
                except (AostpError, RuntimeError, ValueError):
                    sol = None
                if sol is not None and sol.verified:
                    return sol
            warm_runs = [{"warm": seed, "newton": False} for seed in seeds[:1]]
        else:  # another solver (a test double): its own warm path from the first two seeds
            warm_runs = [{"warm": seed} for seed in seeds[:2]]
        for kwargs in warm_runs:
            if out_of_time():
                return None
            try:
                sol = in_budget(solver).solve(inp, **kwargs)
            except (AostpError, RuntimeError):
                continue
            if sol.verified:
                return sol
        if out_of_time():
            return None
        try:
            if seeds or previous is None:
                sol = in_budget(solver).solve(inp, x0=seeds[0].x if seeds else None)
            else:  # from the remainder of the stage it continues (AostpSolver.solve)
                sol = in_budget(solver).solve(inp, previous=previous)
        except (AostpError, RuntimeError):
            return None
        if not sol.verified:
            out_of_time()
            return None
        return sol

    def solve(self, inp: PlanningInput, seeds: list[Solution]) -> Solution | None:
        """An online (time-limited) solve, warm from the seeds; None if nothing verifies."""
        return self._solve(inp, seeds)

    def stage0_input(self, mass: MassModel, theta_f=None) -> PlanningInput:
        return self.solver.stage0_input(mass, theta_f=theta_f)

    def stage1_input(self, previous: Solution, mass: MassModel, theta_f=None) -> PlanningInput:
        """The stage-1 input from ``previous`` at t_1; during :meth:`plan_stage1` with a
        measured start, from the bag's measured arm state (8.64)-(8.66)."""
        return self.solver.stage1_input(previous.trajectory, self.t_1, mass, theta_f=theta_f,
                                        start=self._stage1_start)

    def remember_stage1_seed(self, sol: Solution) -> None:
        self.stage1_seeds.append(sol)
        del self.stage1_seeds[:-STAGE1_SEEDS_KEPT]

    def verified_solutions(self) -> list[tuple[str, Solution]]:
        """(kind, solution) of every verified solve held: ``deterministic`` (the known-mass
        cache), ``robust`` (theta_0R and the robust cache), ``stage1_seed``; for
        :mod:`aostp_planner.solved_cache` and ``aostp db merge``."""
        with self._lock:
            held = ([("deterministic", s) for s in self._det_cache.values()]
                    + [("robust", s) for s in self._robust_cache.values()]
                    + [("stage1_seed", s) for s in self.stage1_seeds])
        return [(kind, s) for kind, s in held if s.verified]

    @staticmethod
    def _nearest(cache: dict, key: Any, distance) -> list[Solution]:
        return [cache[k] for k in sorted(cache, key=lambda k: distance(k, key))]

    def reference_outcome(self, tag: str, reason: str, cause: Cause, *,
                          fallback: bool = True) -> PlanOutcome:
        """theta_0R to the nominal target (a fallback, or the scenario's normal answer)."""
        return PlanOutcome.answer(
            tag, 0, "FALLBACK_REFERENCE" if fallback else "CACHED_SOLVE", self.theta_0r,
            mean=self.prior.mean, sigma=self.prior.sigma, knowledge="category prior",
            source="category_prior", theta_f=self.theta_f_nominal, reason=reason,
            fallback=fallback, cause=cause)

    def keep(self, tag: str, reason: str, knowledge: str, cause: Cause, mean: float = math.nan,
             sigma: float = math.nan, *, source: str = "estimate", lookup: bool = False,
             solved: bool = False) -> PlanOutcome:
        """No stage 1: keep stage 0, said as the scenario's fallback (principle 2 or keep)."""
        return PlanOutcome.kept(tag, reason=f"{keep_text(self.spec.fallback)}: {reason}",
                                knowledge=knowledge, cause=cause, mean=mean, sigma=sigma,
                                source=source, lookup=lookup, solved=solved)

    def deterministic(self, tag: str, weight: float, knowledge: str) -> PlanOutcome:
        """The known-mass answer for ``weight`` [kg]: cached, else a warm solve (theta_0R if
        it fails)."""
        started = time.perf_counter()
        key = round(weight, 4)
        sol = self._det_cache.get(key)
        method = "CACHED_SOLVE"
        if sol is None:
            seeds = self._nearest(self._det_cache, key, lambda a, b: abs(a - b))
            sol = self._solve(self.solver.stage0_input(self.mass(weight, 0.0)),
                              seeds + [self.theta_0r])
            method = "SOLVE"
            if sol is None:
                out = self.reference_outcome(
                    tag, f"deterministic solve for {weight:g} kg failed: theta_0R",
                    Cause.NO_VERIFIED_ANSWER)
                out.latency_s = time.perf_counter() - started
                return out
            self._det_cache[key] = sol
        return PlanOutcome.answer(tag, 0, method, sol, mean=weight, sigma=0.0,
                                  knowledge=knowledge, source="bsm",
                                  theta_f=self.theta_f_nominal, solved=method == "SOLVE",
                                  latency_s=time.perf_counter() - started)

    @property
    def weighs_uniform(self) -> bool:
        """Whether a BSM weight is read as uniform within the scale's resolution."""
        return self.weighed_bags.settings.uniform

    def weighed(self, tag: str, weight: float, knowledge: str) -> PlanOutcome:
        """The answer for a bag weighed at ``weight`` [kg]: :meth:`deterministic` (bsm_weight
        model exact), or robust for the uniform interval of the scale (model uniform:
        :meth:`WeighedBags.outcome <aostp_planner.uniform_route.WeighedBags.outcome>`)."""
        if not self.weighs_uniform:
            return self.deterministic(tag, weight, knowledge)
        return self.weighed_bags.outcome(self, tag, weight, knowledge)

    def robust(self, mean: float, sigma: float) -> tuple[Solution | None, str]:
        """(the robust solution for ``mean``/``sigma`` [kg] or None, CACHED_SOLVE or SOLVE)."""
        key = self._key(mean, sigma)
        sol = self._robust_cache.get(key)
        if sol is not None:
            return sol, "CACHED_SOLVE"
        seeds = self._nearest(self._robust_cache, key,
                              lambda a, b: abs(a[0] - b[0]) + abs(a[1] - b[1]))
        sol = self._solve(self.solver.stage0_input(self.mass(mean, sigma)), seeds)
        if sol is not None:
            self._robust_cache[key] = sol
        return sol, "SOLVE"

    def lookup(self, query: LookupQuery, previous: Solution | None = None,
               start: StartState | None = None, db: int | None = None) -> LookupAnswer:
        """The scenario's database (``db``: that database of the held ones) on ``query``.

        start: the stage's start state (default: during :meth:`plan_stage1` the bag's measured
        start, else the database's own, starting at t = 0 s).
        """
        if start is None:
            start = self._stage1_start
        database = self.database if db is None else self.databases.get(db)
        if database is None:
            return LookupAnswer(None, None, False, f"database {db} not loaded")
        try:
            result = database.lookup(query.values(), start=start, previous=previous)
        except Exception as exc:  # noqa: BLE001 - any lookup failure is a defined fallback
            return LookupAnswer(None, None, False, f"lookup failed: {exc}")
        method = LOOKUP_METHODS.get(str(result.method), "SOLVE")
        reason = getattr(result, "reason", "") or ""
        if result.method == "out_of_range":
            return LookupAnswer(method, None, False, f"outside the database range ({reason})")
        if not result.verified:
            return LookupAnswer(method, None, False, reason or f"{result.method}: not verified")
        return LookupAnswer(method, result.solution, True)

    def target_outside_grid(self, target: tuple[float, float, float], db: int | None = None
                            ) -> str:
        """Why ``target`` [rad] lies outside the scenario's (``db``: that) database grid
        ("" = inside)."""
        db = self.spec.database if db is None else db
        for i, v in enumerate(target):
            rng = self.grid_range(db, f"theta_f{i + 1}")
            if rng is not None and not (rng[0] - 1e-9 <= v <= rng[1] + 1e-9):
                return (f"theta_f{i + 1} = {v:.4f} rad outside the database {db} range "
                        f"[{rng[0]:g}, {rng[1]:g}]")
        return ""

    # -- stage 0 and stage 1 ------------------------------------------------------------------
    def plan_stage0(self, tag: str) -> PlanOutcome:
        """The stage-0 answer for the bag at pick-up (verified, or manual handling)."""
        with self._lock:
            started = time.perf_counter()
            bag = self._bag(tag)
            if bag.weight_kg is not None and bag.weight_kg > self.limits.max_mass_kg:
                out = PlanOutcome.manual(tag, bag.weight_kg, bag.weight_note,
                                         time.perf_counter() - started)
            else:
                self._deadline, self._out_of_time = started + self.stage0_solve_budget_s, False
                try:
                    out = self.policy.stage0(bag)
                finally:
                    self._deadline = None
                if self._out_of_time and out.cause == Cause.NO_VERIFIED_ANSWER:
                    out.cause = Cause.NOT_FINISHED
                    out.reason = (f"{out.reason} (online solve not finished within its "
                                  f"{self.stage0_solve_budget_s:g} s budget)")
                out.latency_s = time.perf_counter() - started
            if out.solution is not None and not out.solution.verified and \
                    out.method != "FALLBACK_REFERENCE":
                out = self.reference_outcome(tag, f"{out.method} answer did not verify: theta_0R",
                                             Cause.NO_VERIFIED_ANSWER)
                out.latency_s = time.perf_counter() - started
            out = self._pure_time(out)
            out.latency_s = time.perf_counter() - started
            self._fill_information(out, None)
            bag.stage0 = out
            if out.publishes:
                self.previous_stage0 = out.solution
            return self.counters.record(out)

    def plan_stage1(self, tag: str, estimate: MassEstimateInput | None = None,
                    start: StartState | None = None, start_note: str = "",
                    start_solve: bool = False) -> PlanOutcome | None:
        """The stage-1 answer at t_1; None where the scenario has no stage-1 trigger.

        estimate: the mass estimate (a scenario triggered by it; None: none came); a vision
        correction is the one recorded by :meth:`on_vision`. A returned outcome without
        solution means "no stage 1, keep stage 0" with the reason.
        start: the measured arm state at t_1 with s_1, beta_1 of the stage-0 reference
        (:func:`aostp_planner.measured_state.stage1_start`), kept on the bag's record and used
        by every stage-1 input and lookup of this call; None: theta_0R(t_1), with
        ``start_note`` saying why (prose, appended to the reason). An answer that does not
        start at the start within the tolerances of ``measured_state.yaml`` is refused (keep
        stage 0, NO_VERIFIED_ANSWER). Where nothing verifies at the measured start but an
        answer from theta_0R(t_1) does, that answer is used; with ``start_solve`` (lockstep
        sim time, where the clock waits) it is first moved to the measured start by a Newton
        step or, failing that, an online solve (30 ms to 0.6 s measured; in real time that
        would miss t_1, the planner has t_1 - the joint-state sample, 20 ms), see
        :meth:`_stage1_from_reference_start`.
        """
        if not self.spec.has_stage1:
            return None
        with self._lock:
            started = time.perf_counter()
            bag = self._bag(tag)
            stage0 = bag.stage0
            if stage0 is None or stage0.solution is None:
                out = self.keep(tag, "no stage-0 reference for this tag", "no stage 0",
                                Cause.NO_VERIFIED_ANSWER)
                out.latency_s = time.perf_counter() - started
                return self.counters.record(out)
            pure_stage1 = (self.time_mode == PURE_TIME
                           and self.spec.stage1_trigger is Stage1Trigger.MASS_ESTIMATE)
            if pure_stage1:       # from the stage-0 reference's own state at t_1
                start, start_note = None, "pure time"
            bag.stage1_start, self._stage1_start = start, start
            try:
                out = (self._pure_time_stage1(bag, stage0.solution,
                                              estimate or MassEstimateInput())
                       if pure_stage1 else
                       self.policy.stage1(bag, stage0.solution, estimate or MassEstimateInput()))
            finally:
                self._stage1_start = None
            if start is not None and out.solution is None and \
                    out.cause == Cause.NO_VERIFIED_ANSWER:
                out, start, start_note = self._stage1_from_reference_start(
                    bag, stage0.solution, estimate or MassEstimateInput(), start, out,
                    start_solve)
                bag.stage1_start = start
            out.latency_s = time.perf_counter() - started
            if out.solution is not None and not out.verified:
                out = self.keep(tag, f"{out.method} answer did not verify", out.knowledge,
                                Cause.NO_VERIFIED_ANSWER, out.mass_mean, out.mass_sigma)
                out.latency_s = time.perf_counter() - started
            out = self._stage1_continuity(out, stage0.solution, start, start_note)
            out = self._pure_time(out)
            out.latency_s = time.perf_counter() - started
            self._fill_information(out, stage0)
            bag.stage1 = out
            return self.counters.record(out)

    def _stage1_from_reference_start(self, bag: BagRecord, stage0: Solution,
                                     estimate: MassEstimateInput, start: StartState,
                                     failed: PlanOutcome, solve: bool = False
                                     ) -> tuple[PlanOutcome, StartState | None, str]:
        """No verified answer from the measured ``start``: the scenario's answer from
        theta_0R(t_1) (a database point's free coefficients fit the start they were computed
        for; moved to another start the limits they touch at s_1 may break), then one
        active-set Newton step from it to the measured start (tens of ms; section 8.3.6,
        principle 1) and, if that fails, the online solve warm from it (:meth:`_solve`:
        Newton from the nearest database points, then IPOPT, time-limited); both only with
        ``solve``. Returns
        (outcome, the start it has, the note): the answer from ``start`` (SOLVE, ``lookup``
        kept), else the theta_0R(t_1) answer, else ``failed``."""
        ref = self.policy.stage1(bag, stage0, estimate)
        if ref.solution is None or not ref.verified:
            return failed, start, ""
        sol = None
        if solve and isinstance(self.solver, AostpSolver):
            try:
                sol = self.solver._newton_from(replace(ref.solution.input, start=start),
                                               ref.solution)
            except (AostpError, RuntimeError, ValueError):
                sol = None
        how = "Newton"
        if (sol is None or not sol.verified) and solve:
            sol, how = self._solve(replace(ref.solution.input, start=start), [ref.solution]), \
                "solved"
        if sol is not None and sol.verified:
            note = f"{ref.method} from theta_0R(t_1), {how} to the measured state"
            return replace(ref, method="SOLVE", solution=sol, solved=True,
                           reason=f"{ref.reason}; {note}" if ref.reason else note), start, ""
        return ref, None, (f"the measured start gave no verified answer "
                           f"({failed.reason})" + ("; Newton and a solve from theta_0R(t_1) did "
                                                   "not verify" if solve else ""))

    def _stage1_continuity(self, out: PlanOutcome, stage0: Solution,
                           start: StartState | None, start_note: str) -> PlanOutcome:
        """``out`` if its trajectory continues the arm (``start``) or theta_0R(t_1) at t_1 within
        the tolerances of ``measured_state.yaml`` (theta(s_1) = theta_1, theta'(s_1)
        sqrt(beta_1) = thetadot_1, (8.64)-(8.66)), the reason saying where stage 1 starts;
        else keep stage 0 (NO_VERIFIED_ANSWER)."""
        from aostp_planner.measured_state import continuity_gap, reference_start, settings

        if out.solution is None:
            return out
        intended = start if start is not None else reference_start(stage0.trajectory, self.t_1)
        gap, gap_v = continuity_gap(out.solution.trajectory, intended)
        cfg = settings()
        where = ("the measured arm state" if start is not None
                 else "theta_0R(t_1)" + (f" ({start_note})" if start_note else ""))
        if gap > cfg.tolerance_rad or gap_v > cfg.tolerance_rad_s:
            return self.keep(out.tag, f"{out.method} answer starts {gap:.4f} rad / {gap_v:.4f} "
                             f"rad/s away from {where} at t_1", out.knowledge,
                             Cause.NO_VERIFIED_ANSWER, out.mass_mean, out.mass_sigma)
        if start is not None or start_note:
            note = f"stage 1 from {where}"
            out.reason = f"{out.reason}; {note}" if out.reason else note
        return out

    def _pure_time(self, out: PlanOutcome) -> PlanOutcome:
        """In pure_time mode, ``out`` with its verified solution retimed time-optimally along
        its path for its chance interval (:func:`aostp_planner.time_optimal.retime`: same
        start state, path and end, verified on the check grid), the reason saying so; the
        database, lookup and solve that chose the path are those of the energy-weighted mode.
        Retimings are memoised per solution object (theta_0R is retimed once). If the
        retiming fails, ``out`` unchanged with the reason saying why (it is verified).
        Otherwise (energy_weighted, no solution, not verified) ``out`` unchanged."""
        sol = out.solution
        if self.time_mode != PURE_TIME or sol is None or not out.verified:
            return out
        memo = self._retimed.get(id(sol))
        if memo is None or memo[0] is not sol:
            lo, hi = sol.input.mass.interval
            try:
                traj = retime(sol.trajectory, self.config, (max(lo, 0.0), hi),
                              cell_torque_limits(self.config))
            except (RetimeError, ValueError) as exc:
                note = f"pure-time retiming failed ({exc}): the energy-weighted answer"
                out.reason = f"{out.reason}; {note}" if out.reason else note
                return out
            check = traj.verify((max(lo, 0.0), hi))
            retimed = replace(sol, trajectory=traj, verification=check,
                              duration=traj.duration, objective=traj.duration,
                              energy=expected_energy(traj, self.config, sol.input.mass.mean,
                                                     sol.input.mass.sigma),
                              status=f"{sol.status} (retimed: pure time)")
            memo = (sol, retimed)
            self._retimed[id(sol)] = memo
            if len(self._retimed) > RETIMED_KEPT:
                del self._retimed[next(iter(self._retimed))]
        if memo[0] is memo[1]:      # retimed where it was made (_pure_time_stage1)
            return out
        note = (f"pure time: retimed along its path, {memo[0].duration:.4f} s -> "
                f"{memo[1].duration:.4f} s")
        return replace(out, solution=memo[1],
                       reason=f"{out.reason}; {note}" if out.reason else note)

    def _pure_time_stage1(self, bag: BagRecord, stage0: Solution,
                          estimate: MassEstimateInput) -> PlanOutcome:
        """Stage 1 of an estimate-triggered scenario in pure_time mode: the rest of the bag's
        (retimed) stage-0 path from its own state at t_1 (:func:`~aostp_planner.time_optimal.
        remainder`), retimed time-optimally for the estimate's chance interval
        (:func:`~aostp_planner.time_optimal.retime`, the planner's torque share), verified.
        No database or NLP: the path stays theta_0R's, the time law is corrected for the
        estimated mass. The estimate is checked as in the energy-weighted mode; a refused
        estimate or a failed retiming keeps stage 0 (principle 2)."""
        tag, knowledge = bag.tag, "estimate at t_1"
        started = time.perf_counter()
        mean, se = estimate.mean_kg, estimate.standard_error_kg
        cause, why = self.check_estimate(tag, mean, se, bool(estimate.valid),
                                         bool(estimate.late), estimate.tag_number)
        if why:
            return self.keep(tag, why, knowledge, cause,
                             float(mean) if finite(mean) else math.nan,
                             float(se) if finite(se) else math.nan)
        sigma = max(float(se), self.limits.min_standard_error_kg)
        mass = self.mass(float(mean), sigma)
        lo, hi = mass.interval
        interval = (max(lo, 0.0), hi)
        try:
            rest = remainder(stage0.trajectory, self.t_1, self.config)
            traj = retime(rest, self.config, interval, cell_torque_limits(self.config))
        except (RetimeError, ValueError) as exc:
            return self.keep(tag, f"pure-time stage 1 failed: {exc}", knowledge,
                             Cause.NO_VERIFIED_ANSWER, float(mean), sigma, solved=True)
        check = traj.verify(interval)
        th, qd, _ = traj.kinematic_state(self.t_1)
        start = StartState(theta=tuple(float(v) for v in th[:, 0]),
                           thetadot=tuple(float(v) for v in qd[:, 0]), s=traj.s_start,
                           beta=float(traj.gamma_beta[0]), t=self.t_1, stage=1)
        empty = np.zeros(0)
        sol = Solution(input=PlanningInput(start, stage0.input.theta_f, mass),
                       status="pure time: the stage-0 path retimed from t_1", success=True,
                       iterations=0, solve_time_s=time.perf_counter() - started, x=empty,
                       lam_g=empty, lam_x=empty, objective=traj.duration,
                       duration=traj.duration,
                       energy=expected_energy(traj, self.config, mass.mean, mass.sigma),
                       trajectory=traj, verification=check)
        self._retimed[id(sol)] = (sol, sol)
        return PlanOutcome.answer(
            tag, 1, "SOLVE", sol, mean=float(mean), sigma=sigma, knowledge=knowledge,
            source="estimate", theta_f=tuple(float(v) for v in stage0.input.theta_f),
            solved=True, reason=f"pure time: the stage-0 path retimed from t_1 for the "
            f"estimate, {rest.duration:.4f} s -> {traj.duration:.4f} s")

    def _fill_information(self, out: PlanOutcome, stage0: PlanOutcome | None) -> None:
        """The typed information of an outcome whose policy left it to the scenario: a kept
        stage 1 knows what its stage 0 knew; otherwise from its source
        (:func:`aostp_planner.outcomes.information_defaults`)."""
        if out.solution is None and stage0 is not None:
            out.mass_info = out.mass_info or stage0.mass_info
            out.target_info = out.target_info or stage0.target_info
            return
        mass, target = information_defaults(
            out.source, out.stage, self.spec.solves_at_bsm,
            self.spec.mass_knowledge is MassKnowledge.RUNNING_FLIGHT_STATISTICS)
        out.mass_info = out.mass_info if out.mass_info is not None else mass
        out.target_info = out.target_info if out.target_info is not None else target

    def warm_up(self) -> None:
        """Pre-compute a stage-1 seed (stage-1 scenarios without a database), seconds; in
        pure_time mode theta_0R's retiming."""
        if self.time_mode == PURE_TIME:
            with self._lock:
                self._pure_time(self.reference_outcome("", "", Cause.NONE, fallback=False))
        if self.spec.has_stage1 and self.database is None and not self.stage1_seeds:
            with self._lock:
                inp = self.stage1_input(self.theta_0r, self.policy.stage1_seed_mass())
                sol = self._solve(inp, [self.theta_0r], limited=False)
                if sol is not None:
                    self.stage1_seeds.append(sol)

    # -- the PlanTrajectory service -----------------------------------------------------------
    def plan_request(self, *, scenario: int, stage: int, mass_mean_kg: float,
                     mass_stddev_kg: float, distribution: int, target_joint_angles: Any,
                     start_time_s: float, start_state_theta: Any, start_state_thetadot: Any,
                     start_path_parameter: float, start_beta: float) -> PlanOutcome:
        """Answer one PlanTrajectory request (fields as in the .srv).

        Every field is checked first; a malformed request gives an outcome without solution
        whose ``reason`` says which field is wrong (the node answers success=false). A stage-0
        request that the held stage-0 database describes (:meth:`_request_query`) is answered
        by its verified lookup (method ORDER0/ORDER1/NEIGHBOUR/..., ``lookup`` set); any other
        request, or a lookup without a verified answer (``fallback`` set, ``reason`` says
        why), is solved online (SOLVE, about 1 s). Either way the trajectory starts at
        ``start_time_s`` [s].
        """
        return self.answer_request(PlanRequest(
            scenario, stage, mass_mean_kg, mass_stddev_kg, distribution, target_joint_angles,
            start_time_s, start_state_theta, start_state_thetadot, start_path_parameter,
            start_beta))

    def answer_request(self, req: PlanRequest) -> PlanOutcome:
        """:meth:`plan_request` of a typed request."""
        started = time.perf_counter()

        def refuse(reason: str, cause: Cause = Cause.INPUT_REJECTED) -> PlanOutcome:
            return PlanOutcome.refused(req.stage_number, reason, cause,
                                       time.perf_counter() - started)

        checked = check_request(req, self.config, self.limits)
        if isinstance(checked, str):
            return refuse(checked)
        inp = self._request_input(checked)
        try:
            validate_input(inp, self.config)
        except InputError as exc:
            return refuse(str(exc))
        mass = checked.mass
        note, looked_up = "", False
        if checked.stage == 0 and self.database is not None:
            query = self._request_query(mass, checked.target, checked.theta0)
            if isinstance(query, str):
                note = query
            else:
                # the database's start state, moved to the request's start time t_j [s]
                start = replace(self.database.start_state(), t=checked.start_time_s)
                with self._lock:
                    ans = self.lookup(query, None, start)
                sol = ans.solution
                if ans.usable and sol.verified and sol.input.mass.distribution != \
                        mass.distribution and mass.sigma > 0.0:
                    # a uniform at its equal-interval normal: verified on its own interval
                    sol = as_uniform(self.solver, sol, mass)
                    ans = ans if sol is not None else replace(
                        ans, error="the answer does not verify on the uniform's interval")
                if ans.usable and sol is not None and sol.verified:
                    if sol.input.mass != mass and mass.sigma == 0.0:
                        # deterministic: the distribution does not enter; report the request's
                        sol = replace(sol, input=replace(sol.input, mass=mass))
                    out = PlanOutcome.answer(
                        "", 0, ans.method, sol, mean=mass.mean, sigma=mass.sigma,
                        knowledge="service request", source="database",
                        theta_f=tuple(sol.input.theta_f), lookup=True,
                        solved=ans.method == "SOLVE", latency_s=time.perf_counter() - started)
                    with self._lock:
                        return self.counters.record(out)
                note = (f"database {self.spec.database}: {ans.error or 'no verified answer'}; "
                        "solved online")
                looked_up = True
        with self._lock:
            seeds = list(self.stage1_seeds[-1:]) if checked.stage == 1 else []
            seeds.append(self.theta_0r)
            sol = self._solve(inp, seeds)
        if sol is None:
            return refuse("no verified solution for this request (solver failed)"
                          + (f"; {note}" if note else ""), Cause.NO_VERIFIED_ANSWER)
        out = PlanOutcome.answer("", checked.stage, "SOLVE", sol, mean=mass.mean,
                                 sigma=mass.sigma, knowledge="service request", source="service",
                                 theta_f=tuple(inp.theta_f), reason=note, lookup=looked_up,
                                 solved=True, fallback=looked_up,
                                 cause=Cause.NO_VERIFIED_ANSWER if looked_up else Cause.NONE,
                                 latency_s=time.perf_counter() - started)
        with self._lock:
            return self.counters.record(out)

    def _request_input(self, req: CheckedRequest) -> PlanningInput:
        """The planning input of a checked request, starting at its start time t_j [s]."""
        if req.stage == 0:
            inp = self.solver.stage0_input(req.mass, theta_f=req.target, theta_0=req.theta0)
            return PlanningInput(StartState(inp.start.theta, inp.start.thetadot, 0.0,
                                            inp.start.beta, req.start_time_s, 0),
                                 inp.theta_f, req.mass)
        return PlanningInput(StartState(req.theta, req.thetadot, req.start_path_parameter,
                                        req.start_beta, req.start_time_s, 1),
                             req.target or self.theta_f_nominal, req.mass)

    def _request_query(self, mass: MassModel, target: tuple[float, float, float] | None,
                       theta0: tuple[float, float, float] | None) -> LookupQuery | str:
        """The database query of a stage-0 service request, or why the held database does
        not describe it (:func:`aostp_planner.request_checks.database_query`)."""
        return database_query(self.database, f"database {self.spec.database}", mass, target,
                              theta0, self.theta_f_nominal, self.config.problem.distribution)
