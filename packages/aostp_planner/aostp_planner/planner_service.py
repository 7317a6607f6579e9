"""What the planner knows per scenario and which method answers (no ROS imports).

:class:`PlannerService` is the planner node's brain: it holds the scenario mode, the solver,
the optional trajectory database, the caches (by tag, by flight distribution) and the robust
reference trajectory theta_0R, and turns what is known about a bag into a verified trajectory
or into a defined fallback with a reason. The ROS node (``planner_node``) only converts
messages and calls it.

Scenarios (dissertation section 8.1, the database issue's section 3 principles):

===  ============================  =====================================================
 #   what is known                 answer
===  ============================  =====================================================
 1   BSM weight, early             solve when the BSM arrives (deterministic), cached by tag
 2   BSM weight, at pick-up        lookup in DB 2 (no DB: warm solve from the nearest
                                   cached deterministic solution; principle 1 = solve)
 3   flight distribution           one robust solve per distribution (/cell/flight_stats,
                                   else the category prior 7.5/2.5 kg), cached
 4   running flight statistics     lookup in DB 4 (fallback principle 3: keep the previous
                                   trajectory; no DB: warm solve)
 5   estimate at t_1               theta_0R at pick-up, stage-1 lookup in DB 5 at t_1
                                   (fallback principle 2: keep theta_0R; no DB: warm solve)
 6   vision correction at t_1      theta_0R at pick-up, stage-1 lookup in DB 6
                                   (inside singularities: approximate anyway)
 7   vision correction before t_0  stage-0 lookup in DB 7 (no correction: theta_0R)
===  ============================  =====================================================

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

The PlanTrajectory service (:meth:`PlannerService.plan_request`) validates every field, then
answers a stage-0 request that the held database describes by its verified lookup: DB 2 a
known mass (mass_stddev_kg 0) to the nominal target from the nominal start, DB 4 a normal
distribution to the nominal target, DB 7 the fixed 7.5/2.5 kg distribution to a target
(empty: the nominal one) - as read from the database's spec (stage, axes, fixed values).
Everything else (stage 1, other distributions or targets, a lookup outside the range or
without a verified answer) is solved online (SOLVE, about 1 s); a failed solve is refused.
"""

from __future__ import annotations

import math
import threading
import time
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from aostp_common.verdicts import Cause
from aostp_planner.config import AostpConfig, default_config
from aostp_planner.errors import AostpError, InputError
from aostp_planner.problem import MassModel, PlanningInput, StartState
from aostp_planner.solve import AostpSolver, Solution, validate_input, validate_target
from aostp_planner.trajectory import Trajectory

#: Method names, as the SplineTrajectory constants.
METHODS = ("ORDER0", "ORDER1", "SOLVE", "FALLBACK_KEEP_PREVIOUS", "FALLBACK_REFERENCE",
           "NEIGHBOUR", "APPROXIMATE_IN_SINGULARITY", "CACHED_SOLVE")
#: Database LookupResult.method -> SplineTrajectory method name.
LOOKUP_METHODS = {
    "order0": "ORDER0", "order1": "ORDER1", "neighbour": "NEIGHBOUR", "solve": "SOLVE",
    "keep_previous": "FALLBACK_KEEP_PREVIOUS", "reference": "FALLBACK_REFERENCE",
    "approximate_in_singularity": "APPROXIMATE_IN_SINGULARITY",
    "out_of_range": "FALLBACK_REFERENCE",
}
SCENARIOS = (1, 2, 3, 4, 5, 6, 7)
DB_SCENARIOS = (2, 4, 5, 6, 7)
PRINCIPLE_2 = "keeping theta_0R (principle 2)"
FINISHED_TAGS_KEPT = 10000
"""How many finished tags the planner remembers (to ignore their late duplicate BSMs)."""
#: Verdicts of a /planner/status message about one tag (see :func:`status_text`): prose for
#: people; the typed decision is ``PlannerVerdict`` (docs/lockstep.md).
VERDICT_REFERENCE = "reference"
VERDICT_NO_CORRECTION = "no correction"
VERDICT_MANUAL = "manual handling"
_SAME_RAD = 1e-9  # rad: a request angle this close to a database's value is that value
_SAME_KG = 1e-9   # kg: the same for fixed masses


def status_text(tag: str, verdict: str, detail: str) -> str:
    """PlannerStatus.message about one tag: ``"<verdict> for tag <tag>: <detail>"``.

    verdict: "reference" (a reference was published), "no correction" (no stage 1 is coming:
    the controller keeps stage 0) or "manual handling" (no reference is coming for this bag).
    Prose for people and logs only: components act on the typed ``PlannerVerdict``.
    """
    return f"{verdict} for tag {tag}: {detail}"


@dataclass(frozen=True)
class ServiceLimits:
    """Input acceptance limits [kg]; outside them an input is refused with a reason."""

    max_mass_kg: float = 15.0            # the cell's payload limit (heavier: manual handling)
    max_flight_sigma_kg: float = 5.0     # flight statistics / robust planning
    max_standard_error_kg: float = 0.5   # a mass estimate with a larger standard error is useless
    min_standard_error_kg: float = 0.02  # estimates are planned with at least this sigma
    solve_time_limit_s: float = 10.0     # wall-time limit of each online IPOPT run [s]


