"""``aostp bag replay-check``: compare a fresh planner's decisions with a recorded run's.

Pure comparison (no ROS): a :class:`Decision` is what the planner decided for one bag tag and
stage - the typed fields of its ``PlannerVerdict`` (verdict, method, cause, mass and target
information, the mass distribution it planned for, the start time) and, for a REFERENCE, the
``SplineTrajectory`` it published (duration, knots, the B-spline coefficients of
beta(s) = (ds/dt)^2 and theta_1..3(s), dissertation section 7.1). :func:`compare_decisions`
lists the differences per (tag, stage); the replaying node is
:mod:`aostp_tools.replay_node`.

Tolerance (:class:`Tolerance`): numbers (coefficients, duration, mass mean and deviation) are
equal if ``|replayed - recorded| <= abs_tol + rel_tol * |recorded|`` element by element (default
``1e-9`` and ``1e-6``: a lockstep replay of the same planner reproduces its floats; a changed
database, grid point or solver moves them by far more); arrays of different length differ;
two NaNs are equal. Enum fields and the start time (integer ns) compare exactly. Fields that
measure the machine (wall latency, ``deadline_missed``) and ids (``trajectory_id``) are not
compared.

Edge cases: a decision recorded but not replayed is ``missing``; one replayed but not recorded
is ``extra``; a repeated verdict for the same (tag, stage) (a re-sent request) counts once,
the first one.

The replay's order (:func:`replay_schedule`, pure, used by the replaying node): the recorder
logs messages of different topics in the order its executor takes them, so an input the
planner had before a decision can be logged after the decision's verdict, and a message sent
in reaction to the decision before it. The schedule publishes in log order, except:

- stamps: the sim time of a recorded decision, T_d, is its verdict's ``header.stamp`` (the
  planner's ROS time when it decided); the stamp of an input is its ``header.stamp``, of a
  /clock message the clock value; an input without a stamp keeps its log place. The publish
  time of a message is its MCAP ``publish_time`` (the writer's source timestamp, wall clock of
  the recording machine; 0: unknown);
- a decision is awaited (the replay waits until the fresh planner made it) at the earliest of:
  its verdict's log place; before a /clock value > T_d (sim time never passes a decision's
  time before it is made: the lockstep rule); before a message published after the verdict
  (which the recorded planner cannot have had). Decisions are awaited in T_d order;
- right before a decision is awaited, every input and /clock message not yet published whose
  stamp is <= T_d *and* which was published no later than the verdict is published, in log
  order (early). The stamp rule keeps everything stamped after the decision invisible before
  it; the publish-time rule keeps out what was stamped at T_d but sent in reaction to the
  decision (the controller's PICKED and its next joint-state sample carry the held time).
  With an unknown publish time only the stamp rule applies.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import asdict, dataclass, field
from enum import IntEnum
from typing import Any

from aostp_common.verdicts import Cause, MassInformation, TargetInformation, Verdict, method_name

Key = tuple[str, int]
"""(tag number, stage) of a decision."""

DEFAULT_ABS_TOL = 1e-9
"""Absolute tolerance of a compared number (coefficients 1/s^2 or rad, duration s, mass kg)."""
DEFAULT_REL_TOL = 1e-6
"""Relative tolerance of a compared number, 1."""

_STAGE_NAMES = {0: "0", 1: "1", 2: "return"}
_ENUMS: dict[str, Any] = {"verdict": Verdict, "cause": Cause,
                          "mass_information": MassInformation,
                          "target_information": TargetInformation}
_COEFFICIENTS = ("knots", "beta_coefficients", "theta1_coefficients", "theta2_coefficients",
                 "theta3_coefficients")


@dataclass(frozen=True)
class Tolerance:
    """``|replayed - recorded| <= abs_tol + rel_tol * |recorded|`` for numbers."""

    abs_tol: float = DEFAULT_ABS_TOL
    rel_tol: float = DEFAULT_REL_TOL

    def __post_init__(self) -> None:
        if not (self.abs_tol >= 0 and self.rel_tol >= 0):
            raise ValueError("tolerances must be >= 0")

    def close(self, recorded: float, replayed: float) -> bool:
        """True if the two numbers are equal within the tolerance (NaN == NaN)."""
        if math.isnan(recorded) or math.isnan(replayed):
            return math.isnan(recorded) and math.isnan(replayed)
        if math.isinf(recorded) or math.isinf(replayed):
            return recorded == replayed
        return abs(replayed - recorded) <= self.abs_tol + self.rel_tol * abs(recorded)


@dataclass(frozen=True)
class Reference:
    """The compared part of a ``SplineTrajectory``."""

    duration_s: float
    start_path_parameter: float = 0.0
    knots: tuple[float, ...] = ()
    beta_coefficients: tuple[float, ...] = ()
    theta1_coefficients: tuple[float, ...] = ()
    theta2_coefficients: tuple[float, ...] = ()
    theta3_coefficients: tuple[float, ...] = ()

    @classmethod
    def from_message(cls, msg: Any) -> Reference:
        """From a ``SplineTrajectory`` (any object with its fields)."""
        return cls(float(msg.duration_s), float(msg.start_path_parameter),
                   *(tuple(float(v) for v in getattr(msg, name)) for name in _COEFFICIENTS))


@dataclass(frozen=True)
class Decision:
    """The planner's decision for one tag and stage (typed fields, see the module doc)."""

    tag: str
    stage: int
    verdict: int
    method: int
    cause: int = 0
    mass_information: int = 0
    target_information: int = 0
    mass_mean_kg: float = math.nan
    mass_stddev_kg: float = math.nan
    start_time_ns: int = 0
    reference: Reference | None = None

    @property
    def key(self) -> Key:
        return (self.tag, self.stage)

    @classmethod
    def from_messages(cls, verdict: Any, reference: Any | None) -> Decision:
        """From a ``PlannerVerdict`` and its ``SplineTrajectory`` (None: no reference)."""
        start = verdict.start_time
        return cls(str(verdict.tag_number), int(verdict.stage), int(verdict.verdict),
                   int(verdict.method), int(verdict.cause), int(verdict.mass_information),
                   int(verdict.target_information), float(verdict.mass_mean_kg),
                   float(verdict.mass_stddev_kg), int(start.sec) * 1_000_000_000
                   + int(start.nanosec),
                   Reference.from_message(reference) if reference is not None else None)


