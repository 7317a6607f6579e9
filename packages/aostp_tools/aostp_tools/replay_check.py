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
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import asdict, dataclass, field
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