@dataclass
class PlanOutcome:
    """One answer of the planner for one bag and stage.

    ``solution`` is None for fallbacks that publish nothing new (stage 1 keeps stage 0) and for
    manual handling; otherwise it is verified (``Solution.verified``) or comes from a verified
    database lookup. ``latency_s`` is the wall time of the decision (lookup/solve incl.
    verification). ``cause`` (keyword, required) says, typed, why the answer is not the
    scenario's normal one (``Cause.NONE`` for a normal answer); it becomes
    ``PlannerVerdict.cause``, while ``reason`` is the prose for people.
    """

    tag: str
    stage: int
    method: str
    solution: Solution | None
    mass_mean: float
    mass_sigma: float
    knowledge: str
    source: str
    latency_s: float
    verified: bool
    reason: str = ""
    lookup: bool = False
    solved: bool = False
    fallback: bool = False
    manual_handling: bool = False
    theta_f: tuple[float, float, float] | None = None
    cause: Cause = field(kw_only=True)

    @property
    def trajectory(self) -> Trajectory | None:
        return self.solution.trajectory if self.solution is not None else None

    @property
    def publishes(self) -> bool:
        """True if this outcome carries a (verified) reference to publish."""
        return self.solution is not None and self.verified and not self.manual_handling


@dataclass
class BagRecord:
    """What the planner knows about one bag (by tag)."""

    tag: str
    weight_kg: float | None = None   # usable BSM weight, kg
    weight_note: str = ""            # why the weight is not usable
    weight_cause: Cause = Cause.INPUT_MISSING  # typed: NONE for a usable weight
    category: int = 0
    cached: PlanOutcome | None = None          # scenario 1: solved at BSM arrival
    correction: tuple[float, float, float] | None = None  # usable vision target, rad
    correction_applies: int | None = None      # 0 before start, 1 mid motion
    correction_note: str = ""
    stage0: PlanOutcome | None = None
    stage1: PlanOutcome | None = None
    bsm_count: int = 0                         # BSMs seen for this tag (> 1: duplicates)


@dataclass(frozen=True)
class BsmNote:
    """What :meth:`PlannerService.record_bsm` made of one BSM: ``text`` ("" = usable weight or
    none needed), typed ``cause`` (why the weight is not used; NONE: usable) and whether the
    message repeated a known tag (``duplicate``)."""

    text: str
    cause: Cause = Cause.NONE
    duplicate: bool = False


def _correction_cause(bag: BagRecord) -> Cause:
    """Why a bag has no usable correction of the kind asked: rejected, or none came."""
    return Cause.INPUT_REJECTED if bag.correction_note else Cause.INPUT_MISSING


@dataclass
class Counters:
    lookups: int = 0
    solves: int = 0
    fallbacks: int = 0
    latencies: list[float] = field(default_factory=list)
    methods: dict[str, int] = field(default_factory=dict)
    last_method: str = ""

    def percentile(self, q: float) -> float:
        return float(np.percentile(self.latencies, q)) if self.latencies else 0.0