@dataclass(frozen=True)
class Difference:
    """One differing field of a decision: ``field`` is e.g. ``method``, ``beta_coefficients``,
    ``decision`` (missing / extra)."""

    tag: str
    stage: int
    field: str
    recorded: str
    replayed: str


@dataclass
class Comparison:
    """The result of :func:`compare_decisions`."""

    recorded: int
    replayed: int
    differences: list[Difference] = field(default_factory=list)

    @property
    def differing_keys(self) -> list[Key]:
        """(tag, stage) of every decision with at least one difference, in table order."""
        seen: dict[Key, None] = {}
        for d in self.differences:
            seen.setdefault((d.tag, d.stage), None)
        return list(seen)

    @property
    def identical(self) -> bool:
        return not self.differences

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: counts, differing decisions and every difference."""
        return {"recorded_decisions": self.recorded, "replayed_decisions": self.replayed,
                "identical": self.identical,
                "differing_decisions": [{"tag": t, "stage": s}
                                        for t, s in self.differing_keys],
                "differences": [asdict(d) for d in self.differences]}


def first_per_key(decisions: Iterable[Decision]) -> dict[Key, Decision]:
    """The first decision of every (tag, stage), in order (a re-sent request counts once)."""
    out: dict[Key, Decision] = {}
    for d in decisions:
        out.setdefault(d.key, d)
    return out


def _enum_text(name: str, value: int) -> str:
    if name == "method":
        return method_name(value)
    try:
        return _ENUMS[name](value).name
    except (KeyError, ValueError):
        return str(value)


def _array_text(values: Sequence[float]) -> str:
    return f"[{len(values)}]" if len(values) > 4 else "[" + ", ".join(f"{v:.9g}" for v in
                                                                     values) + "]"


def _compare_arrays(name: str, rec: Sequence[float], rep: Sequence[float], tol: Tolerance
                    ) -> tuple[str, str] | None:
    """None if equal within ``tol``, else the (recorded, replayed) texts of the table."""
    if len(rec) != len(rep):
        return f"{len(rec)} values", f"{len(rep)} values"
    worst, at = 0.0, -1
    for i, (a, b) in enumerate(zip(rec, rep, strict=True)):
        if not tol.close(a, b):
            err = abs(b - a) if math.isfinite(a) and math.isfinite(b) else math.inf
            if at < 0 or err > worst:
                worst, at = err, i
    if at < 0:
        return None
    return (f"{name}[{at}]={rec[at]:.9g}", f"{rep[at]:.9g} (max |diff| {worst:.3g})")


def compare_decision(rec: Decision, rep: Decision, tol: Tolerance) -> list[Difference]:
    """The differing fields of one decision (empty: identical within ``tol``)."""
    out: list[Difference] = []

    def add(name: str, a: str, b: str) -> None:
        out.append(Difference(rec.tag, rec.stage, name, a, b))

    for name in ("verdict", "method", "cause", "mass_information", "target_information"):
        a, b = getattr(rec, name), getattr(rep, name)
        if a != b:
            add(name, _enum_text(name, a), _enum_text(name, b))
    for name in ("mass_mean_kg", "mass_stddev_kg"):
        a, b = getattr(rec, name), getattr(rep, name)
        if not tol.close(a, b):
            add(name, f"{a:.9g}", f"{b:.9g}")
    if rec.start_time_ns != rep.start_time_ns:
        add("start_time", f"{rec.start_time_ns / 1e9:.9f} s", f"{rep.start_time_ns / 1e9:.9f} s")
    ra, rb = rec.reference, rep.reference
    if (ra is None) != (rb is None):
        add("reference", "none" if ra is None else "published",
            "none" if rb is None else "published")
    elif ra is not None and rb is not None:
        for name in ("duration_s", "start_path_parameter"):
            a, b = getattr(ra, name), getattr(rb, name)
            if not tol.close(a, b):
                add(name, f"{a:.9g}", f"{b:.9g}")
        for name in _COEFFICIENTS:
            diff = _compare_arrays(name, getattr(ra, name), getattr(rb, name), tol)
            if diff is not None:
                add(name, *diff)
    return out


def compare_decisions(recorded: Mapping[Key, Decision], replayed: Mapping[Key, Decision],
                      tol: Tolerance | None = None) -> Comparison:
    """Every difference between the recorded and the replayed decisions, in recorded order
    (then the extra replayed ones): missing and extra decisions as field ``decision``."""
    tol = tol or Tolerance()
    result = Comparison(len(recorded), len(replayed))
    for key, rec in recorded.items():
        rep = replayed.get(key)
        if rep is None:
            result.differences.append(Difference(key[0], key[1], "decision",
                                                 _summary(rec), "missing"))
        else:
            result.differences += compare_decision(rec, rep, tol)
    for key, rep in replayed.items():
        if key not in recorded:
            result.differences.append(Difference(key[0], key[1], "decision", "none",
                                                 "extra: " + _summary(rep)))
    return result


def _summary(d: Decision) -> str:
    return f"{_enum_text('verdict', d.verdict)} {method_name(d.method)}"


def format_table(comparison: Comparison) -> list[str]:
    """The differences as table lines (``tag stage field: recorded -> replayed``)."""
    if not comparison.differences:
        return []
    rows = [(d.tag, _STAGE_NAMES.get(d.stage, str(d.stage)), d.field, d.recorded, d.replayed)
            for d in comparison.differences]
    head = ("tag", "stage", "field", "recorded", "replayed")
    widths = [max(len(r[i]) for r in [head, *rows]) for i in range(4)]
    lines = [f"{head[0]:<{widths[0]}}  {head[1]:<{widths[1]}}  {head[2]:<{widths[2]}}  "
             f"{head[3]:<{widths[3]}} -> {head[4]}"]
    lines += [f"{r[0]:<{widths[0]}}  {r[1]:<{widths[1]}}  {r[2]:<{widths[2]}}  "
              f"{r[3]:<{widths[3]}} -> {r[4]}" for r in rows]
    return lines


def summary_line(comparison: Comparison, wall_s: float | None = None) -> str:
    """One line: identical or how many decisions differ."""
    keys = comparison.differing_keys
    tail = f" ({wall_s:.1f} s wall)" if wall_s is not None else ""
    if not keys:
        return (f"replay-check: identical: {comparison.replayed} of {comparison.recorded} "
                f"recorded decision(s) replayed the same{tail}")
    return (f"replay-check: {len(keys)} of {comparison.recorded} recorded decision(s) differ "
            f"({len(comparison.differences)} field(s); {comparison.replayed} replayed){tail}")


# -- the replay's order (module doc) ------------------------------------------------------------
class RecordKind(IntEnum):
    """What a recorded message is to the replay."""

    INPUT = 0      # a planner input, published to the fresh planner
    CLOCK = 1      # a /clock message (published; its value is the replay's sim time)
    DECISION = 2   # the first recorded verdict of a (tag, stage): awaited, not published


class StepAction(IntEnum):
    """What the replaying node does at a :class:`Step`."""

    PUBLISH = 0    # publish record ``index``
    AWAIT = 1      # wait until the fresh planner made decision ``index``


@dataclass(frozen=True)
class ReplayRecord:
    """One recorded message as the schedule sees it (log order = list order).

    stamp_ns: an input's ``header.stamp``, a /clock's value, a decision's verdict
    ``header.stamp`` (ns of ROS time); None: no stamp (an input keeps its log place; a
    decision takes the largest /clock value logged before it). publish_ns: the MCAP
    ``publish_time`` (wall ns of the publisher; 0 unknown).
    """

    kind: RecordKind
    stamp_ns: int | None = None
    publish_ns: int = 0
    key: Key | None = None


@dataclass(frozen=True)
class Step:
    """``PUBLISH`` or ``AWAIT`` record ``index``; ``early``: published before its log place."""

    action: StepAction
    index: int
    early: bool = False


def _published_by(record: ReplayRecord, decision: ReplayRecord) -> bool:
    """Whether ``record`` was published no later than ``decision`` (unknown times: True)."""
    return not record.publish_ns or not decision.publish_ns \
        or record.publish_ns <= decision.publish_ns


def replay_schedule(records: Sequence[ReplayRecord]) -> list[Step]:
    """The replay's steps for ``records`` (module doc): every INPUT and CLOCK published once,
    every DECISION awaited once.

    Edge cases: decisions with equal T_d are awaited in log order; decisions left when the log
    ends are awaited at its end; a decision without a stamp takes the largest /clock value
    logged before it (-1 before any).
    """
    n = len(records)
    times: dict[int, int] = {}
    clock = -1
    for i, r in enumerate(records):
        if r.kind == RecordKind.CLOCK and r.stamp_ns is not None:
            clock = max(clock, r.stamp_ns)
        elif r.kind == RecordKind.DECISION:
            times[i] = r.stamp_ns if r.stamp_ns is not None else clock
    decisions = sorted(times, key=lambda i: (times[i], i))
    # inputs and clocks with a stamp, by stamp: the candidates to publish early
    stamped = sorted((i for i, r in enumerate(records) if r.kind != RecordKind.DECISION
                      and r.stamp_ns is not None), key=lambda i: (records[i].stamp_ns, i))
    stamps = [records[i].stamp_ns for i in stamped]
    done = [False] * n
    steps: list[Step] = []
    scanned = 0                 # stamped[:scanned] were candidates of an earlier decision
    left: list[int] = []        # of those, the ones not yet published
    pointer = 0                 # decisions[:pointer] are awaited

    def await_next() -> None:
        """Publish the next decision's early inputs, then await it."""
        nonlocal pointer, scanned, left
        d = decisions[pointer]
        pointer += 1
        done[d] = True
        end = max(scanned, bisect.bisect_right(stamps, times[d]))
        candidates = [j for j in left + stamped[scanned:end] if not done[j]]
        scanned = end
        early = sorted(j for j in candidates if _published_by(records[j], records[d]))
        taken = set(early)
        left = [j for j in candidates if j not in taken]
        for j in early:
            done[j] = True
            steps.append(Step(StepAction.PUBLISH, j, early=True))
        steps.append(Step(StepAction.AWAIT, d))

    def due(d: int, r: ReplayRecord) -> bool:
        """Must decision ``d`` be made before ``r`` is published?"""
        if r.kind == RecordKind.CLOCK and r.stamp_ns is not None and r.stamp_ns > times[d]:
            return True
        v = records[d]
        return bool(v.publish_ns and r.publish_ns and r.publish_ns > v.publish_ns)

    for i, r in enumerate(records):
        if done[i]:
            continue
        if r.kind == RecordKind.DECISION:
            while not done[i]:
                await_next()
            continue
        while pointer < len(decisions) and due(decisions[pointer], r):
            await_next()
        done[i] = True
        steps.append(Step(StepAction.PUBLISH, i))
    while pointer < len(decisions):
        await_next()
    return steps


