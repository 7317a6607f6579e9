"""The planner's answers (no ROS): :class:`PlanOutcome` with its named constructors, what it
keeps per bag, its counters and the prose it reports (for people; components act on the
typed fields, docs/lockstep.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from aostp_common.scenarios import Fallback
from aostp_common.verdicts import Cause, MassInformation, TargetInformation, Verdict
from aostp_planner.problem import StartState
from aostp_planner.solve import Solution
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
PRINCIPLE_2 = "keeping theta_0R (principle 2)"
KEEP_STAGE0 = "keeping the stage-0 reference"
#: Verdicts of a /planner/status message about one tag (see :func:`status_text`): prose for
#: people; the typed decision is ``PlannerVerdict`` (docs/lockstep.md).
VERDICT_REFERENCE = "reference"
VERDICT_NO_CORRECTION = "no correction"
VERDICT_MANUAL = "manual handling"
VERDICT_TEXT = {Verdict.REFERENCE: VERDICT_REFERENCE, Verdict.NO_CORRECTION:
                VERDICT_NO_CORRECTION, Verdict.MANUAL_HANDLING: VERDICT_MANUAL}
"""PlannerStatus.message wording of each verdict (prose; :func:`status_text`)."""


def status_text(tag: str, verdict: str, detail: str) -> str:
    """PlannerStatus.message about one tag: ``"<verdict> for tag <tag>: <detail>"``.

    verdict: "reference" (a reference was published), "no correction" (no stage 1 is coming:
    the controller keeps stage 0) or "manual handling" (no reference is coming for this bag).
    Prose for people and logs only: components act on the typed ``PlannerVerdict``.
    """
    return f"{verdict} for tag {tag}: {detail}"


def keep_text(fallback: Fallback) -> str:
    """How a stage 1 that is not coming is said: principle 2 (keep theta_0R) or keep stage 0."""
    return PRINCIPLE_2 if fallback is Fallback.KEEP_THETA_0R else KEEP_STAGE0


@dataclass(kw_only=True)
class PlanOutcome:
    """One answer of the planner for one bag and stage (keyword arguments only; the named
    constructors :meth:`answer`, :meth:`kept`, :meth:`manual`, :meth:`refused` say which).

    ``solution`` is None for fallbacks that publish nothing new (stage 1 keeps stage 0) and for
    manual handling; otherwise it is verified (``Solution.verified``) or comes from a verified
    database lookup. ``latency_s`` is the wall time of the decision (lookup/solve incl.
    verification). ``cause`` says, typed, why the answer is not the scenario's normal one
    (``Cause.NONE`` for a normal answer); it becomes ``PlannerVerdict.cause``, while ``reason``
    is the prose for people.
    """

    tag: str
    stage: int
    method: str
    solution: Solution | None
    mass_mean: float
    mass_sigma: float
    knowledge: str
    source: str
    latency_s: float = 0.0
    verified: bool
    reason: str = ""
    lookup: bool = False
    solved: bool = False
    fallback: bool = False
    manual_handling: bool = False
    theta_f: tuple[float, float, float] | None = None
    cause: Cause
    #: What the answer knew (PlannerVerdict.mass_information / target_information); None:
    #: the scenario's default, filled in by the service (:func:`information_defaults`).
    mass_info: MassInformation | None = None
    target_info: TargetInformation | None = None

    # -- named constructors --------------------------------------------------------------------
    @classmethod
    def answer(cls, tag: str, stage: int, method: str, solution: Solution, *, mean: float,
               sigma: float, knowledge: str, source: str,
               theta_f: tuple[float, float, float] | None, reason: str = "",
               lookup: bool = False, solved: bool = False, fallback: bool = False,
               cause: Cause = Cause.NONE, latency_s: float = 0.0) -> PlanOutcome:
        """A verified trajectory to publish (planned for ``mean``/``sigma`` [kg])."""
        return cls(tag=tag, stage=stage, method=method, solution=solution, mass_mean=mean,
                   mass_sigma=sigma, knowledge=knowledge, source=source, latency_s=latency_s,
                   verified=True, reason=reason, lookup=lookup, solved=solved,
                   fallback=fallback, theta_f=theta_f, cause=cause)

    @classmethod
    def kept(cls, tag: str, *, reason: str, knowledge: str, cause: Cause,
             mean: float = math.nan, sigma: float = math.nan, source: str = "estimate",
             lookup: bool = False, solved: bool = False, latency_s: float = 0.0) -> PlanOutcome:
        """No stage 1: the bag keeps its stage-0 reference (nothing is published)."""
        return cls(tag=tag, stage=1, method="FALLBACK_REFERENCE", solution=None,
                   mass_mean=mean, mass_sigma=sigma, knowledge=knowledge, source=source,
                   latency_s=latency_s, verified=False, reason=reason, lookup=lookup,
                   solved=solved, fallback=True, cause=cause)

    @classmethod
    def manual(cls, tag: str, weight_kg: float, reason: str, latency_s: float) -> PlanOutcome:
        """Manual handling: a BSM weight above the cell limit (no reference for the tag)."""
        return cls(tag=tag, stage=0, method="FALLBACK_REFERENCE", solution=None,
                   mass_mean=weight_kg, mass_sigma=0.0, knowledge="bsm weight", source="bsm",
                   latency_s=latency_s, verified=False, reason=reason, fallback=True,
                   manual_handling=True, cause=Cause.OVER_LIMIT)

    @classmethod
    def refused(cls, stage: int, reason: str, cause: Cause, latency_s: float) -> PlanOutcome:
        """A PlanTrajectory request answered with success=false (``reason`` says why)."""
        return cls(tag="", stage=stage, method="SOLVE", solution=None, mass_mean=math.nan,
                   mass_sigma=math.nan, knowledge="service request", source="service",
                   latency_s=latency_s, verified=False, reason=reason, cause=cause)

    def from_cache(self, tag: str) -> PlanOutcome:
        """This (early) answer handed out at the pick-up: a cached solve, nothing new counted."""
        method = "CACHED_SOLVE" if self.solved or self.method == "CACHED_SOLVE" else self.method
        return replace(self, tag=tag, stage=0, method=method, latency_s=0.0, lookup=False,
                       solved=False, manual_handling=False)

    # -- what it says --------------------------------------------------------------------------
    @property
    def trajectory(self) -> Trajectory | None:
        return self.solution.trajectory if self.solution is not None else None

    @property
    def publishes(self) -> bool:
        """True if this outcome carries a (verified) reference to publish."""
        return self.solution is not None and self.verified and not self.manual_handling

    @property
    def verdict(self) -> Verdict:
        """The typed decision: REFERENCE, else NO_CORRECTION (stage 1) / MANUAL_HANDLING."""
        if self.publishes:
            return Verdict.REFERENCE
        return Verdict.NO_CORRECTION if self.stage == 1 else Verdict.MANUAL_HANDLING

    @property
    def status_text(self) -> str:
        """The /planner/status line of this outcome (prose)."""
        detail = f"stage {self.stage} {self.method} ({self.knowledge}, " \
                 f"{1e3 * self.latency_s:.1f} ms)"
        if self.reason:
            detail = f"{self.reason}; {detail}" if not self.publishes else \
                f"{detail}: {self.reason}"
        return status_text(self.tag, VERDICT_TEXT[self.verdict], detail)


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
    # stage 1 from the measured arm state at t_1 (8.64)-(8.66); None: theta_0R(t_1)
    stage1_start: StartState | None = None
    bsm_stamp_s: float | None = None           # ROS stamp of the first BSM of the tag, s
    pickup_s: float | None = None              # ROS stamp of the bag's AT_PICKUP, s
    vision_stages: set[int] = field(default_factory=set)  # stages a measurement came for
    estimate: object | None = None             # the stage-1 mass estimate (MassEstimateInput)

    @property
    def correction_cause(self) -> Cause:
        """Why the bag has no usable correction of the kind asked: rejected, or none came."""
        return Cause.INPUT_REJECTED if self.correction_note else Cause.INPUT_MISSING


def information_defaults(source: str, stage: int, solves_at_bsm: bool,
                         running_statistics: bool) -> tuple[MassInformation, TargetInformation]:
    """The typed information of a fixed scenario's answer from its ``source`` identifier
    ("bsm", "estimate", "vision", "flight_statistics", "category_prior", "service", ...):
    a BSM weight is early where the scenario solves at the BSM, a flight distribution is
    running statistics in scenario 4; a vision answer plans on the prior to the measured
    target of its stage."""
    if source == "bsm":
        return (MassInformation.BSM_EARLY if solves_at_bsm else MassInformation.BSM_AT_PICKUP,
                TargetInformation.NOMINAL)
    if source == "estimate":
        return MassInformation.ESTIMATE, TargetInformation.NOMINAL
    if source == "vision":
        return MassInformation.PRIOR, (TargetInformation.VISION_MID_MOTION if stage == 1
                                       else TargetInformation.VISION_BEFORE_T0)
    if source in ("service", "database"):
        return MassInformation.SERVICE_REQUEST, TargetInformation.REQUEST
    if source in ("category_prior", ""):
        return MassInformation.PRIOR, TargetInformation.NOMINAL
    return (MassInformation.FLIGHT_STATISTICS if running_statistics
            else MassInformation.FLIGHT_DISTRIBUTION, TargetInformation.NOMINAL)


@dataclass(frozen=True)
class BsmNote:
    """What :meth:`PlannerService.record_bsm` made of one BSM: ``text`` ("" = usable weight or
    none needed), typed ``cause`` (why the weight is not used; NONE: usable) and whether the
    message repeated a known tag (``duplicate``)."""

    text: str
    cause: Cause = Cause.NONE
    duplicate: bool = False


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

    def record(self, out: PlanOutcome) -> PlanOutcome:
        """Count one outcome (latencies: the last 100000)."""
        self.lookups += int(out.lookup)
        self.solves += int(out.solved)
        self.fallbacks += int(out.fallback)
        self.latencies.append(out.latency_s)
        if len(self.latencies) > 100000:
            del self.latencies[: len(self.latencies) - 100000]
        self.methods[out.method] = self.methods.get(out.method, 0) + 1
        self.last_method = out.method
        return out