def _finite(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _vec3(values: Any) -> tuple[float, float, float] | None:
    try:
        out = tuple(float(v) for v in values)
    except (TypeError, ValueError):
        return None
    if len(out) != 3 or not all(math.isfinite(v) for v in out):
        return None
    return out  # type: ignore[return-value]


class PlannerService:
    """Scenario logic, caches and fallbacks of the planner (thread-safe, no ROS).

    ``databases`` maps scenario -> loaded ``TrajectoryDatabase`` (or is empty: solve-only
    mode). ``t_1`` [s] is the stage-1 correction time on the motion clock (t_0 = 0).
    """

    def __init__(self, config: AostpConfig | None, scenario: int,
                 databases: dict[int, Any] | None = None, *, t_1: float | None = None,
                 limits: ServiceLimits | None = None, solver: AostpSolver | None = None,
                 grids: dict[int, Any] | None = None) -> None:
        if scenario not in SCENARIOS:
            raise InputError(f"scenario must be one of 1..7, got {scenario!r}")
        self._bsms_processed = 0
        self.config = config or default_config()
        self.scenario = scenario
        self.databases = dict(databases or {})
        self.limits = limits or ServiceLimits()
        nominal = self.config.problem.nominal
        self.t_1 = float(t_1 if t_1 is not None else nominal.t_1)
        self.prior = self._mass(nominal.prior_mean, nominal.prior_sigma)
        self.theta_f_nominal = tuple(float(v) for v in nominal.theta_f)
        self.solver = solver or AostpSolver(self.config)
        self._limited: tuple[Any, Any] | None = None
        if grids is None:
            from aostp_planner.database.spec import default_grids
            grids = default_grids()
        self.grids = grids
        self._lock = threading.RLock()
        self.bags: dict[str, BagRecord] = {}
        self._finished: dict[str, None] = {}     # tags of finished bags, oldest first
        self.counters = Counters()
        self.flight: tuple[float, float, int, str] = (self.prior.mean, self.prior.sigma, 0,
                                                      "category_prior")
        self._robust_cache: dict[tuple[float, float], Solution] = {}
        self._det_cache: dict[float, Solution] = {}
        self._stage1_seeds: list[Solution] = []
        self._previous_stage0: Solution | None = None
        self.theta_0r = self._reference()
        self._robust_cache[self._key(self.prior.mean, self.prior.sigma)] = self.theta_0r

    # -- set-up -------------------------------------------------------------------------------
    @property
    def database(self) -> Any | None:
        return self.databases.get(self.scenario)

    @property
    def mode(self) -> str:
        return "database" if self.database is not None else "solve"

    def _mass(self, mean: float, sigma: float) -> MassModel:
        chance = self.config.problem
        return MassModel(float(mean), float(sigma), chance.distribution, chance.alpha_tau)

    @staticmethod
    def _key(mean: float, sigma: float) -> tuple[float, float]:
        return (round(float(mean), 3), round(float(sigma), 3))

    def _reference(self) -> Solution:
        """theta_0R: from the stage-1 database when it has it, else one solve (about 1 s)."""
        db = self.database
        if db is not None and self.scenario in (5, 6):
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

    def has_correction(self, tag: str) -> bool:
        """Whether a vision correction (usable or not) for the tag has arrived."""
        with self._lock:
            bag = self.bags.get(tag)
            return bag is not None and bag.correction_applies is not None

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

    # -- inputs -------------------------------------------------------------------------------
    def on_bsm(self, fields: dict[str, Any]) -> str:
        """Record a BSM (tag_number, valid, weight_known, weight_kg, category, reject_reason).

        Scenario 1 solves at once (deterministic, cached by tag). Returns a note ("" = usable
        weight or none needed); :meth:`record_bsm` gives it typed.
        """
        return self.record_bsm(fields).text

    def record_bsm(self, fields: dict[str, Any]) -> BsmNote:
        """:meth:`on_bsm` with the typed note (cause, duplicate)."""
        try:
            return self._on_bsm(fields)
        finally:
            self._bsms_processed += 1

    def _on_bsm(self, fields: dict[str, Any]) -> BsmNote:
        tag = str(fields.get("tag_number", ""))
        if not tag:
            return BsmNote("bsm without tag number ignored", Cause.INPUT_REJECTED)
        with self._lock:
            weight = fields.get("weight_kg")
            heavy = (bool(fields.get("valid", True)) and bool(fields.get("weight_known"))
                     and _finite(weight) and weight > self.limits.max_mass_kg)
            if tag in self._finished:
                return BsmNote(f"duplicate bsm for tag {tag} ignored: the bag was already "
                               "handled", Cause.INPUT_REJECTED, duplicate=True)
            bag = self._bag(tag)
            bag.bsm_count += 1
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
            bag.category = int(fields.get("category", 0) or 0)
            if not fields.get("valid", True):
                bag.weight_kg, bag.weight_cause, bag.weight_note = None, Cause.INPUT_REJECTED, (
                    f"bsm rejected ({fields.get('reject_reason') or 'invalid'})")
            elif not fields.get("weight_known", False):
                bag.weight_kg, bag.weight_cause, bag.weight_note = None, Cause.INPUT_MISSING, \
                    "bsm weight absent"
            elif not _finite(weight) or weight <= 0.0:
                bag.weight_kg, bag.weight_cause, bag.weight_note = None, Cause.INPUT_REJECTED, \
                    f"bsm weight {weight!r} kg is not usable"
            elif weight > self.limits.max_mass_kg:
                bag.weight_kg, bag.weight_cause = float(weight), Cause.OVER_LIMIT
                bag.weight_note = (f"bsm weight {weight:g} kg above the cell limit "
                                   f"{self.limits.max_mass_kg:g} kg: manual handling")
            else:
                bag.weight_kg, bag.weight_cause, bag.weight_note = float(weight), Cause.NONE, ""
            if self.scenario == 1 and bag.weight_kg is not None and not bag.weight_note:
                bag.cached = self._deterministic(tag, bag.weight_kg, "bsm weight (early)")
            return BsmNote(bag.weight_note, bag.weight_cause)

    def on_flight_stats(self, mean: float, std: float, n: int, source: str = "flight_statistics"
                        ) -> str:
        """Update the running flight distribution; returns a note ("" = accepted).

        Scenario 3 solves (and caches) the robust trajectory of a new distribution at once.
        """
        lim = self.limits
        if not (_finite(mean) and 0.0 < mean <= lim.max_mass_kg):
            return f"flight statistics ignored: mean {mean!r} kg not in (0, {lim.max_mass_kg:g}]"
        if not (_finite(std) and 0.0 <= std <= lim.max_flight_sigma_kg):
            return (f"flight statistics ignored: standard deviation {std!r} kg not in "
                    f"[0, {lim.max_flight_sigma_kg:g}]")
        with self._lock:
            self.flight = (float(mean), float(std), int(n), source)
            if self.scenario == 3:
                self._robust(float(mean), float(std))
        return ""

    def on_vision(self, tag: str, theta_f: Any, reachable: bool, applies: int,
                  reason: str = "") -> str:
        """Record a vision correction (joint target [rad]); returns a note ("" = usable)."""
        with self._lock:
            bag = self._bag(tag)
            bag.correction_applies = int(applies)
            target = _vec3(theta_f)
            note = ""
            if not reachable:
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

    # -- helpers ------------------------------------------------------------------------------
    def _record(self, out: PlanOutcome) -> PlanOutcome:
        c = self.counters
        c.lookups += int(out.lookup)
        c.solves += int(out.solved)
        c.fallbacks += int(out.fallback)
        c.latencies.append(out.latency_s)
        if len(c.latencies) > 100000:
            del c.latencies[: len(c.latencies) - 100000]
        c.methods[out.method] = c.methods.get(out.method, 0) + 1
        c.last_method = out.method
        return out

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
        """Warm from the first seed that verifies, else cold; None if nothing verifies.

        limited: each IPOPT run stops at ``limits.solve_time_limit_s`` (start-up work such as
        the stage-1 seed of :meth:`warm_up` is not limited).
        """
        try:
            validate_input(inp, self.config)
        except InputError:
            return None
        solver = self._online_solver() if limited else self.solver
        for seed in seeds[:2]:
            try:
                sol = solver.solve(inp, warm=seed)
            except (AostpError, RuntimeError):
                continue
            if sol.verified:
                return sol
        try:
            sol = solver.solve(inp, x0=seeds[0].x if seeds else None)
        except (AostpError, RuntimeError):
            return None
        return sol if sol.verified else None

    def _nearest(self, cache: dict, key: Any, distance) -> list[Solution]:
        return [cache[k] for k in sorted(cache, key=lambda k: distance(k, key))]

    def _reference_outcome(self, tag: str, reason: str, started: float, cause: Cause, *,
                           fallback: bool = True) -> PlanOutcome:
        return PlanOutcome(tag, 0, "FALLBACK_REFERENCE" if fallback else "CACHED_SOLVE",
                           self.theta_0r, self.prior.mean, self.prior.sigma, "category prior",
                           "category_prior", time.perf_counter() - started, True, reason,
                           fallback=fallback, theta_f=self.theta_f_nominal, cause=cause)

    def _deterministic(self, tag: str, weight: float, knowledge: str) -> PlanOutcome:
        started = time.perf_counter()
        key = round(weight, 4)
        sol = self._det_cache.get(key)
        method = "CACHED_SOLVE"
        if sol is None:
            seeds = self._nearest(self._det_cache, key, lambda a, b: abs(a - b))
            sol = self._solve(self.solver.stage0_input(self._mass(weight, 0.0)),
                              seeds + [self.theta_0r])
            method = "SOLVE"
            if sol is None:
                return self._reference_outcome(
                    tag, f"deterministic solve for {weight:g} kg failed: theta_0R", started,
                    Cause.NO_VERIFIED_ANSWER)
            self._det_cache[key] = sol
        return PlanOutcome(tag, 0, method, sol, weight, 0.0, knowledge, "bsm",
                           time.perf_counter() - started, True, solved=method == "SOLVE",
                           theta_f=self.theta_f_nominal, cause=Cause.NONE)

    def _robust(self, mean: float, sigma: float) -> tuple[Solution | None, str]:
        key = self._key(mean, sigma)
        sol = self._robust_cache.get(key)
        if sol is not None:
            return sol, "CACHED_SOLVE"
        seeds = self._nearest(self._robust_cache, key,
                              lambda a, b: abs(a[0] - b[0]) + abs(a[1] - b[1]))
        sol = self._solve(self.solver.stage0_input(self._mass(mean, sigma)), seeds)
        if sol is not None:
            self._robust_cache[key] = sol
        return sol, "SOLVE"

    def _lookup(self, values: dict[str, float], previous: Solution | None,
                start: StartState | None = None):
        """(method name, solution or None, verified, error text) from the scenario's database.

        start: the stage's start state (default: the database's own, starting at t = 0 s).
        """
        db = self.database
        try:
            result = db.lookup(values, start=start, previous=previous)
        except Exception as exc:  # noqa: BLE001 - any lookup failure is a defined fallback
            return None, None, False, f"lookup failed: {exc}"
        method = LOOKUP_METHODS.get(str(result.method), "SOLVE")
        reason = getattr(result, "reason", "") or ""
        if result.method == "out_of_range":
            return method, None, False, f"outside the database range ({reason})"
        if not result.verified:
            return method, None, False, reason or f"{result.method}: not verified"
        return method, result.solution, True, ""

    # -- stage 0 ------------------------------------------------------------------------------
    def plan_stage0(self, tag: str) -> PlanOutcome:
        """The stage-0 answer for the bag at pick-up (verified, or manual handling)."""
        with self._lock:
            started = time.perf_counter()
            bag = self._bag(tag)
            if bag.weight_kg is not None and bag.weight_kg > self.limits.max_mass_kg:
                out = PlanOutcome(tag, 0, "FALLBACK_REFERENCE", None, bag.weight_kg, 0.0,
                                  "bsm weight", "bsm", time.perf_counter() - started, False,
                                  bag.weight_note, fallback=True, manual_handling=True,
                                  cause=Cause.OVER_LIMIT)
            else:
                out = getattr(self, f"_stage0_s{self.scenario}")(tag, bag, started)
                out.latency_s = time.perf_counter() - started
            if out.solution is not None and not out.solution.verified and out.method not in (
                    "FALLBACK_REFERENCE",):
                out = self._reference_outcome(
                    tag, f"{out.method} answer did not verify: theta_0R", started,
                    Cause.NO_VERIFIED_ANSWER)
            bag.stage0 = out
            if out.publishes:
                self._previous_stage0 = out.solution
            return self._record(out)

    def _prior_outcome(self, tag: str, bag: BagRecord, started: float) -> PlanOutcome:
        note = bag.weight_note or "no bsm for this tag"
        out = self._reference_outcome(tag, f"{note}: robust on the category prior", started,
                                      bag.weight_cause)
        out.knowledge = "category prior (weight unknown)"
        return out

    def _stage0_s1(self, tag: str, bag: BagRecord, started: float) -> PlanOutcome:
        if bag.weight_kg is None:
            return self._prior_outcome(tag, bag, started)
        if bag.cached is not None:
            out = bag.cached
            bag.cached = None
            return PlanOutcome(tag, 0, "CACHED_SOLVE" if out.solved or out.method == "CACHED_SOLVE"
                               else out.method, out.solution, out.mass_mean, out.mass_sigma,
                               out.knowledge, out.source, 0.0, out.verified, out.reason,
                               fallback=out.fallback, theta_f=out.theta_f, cause=out.cause)
        out = self._deterministic(tag, bag.weight_kg, "bsm weight (early)")
        out.reason = out.reason or "not solved at bsm arrival: solved at pick-up"
        return out

    def _stage0_s2(self, tag: str, bag: BagRecord, started: float) -> PlanOutcome:
        if bag.weight_kg is None:
            return self._prior_outcome(tag, bag, started)
        w = bag.weight_kg
        if self.database is not None:
            method, sol, verified, err = self._lookup({"mass": w}, None)
            if sol is not None and verified:
                return PlanOutcome(tag, 0, method, sol, w, 0.0, "bsm weight (at pick-up)", "bsm",
                                   0.0, True, lookup=True, solved=method == "SOLVE",
                                   theta_f=self.theta_f_nominal, cause=Cause.NONE)
            out = self._deterministic(tag, w, "bsm weight (at pick-up)")
            if out.cause == Cause.NONE:  # solved: the reason is the database's missing answer
                out.reason = f"database 2: {err or 'no verified answer'}; solved (principle 1)"
            out.lookup, out.fallback, out.cause = True, True, Cause.NO_VERIFIED_ANSWER
            return out
        out = self._deterministic(tag, w, "bsm weight (at pick-up)")
        out.reason = "solve-only mode (no database 2): warm solve from the nearest cached"
        return out

    def _flight_outcome(self, tag: str, sol: Solution, method: str, **kw: Any) -> PlanOutcome:
        mean, std, n, source = self.flight
        return PlanOutcome(tag, 0, method, sol, mean, std,
                           f"flight distribution ({source}, n={n})", source, 0.0, True,
                           theta_f=self.theta_f_nominal, cause=Cause.NONE, **kw)

    def _stage0_s3(self, tag: str, bag: BagRecord, started: float) -> PlanOutcome:
        mean, std, _, _ = self.flight
        sol, method = self._robust(mean, std)
        if sol is None:
            return self._reference_outcome(
                tag, f"robust solve for {mean:.3f}/{std:.3f} kg failed: theta_0R", started,
                Cause.NO_VERIFIED_ANSWER)
        return self._flight_outcome(tag, sol, method, solved=method == "SOLVE")

    def _keep_previous(self, tag: str, keep: Solution, why: str, **kw: Any) -> PlanOutcome:
        """Principle 3: the previous stage-0 trajectory, reported with the distribution it was
        planned for (not the flight statistics it was not verified for)."""
        return PlanOutcome(tag, 0, "FALLBACK_KEEP_PREVIOUS", keep, keep.input.mass.mean,
                           keep.input.mass.sigma, "previous flight distribution",
                           "flight_statistics", 0.0, True,
                           f"{why}; keeping the previous trajectory (principle 3)",
                           fallback=True, theta_f=self.theta_f_nominal,
                           cause=Cause.NO_VERIFIED_ANSWER, **kw)

    def _stage0_s4(self, tag: str, bag: BagRecord, started: float) -> PlanOutcome:
        mean, std, _, _ = self.flight
        previous = self._previous_stage0
        if self.database is not None:
            method, sol, verified, err = self._lookup({"mass_mean": mean, "mass_sigma": std},
                                                      previous)
            if sol is not None and verified and method == "FALLBACK_KEEP_PREVIOUS":
                # the database's own principle 3 (no verified approximation): its answer is
                # the previous trajectory
                return self._keep_previous(tag, sol, "database 4: no verified approximation",
                                           lookup=True)
            if sol is not None and verified:
                return self._flight_outcome(tag, sol, method, lookup=True,
                                            solved=method == "SOLVE")
            return self._keep_previous(tag, previous or self.theta_0r,
                                       f"database 4: {err or method or 'no verified answer'}",
                                       lookup=True)
        sol, method = self._robust(mean, std)
        if sol is None:
            return self._keep_previous(tag, previous or self.theta_0r, "solve failed")
        return self._flight_outcome(tag, sol, method, solved=method == "SOLVE",
                                    reason="solve-only mode (no database 4)")

    def _theta_0r_outcome(self, tag: str, started: float, reason: str = "") -> PlanOutcome:
        out = self._reference_outcome(tag, reason, started, Cause.NONE, fallback=False)
        out.method = "FALLBACK_REFERENCE" if self.database is not None else "CACHED_SOLVE"
        out.knowledge = "theta_0R (robust prior)"
        return out

    def _stage0_s5(self, tag: str, bag: BagRecord, started: float) -> PlanOutcome:
        return self._theta_0r_outcome(tag, started)

    def _stage0_s6(self, tag: str, bag: BagRecord, started: float) -> PlanOutcome:
        return self._theta_0r_outcome(tag, started)

    def _target_in_grid(self, scenario: int, target: tuple[float, float, float]) -> str:
        for i, v in enumerate(target):
            rng = self.grid_range(scenario, f"theta_f{i + 1}")
            if rng is not None and not (rng[0] - 1e-9 <= v <= rng[1] + 1e-9):
                return (f"theta_f{i + 1} = {v:.4f} rad outside the database {scenario} range "
                        f"[{rng[0]:g}, {rng[1]:g}]")
        return ""

    def _stage0_s7(self, tag: str, bag: BagRecord, started: float) -> PlanOutcome:
        if bag.correction is None or bag.correction_applies != 0:
            note = bag.correction_note or "no vision correction before t_0"
            out = self._reference_outcome(tag, f"{note}: nominal target (theta_0R)", started,
                                          _correction_cause(bag))
            out.knowledge = "nominal end position"
            return out
        target = bag.correction
        outside = self._target_in_grid(7, target)
        knowledge = "vision correction (before t_0)"
        if self.database is not None and not outside:
            values = {f"theta_f{i + 1}": v for i, v in enumerate(target)}
            method, sol, verified, err = self._lookup(values, None)
            if sol is not None and verified:
                return PlanOutcome(tag, 0, method, sol, self.prior.mean, self.prior.sigma,
                                   knowledge, "vision", 0.0, True, lookup=True,
                                   solved=method == "SOLVE", theta_f=target, cause=Cause.NONE)
            outside = f"database 7: {err or 'no verified answer'}"
        sol = self._solve(self.solver.stage0_input(self.prior, theta_f=target), [self.theta_0r])
        if sol is None:
            return self._reference_outcome(tag, "solve to the corrected target failed: "
                                           "nominal target (theta_0R)", started,
                                           Cause.NO_VERIFIED_ANSWER)
        reason = f"{outside}; solved warm (principle 1)" if outside else (
            "" if self.database is not None else "solve-only mode (no database 7)")
        return PlanOutcome(tag, 0, "SOLVE", sol, self.prior.mean, self.prior.sigma, knowledge,
                           "vision", 0.0, True, reason, solved=True, fallback=bool(outside),
                           theta_f=target,
                           cause=Cause.NO_VERIFIED_ANSWER if outside else Cause.NONE)

    # -- stage 1 ------------------------------------------------------------------------------
    def _keep(self, tag: str, started: float, reason: str, knowledge: str, cause: Cause,
              mean: float = math.nan, sigma: float = math.nan, **kw: Any) -> PlanOutcome:
        """No stage 1: keep stage 0 (theta_0R in scenario 5, principle 2)."""
        return PlanOutcome(tag, 1, "FALLBACK_REFERENCE", None, mean, sigma, knowledge,
                           kw.pop("source", "estimate"), time.perf_counter() - started, False,
                           f"{PRINCIPLE_2}: {reason}" if self.scenario == 5 else
                           f"keeping the stage-0 reference: {reason}", fallback=True,
                           cause=cause, **kw)

    def validate_estimate(self, tag: str, mean: Any, standard_error: Any, valid: bool = True,
                          late: bool = False, estimate_tag: str | None = None) -> str:
        """"" if a mass estimate is usable, else why not."""
        return self.check_estimate(tag, mean, standard_error, valid, late, estimate_tag)[1]

    def check_estimate(self, tag: str, mean: Any, standard_error: Any, valid: bool = True,
                       late: bool = False, estimate_tag: str | None = None
                       ) -> tuple[Cause, str]:
        """(cause, why) of a mass estimate: (NONE, "") if usable; INPUT_LATE for a usable
        estimate stamped after t_0 + t_1, INPUT_REJECTED for one that fails a check."""
        lim = self.limits
        rejected = Cause.INPUT_REJECTED
        if estimate_tag is not None and estimate_tag != tag:
            return rejected, f"estimate for tag {estimate_tag!r}, not the bag in hand {tag!r}"
        if not valid:
            return rejected, "estimator reported no valid estimate"
        if not _finite(mean):
            return rejected, f"estimate mean {mean!r} kg is not finite"
        if mean < 0.0 or mean > lim.max_mass_kg:
            return rejected, f"estimate mean {mean:g} kg outside [0, {lim.max_mass_kg:g}]"
        if not _finite(standard_error):
            return rejected, f"standard error {standard_error!r} kg is not finite"
        if standard_error < 0.0:
            return rejected, f"standard error {standard_error:g} kg is negative"
        if standard_error > lim.max_standard_error_kg:
            return rejected, (f"standard error {standard_error:g} kg above "
                              f"{lim.max_standard_error_kg:g} kg (huge)")
        if late:
            return Cause.INPUT_LATE, (f"estimate arrived after t_0 + t_1 = t_0 + {self.t_1:g} s "
                                      "(late)")
        return Cause.NONE, ""

    def plan_stage1(self, tag: str, estimate: dict[str, Any] | None = None,
                    correction: dict[str, Any] | None = None) -> PlanOutcome | None:
        """The stage-1 answer at t_1 (scenarios 5, 6); None where the scenario has no stage 1.

        estimate: {mean_kg, standard_error_kg, valid, late, tag_number}; correction: the
        vision correction is taken from :meth:`on_vision` (pass ``correction={}``).
        A returned outcome without solution means "no stage 1, keep stage 0" with the reason.
        """
        if self.scenario not in (5, 6):
            return None
        with self._lock:
            started = time.perf_counter()
            bag = self._bag(tag)
            stage0 = bag.stage0
            if stage0 is None or stage0.solution is None:
                out = self._keep(tag, started, "no stage-0 reference for this tag",
                                 "no stage 0", Cause.NO_VERIFIED_ANSWER)
                return self._record(out)
            previous = stage0.solution
            if self.scenario == 5:
                out = self._stage1_estimate(tag, bag, previous, estimate or {}, started)
            else:
                out = self._stage1_vision(tag, bag, previous, started)
            out.latency_s = time.perf_counter() - started
            if out.solution is not None and not out.verified:
                out = self._keep(tag, started, f"{out.method} answer did not verify",
                                 out.knowledge, Cause.NO_VERIFIED_ANSWER, out.mass_mean,
                                 out.mass_sigma)
            bag.stage1 = out
            return self._record(out)

    def _stage1_input(self, previous: Solution, mass: MassModel, theta_f=None) -> PlanningInput:
        return self.solver.stage1_input(previous.trajectory, self.t_1, mass, theta_f=theta_f)

    def _stage1_estimate(self, tag: str, bag: BagRecord, previous: Solution,
                         est: dict[str, Any], started: float) -> PlanOutcome:
        mean, se = est.get("mean_kg"), est.get("standard_error_kg")
        cause, why = self.check_estimate(tag, mean, se, bool(est.get("valid", True)),
                                         bool(est.get("late", False)), est.get("tag_number"))
        knowledge = "estimate at t_1"
        if why:
            return self._keep(tag, started, why, knowledge, cause,
                              float(mean) if _finite(mean) else math.nan,
                              float(se) if _finite(se) else math.nan)
        sigma = max(float(se), self.limits.min_standard_error_kg)
        mass = self._mass(float(mean), sigma)
        if self.database is not None:
            method, sol, verified, err = self._lookup({"mass_mean": float(mean),
                                                       "mass_sigma": sigma}, previous)
            if sol is not None and verified:
                return PlanOutcome(tag, 1, method, sol, float(mean), sigma, knowledge,
                                   "estimate", 0.0, True, lookup=True, solved=method == "SOLVE",
                                   theta_f=self.theta_f_nominal, cause=Cause.NONE)
            return self._keep(tag, started, f"database 5: {err or method or 'no answer'}",
                              knowledge, Cause.NO_VERIFIED_ANSWER, float(mean), sigma,
                              lookup=True)
        inp = self._stage1_input(previous, mass)
        seeds = sorted(self._stage1_seeds, key=lambda s: abs(s.input.mass.mean - mass.mean))
        sol = self._solve(inp, seeds + [previous])
        if sol is None:
            return self._keep(tag, started, "stage-1 solve failed", knowledge,
                              Cause.NO_VERIFIED_ANSWER, float(mean), sigma, solved=True)
        self._stage1_seeds.append(sol)
        del self._stage1_seeds[:-50]
        return PlanOutcome(tag, 1, "SOLVE", sol, float(mean), sigma, knowledge, "estimate", 0.0,
                           True, "solve-only mode (no database 5)", solved=True,
                           theta_f=self.theta_f_nominal, cause=Cause.NONE)

    def _stage1_vision(self, tag: str, bag: BagRecord, previous: Solution,
                       started: float) -> PlanOutcome:
        knowledge = "vision correction (at t_1)"
        if bag.correction is None or bag.correction_applies != 1:
            note = bag.correction_note or "no mid-motion vision correction"
            return self._keep(tag, started, f"{note}; bag keeps its nominal target", knowledge,
                              _correction_cause(bag), source="vision")
        target = bag.correction
        outside = self._target_in_grid(6, target)
        if outside:  # outside the database 6 grid: no stage-1 answer for this input
            return self._keep(tag, started, f"{outside}; bag keeps its nominal target",
                              knowledge, Cause.INPUT_REJECTED, source="vision")
        mean, sigma = self.prior.mean, self.prior.sigma
        if self.database is not None:
            values = {f"theta_f{i + 1}": v for i, v in enumerate(target)}
            method, sol, verified, err = self._lookup(values, previous)
            if sol is not None and verified:
                return PlanOutcome(tag, 1, method, sol, mean, sigma, knowledge, "vision", 0.0,
                                   True, lookup=True, solved=method == "SOLVE", theta_f=target,
                                   cause=Cause.NONE)
            return self._keep(tag, started, f"database 6: {err or method or 'no answer'}",
                              knowledge, Cause.NO_VERIFIED_ANSWER, mean, sigma, source="vision",
                              lookup=True)
        inp = self._stage1_input(previous, self._mass(mean, sigma), theta_f=target)
        sol = self._solve(inp, self._stage1_seeds[-1:] + [previous])
        if sol is None:
            return self._keep(tag, started, "stage-1 solve failed", knowledge,
                              Cause.NO_VERIFIED_ANSWER, mean, sigma, source="vision", solved=True)
        self._stage1_seeds.append(sol)
        del self._stage1_seeds[:-50]
        return PlanOutcome(tag, 1, "SOLVE", sol, mean, sigma, knowledge, "vision", 0.0, True,
                           "solve-only mode (no database 6)", solved=True, theta_f=target,
                           cause=Cause.NONE)

    def warm_up(self) -> None:
        """Pre-compute a stage-1 seed at the prior (scenarios 5/6 without a database), s."""
        if self.scenario in (5, 6) and self.database is None and not self._stage1_seeds:
            with self._lock:
                inp = self._stage1_input(self.theta_0r, self._mass(
                    self.prior.mean, 0.04 if self.scenario == 5 else self.prior.sigma))
                sol = self._solve(inp, [self.theta_0r], limited=False)
                if sol is not None:
                    self._stage1_seeds.append(sol)

    # -- the PlanTrajectory service -----------------------------------------------------------
    def plan_request(self, *, scenario: int, stage: int, mass_mean_kg: float,
                     mass_stddev_kg: float, distribution: int, target_joint_angles: Any,
                     start_time_s: float, start_state_theta: Any, start_state_thetadot: Any,
                     start_path_parameter: float, start_beta: float) -> PlanOutcome:
        """Answer one PlanTrajectory request (fields as in the .srv).

        Every field is validated first; a malformed request gives an outcome without solution
        whose ``reason`` says which field is wrong (the node answers success=false). A stage-0
        request that the held stage-0 database describes (:meth:`_request_query`) is answered
        by its verified lookup (method ORDER0/ORDER1/NEIGHBOUR/..., ``lookup`` set); any other
        request, or a lookup without a verified answer (``fallback`` set, ``reason`` says
        why), is solved online (SOLVE, about 1 s). Either way the trajectory starts at
        ``start_time_s`` [s].
        """
        started = time.perf_counter()

        def refuse(reason: str, cause: Cause = Cause.INPUT_REJECTED) -> PlanOutcome:
            return PlanOutcome("", int(stage) if isinstance(stage, int) else 0, "SOLVE", None,
                               math.nan, math.nan, "service request", "service",
                               time.perf_counter() - started, False, reason, cause=cause)

        lim = self.limits
        if scenario not in SCENARIOS:
            return refuse(f"scenario must be 1..7, got {scenario}")
        if stage not in (0, 1):
            return refuse(f"stage must be 0 (STAGE_0) or 1 (STAGE_1), got {stage}")
        if not (_finite(mass_mean_kg) and 0.0 <= mass_mean_kg <= lim.max_mass_kg):
            return refuse(f"mass_mean_kg must be finite in [0, {lim.max_mass_kg:g}] kg, "
                          f"got {mass_mean_kg}")
        if not (_finite(mass_stddev_kg) and 0.0 <= mass_stddev_kg <= lim.max_flight_sigma_kg):
            return refuse(f"mass_stddev_kg must be finite in [0, {lim.max_flight_sigma_kg:g}] "
                          f"kg, got {mass_stddev_kg}")
        if distribution not in (0, 1):
            return refuse(f"distribution must be 0 (NORMAL) or 1 (UNIFORM), got {distribution}")
        target = None
        if len(target_joint_angles):
            target = _vec3(target_joint_angles)
            if target is None:
                return refuse("target_joint_angles must be empty or 3 finite angles [rad], got "
                              f"{list(target_joint_angles)}")
            try:
                validate_target(target, self.config)
            except InputError as exc:
                return refuse(f"target_joint_angles: {exc}")
        if not (_finite(start_time_s) and start_time_s >= 0.0):
            return refuse(f"start_time_s must be finite and >= 0 s, got {start_time_s}")
        chance = self.config.problem
        mass = MassModel(float(mass_mean_kg), float(mass_stddev_kg),
                         "uniform" if distribution == 1 else "normal", chance.alpha_tau)
        if stage == 0:
            theta0 = None
            if len(start_state_theta):
                theta0 = _vec3(start_state_theta)
                if theta0 is None:
                    return refuse("start_state_theta must be empty or 3 finite angles at stage 0")
            if len(start_state_thetadot) and (
                    _vec3(start_state_thetadot) is None or any(start_state_thetadot)):
                return refuse("stage 0 starts from rest: start_state_thetadot must be empty "
                              "or zero")
            if start_path_parameter != 0.0:
                return refuse(f"start_path_parameter must be 0 at stage 0, got "
                              f"{start_path_parameter}")
            inp = self.solver.stage0_input(mass, theta_f=target, theta_0=theta0)
            inp = PlanningInput(StartState(inp.start.theta, inp.start.thetadot, 0.0,
                                           inp.start.beta, float(start_time_s), 0),
                                inp.theta_f, mass)
        else:
            theta, thetadot = _vec3(start_state_theta), _vec3(start_state_thetadot)
            if theta is None or thetadot is None:
                return refuse("stage 1 needs start_state_theta and start_state_thetadot, "
                              "3 finite values each")
            if not (_finite(start_path_parameter) and 0.0 < start_path_parameter < 1.0):
                return refuse(f"start_path_parameter must lie in (0, 1) at stage 1, got "
                              f"{start_path_parameter}")
            if not (_finite(start_beta) and start_beta > 0.0):
                return refuse(f"start_beta must be finite and > 0 1/s^2, got {start_beta}")
            inp = PlanningInput(StartState(theta, thetadot, float(start_path_parameter),
                                           float(start_beta), float(start_time_s), 1),
                                target or self.theta_f_nominal, mass)
        try:
            validate_input(inp, self.config)
        except InputError as exc:
            return refuse(str(exc))
        note, looked_up = "", False
        if stage == 0 and self.database is not None:
            query = self._request_query(mass, target, theta0)
            if isinstance(query, str):
                note = query
            else:
                # the database's start state, moved to the request's start time t_j [s]
                start = replace(self.database.start_state(), t=float(start_time_s))
                with self._lock:
                    method, sol, verified, err = self._lookup(query, None, start)
                if sol is not None and verified and sol.verified:
                    if sol.input.mass != mass and mass.sigma == 0.0:
                        # deterministic: the distribution does not enter; report the request's
                        sol = replace(sol, input=replace(sol.input, mass=mass))
                    out = PlanOutcome("", 0, method, sol, mass.mean, mass.sigma,
                                      "service request", "database",
                                      time.perf_counter() - started, True, lookup=True,
                                      solved=method == "SOLVE", theta_f=tuple(sol.input.theta_f),
                                      cause=Cause.NONE)
                    with self._lock:
                        return self._record(out)
                note = (f"database {self.scenario}: {err or 'no verified answer'}; "
                        "solved online")
                looked_up = True
        with self._lock:
            seeds = list(self._stage1_seeds[-1:]) if stage == 1 else []
            seeds.append(self.theta_0r)
            sol = self._solve(inp, seeds)
        if sol is None:
            return refuse("no verified solution for this request (solver failed)"
                          + (f"; {note}" if note else ""), Cause.NO_VERIFIED_ANSWER)
        out = PlanOutcome("", stage, "SOLVE", sol, mass.mean, mass.sigma, "service request",
                          "service", time.perf_counter() - started, True, note, lookup=looked_up,
                          solved=True, fallback=looked_up, theta_f=tuple(inp.theta_f),
                          cause=Cause.NO_VERIFIED_ANSWER if looked_up else Cause.NONE)
        with self._lock:
            return self._record(out)

    def _request_query(self, mass: MassModel, target: tuple[float, float, float] | None,
                       theta0: tuple[float, float, float] | None) -> dict[str, float] | str:
        """The database query of a stage-0 service request, or why the database does not
        describe it (its ``spec``: stage, axes, fixed values; the problem's distribution).

        Components that are neither an axis nor fixed must take the value the database was
        built with: the nominal target theta_f [rad], the nominal start theta_0 [rad].
        """
        db = self.database
        spec = db.spec
        name = f"database {self.scenario}"
        if spec.stage != 0:
            return f"{name} is a stage-1 database: stage-0 request solved online"
        if theta0 is not None and not np.allclose(theta0, db.start_state().theta, rtol=0.0,
                                                  atol=_SAME_RAD):
            return f"start_state_theta differs from the start of {name}: solved online"
        theta_f = target or self.theta_f_nominal
        request = {"mass_mean": mass.mean, "mass_sigma": mass.sigma,
                   **{f"theta_f{i + 1}": float(v) for i, v in enumerate(theta_f)}}
        if mass.sigma == 0.0:
            request["mass"] = mass.mean
        names = set(spec.axis_names) | {k for k, _ in spec.fixed}
        if "mass" in names and mass.sigma != 0.0:
            return (f"{name} holds known masses (mass_stddev_kg 0), got mass_stddev_kg "
                    f"{mass.sigma:g} kg: solved online")
        if "mass" not in names and mass.sigma > 0.0 and \
                mass.distribution != self.config.problem.distribution:
            return (f"{name} holds {self.config.problem.distribution} mass distributions, got "
                    f"{mass.distribution}: solved online")
        for key, value in spec.fixed:
            if abs(request[key] - value) > _SAME_KG:
                return (f"{key} = {request[key]:g} differs from the fixed {value:g} of {name}: "
                        "solved online")
        for i, value in enumerate(theta_f):
            key = f"theta_f{i + 1}"
            if key not in names and abs(value - self.theta_f_nominal[i]) > _SAME_RAD:
                return f"{name} holds the nominal target only ({key} differs): solved online"
        return {key: request[key] for key in spec.axis_names}