@dataclass(frozen=True)
class RecordingGap:
    """A decision before which the recording lacks samples of a periodic input: the newest
    sample stamped <= T_d and published by the verdict is ``age_s`` old, more than
    :data:`GAP_PERIODS` sample periods (``period_s``). A planner that waits for such a sample
    cannot decide as recorded (it ends with its input timeout)."""

    tag: str
    stage: int
    topic: str
    decision_time_s: float
    newest_sample_s: float | None
    period_s: float

    def text(self) -> str:
        newest = (f"its newest sample before is {self.newest_sample_s:.4f} s"
                  if self.newest_sample_s is not None else "none before it")
        return (f"{self.tag}/{_STAGE_NAMES.get(self.stage, self.stage)}: the recording lacks "
                f"{self.topic} samples before the decision at {self.decision_time_s:.4f} s "
                f"({newest}; period {1e3 * self.period_s:.1f} ms): lost by the recorder, so "
                "this decision cannot replay as recorded")


GAP_PERIODS = 1.5
"""A periodic input's newest sample more than this many periods before a decision is a gap."""


def recording_gaps(records: Sequence[ReplayRecord], periodic: Sequence[int], topic: str,
                   stages: Sequence[int] = (1,)) -> list[RecordingGap]:
    """Decisions of ``stages`` in ``records`` before which the periodic input (record indices
    ``periodic``, e.g. every /r3/joint_states, which a stage 1 from the measured arm state
    waits for) has a gap (:class:`RecordingGap`). The period is the median spacing of its
    stamps; fewer than 3 samples: no check (empty list)."""
    samples = sorted((records[i].stamp_ns, records[i].publish_ns) for i in periodic
                     if records[i].stamp_ns is not None)
    if len(samples) < 3:
        return []
    spacing = sorted(b[0] - a[0] for a, b in zip(samples, samples[1:], strict=False))
    period = spacing[len(spacing) // 2]
    if period <= 0:
        return []
    out: list[RecordingGap] = []
    for r in records:
        if r.kind != RecordKind.DECISION or r.stamp_ns is None or r.key is None \
                or r.key[1] not in stages:
            continue
        end = bisect.bisect_right(samples, (r.stamp_ns, math.inf))
        newest = next((s for s, p in reversed(samples[max(0, end - 64):end])
                       if not p or not r.publish_ns or p <= r.publish_ns), None)
        if newest is None and end == 0:
            continue   # the stream starts after the decision: not an input it had
        if newest is None or r.stamp_ns - newest > GAP_PERIODS * period:
            out.append(RecordingGap(r.key[0], r.key[1], topic, r.stamp_ns / 1e9,
                                    newest / 1e9 if newest is not None else None,
                                    period / 1e9))
    return out
