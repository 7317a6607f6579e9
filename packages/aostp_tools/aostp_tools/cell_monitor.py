"""What the launcher hears and says about a cell run: the typed verdicts and cycle reports per
bag, the live line, the late bags and their excuses, deadline misses, latency tables and the
summary lines (pure bookkeeping; docs/lockstep.md for the verdicts, aostp_tools/launcher.py for
the run)."""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, field
from enum import IntEnum
from typing import Any

from aostp_common.scenarios import SCENARIOS
from aostp_common.stamps import stamp_to_s
from aostp_common.verdicts import (
    LATE_MANUAL_CAUSES,
    LATE_STAGE1_OUTCOMES,
    Cause,
    ManualCause,
    MassInformation,
    NodeState,
    Stage1Outcome,
    TargetInformation,
    Verdict,
    method_name,
)

#: Cause name of a bag that went to manual handling by a BagEvent without a CycleReport.
UNKNOWN_CAUSE = "UNKNOWN"

#: ``SplineTrajectory.STAGE_0`` / ``STAGE_1`` (packages/aostp_msgs_py/msg/SplineTrajectory.msg).
STAGE_0, STAGE_1 = 0, 1
#: ``BagEvent`` constants (packages/aostp_msgs_py/msg/BagEvent.msg), without importing ROS.
AT_PICKUP, PICKED, MANUAL_HANDLING = 0, 1, 3
#: Prefix of a late stage-1 outcome's name in ``late_bags`` (the CycleReport constant's).
STAGE1_PREFIX = "STAGE1_"



#: Late bags named in the one-line failure reason; the summary lists all of them.
LATE_LISTED = 5


MS_PER_S = 1e3


S_PER_H = 3600.0


def enum_name(enum: type[IntEnum], value: int) -> str:
    """Name of ``value`` in ``enum`` (aostp_planner/verdicts.py); the number itself if unknown."""
    try:
        return enum(int(value)).name
    except ValueError:
        return str(value)


@dataclass(frozen=True)
class VerdictLine:
    """One planner decision (a ``PlannerVerdict``): typed fields, wall times in ms."""

    stage: int
    verdict: str                  # Verdict name
    cause: str                    # Cause name
    method: str                   # Method name (method_name)
    wall_latency_ms: float | None
    wall_budget_ms: float | None  # None: the decision had no real-time budget
    deadline_missed: bool
    mass_information: str = MassInformation.PRIOR.name       # MassInformation name
    target_information: str = TargetInformation.NOMINAL.name  # TargetInformation name

    def as_dict(self) -> dict[str, Any]:
        return {"stage": self.stage, "verdict": self.verdict, "cause": self.cause,
                "method": self.method, "wall_latency_ms": self.wall_latency_ms,
                "wall_budget_ms": self.wall_budget_ms, "deadline_missed": self.deadline_missed,
                "mass_information": self.mass_information,
                "target_information": self.target_information}


@dataclass
class BagLine:
    tag: str
    report: Any | None = None
    manual_reason: str = ""
    reports: int = 0              # CycleReports received (exactly one expected)
    manual_events: int = 0


def _finite_ms(seconds: float) -> float | None:
    value = float(seconds)
    return MS_PER_S * value if math.isfinite(value) else None


@dataclass
class Monitor:
    """What the launcher saw on the cell's topics (typed fields only; the ``take_*`` methods
    are the subscriptions' pure halves, so tests feed them plain objects)."""

    bsm_tags: list[str] = field(default_factory=list)
    bags: dict[str, BagLine] = field(default_factory=dict)
    order: list[str] = field(default_factory=list)
    status: Any | None = None
    planner_ready: bool = False
    bsms_planned: int = 0
    first_pickup_s: float | None = None
    last_end_s: float | None = None
    picked: int = 0
    latencies: dict[str, list[float]] = field(default_factory=dict)   # method -> wall ms
    deadline_misses: Counter[tuple[str, int]] = field(default_factory=Counter)  # (method, stage)
    missed: list[dict[str, Any]] = field(default_factory=list)   # one item per missed decision
    no_correction: set[str] = field(default_factory=set)   # tags with a stage-1 fallback
    # tags whose stage-1 NO_CORRECTION is the normal answer (cause NONE: nothing new at t_1)
    nothing_new: set[str] = field(default_factory=set)
    verdicts: dict[str, list[VerdictLine]] = field(default_factory=dict)  # tag -> decisions
    verdict_keys: set[tuple] = field(default_factory=set)  # seen decisions (re-sends ignored)

    @property
    def finished(self) -> list[str]:
        return [t for t in self.order if self.bags[t].report is not None
                or self.bags[t].manual_reason]

    def bag(self, tag: str) -> BagLine:
        """The line of ``tag`` (created in order of first appearance)."""
        if tag not in self.bags:
            self.bags[tag] = BagLine(tag)
            self.order.append(tag)
        return self.bags[tag]

    def take_bsm(self, msg: Any) -> None:
        if msg.tag_number and msg.tag_number not in self.bsm_tags:
            self.bsm_tags.append(msg.tag_number)

    def take_event(self, msg: Any) -> bool:
        """One BagEvent; True if it finished its bag (MANUAL_HANDLING before any report)."""
        b = self.bag(msg.tag_number)
        if msg.event == AT_PICKUP:
            self._cell_started_at(stamp_to_s(msg.stamp))
        if msg.event == PICKED:
            self.picked += 1
        if msg.event != MANUAL_HANDLING:
            return False
        b.manual_events += 1
        if b.report is not None or b.manual_reason:
            return False
        b.manual_reason = msg.reason or "manual handling"
        self.last_end_s = stamp_to_s(msg.stamp)
        return True

    def take_report(self, msg: Any) -> bool:
        """One CycleReport; True if it is the first record of its bag."""
        b = self.bag(msg.tag_number)
        first = b.report is None and not b.manual_reason
        b.report = msg
        b.reports += 1
        self.last_end_s = stamp_to_s(msg.header.stamp)
        # the report's own cycle began at its AT_PICKUP: the span does not depend on having
        # heard the first (volatile) AT_PICKUP, which a monitor that joined late misses
        self._cell_started_at(self.last_end_s - float(msg.cycle_time_s))
        return first

    def _cell_started_at(self, t: float) -> None:
        """The cell time span starts at the earliest AT_PICKUP seen or implied [s]."""
        if math.isfinite(t) and (self.first_pickup_s is None or t < self.first_pickup_s):
            self.first_pickup_s = t

    def take_status(self, msg: Any) -> None:
        self.status = msg
        self.planner_ready = self.planner_ready or msg.mode != "starting"
        self.bsms_planned = max(self.bsms_planned, int(msg.bsms_planned))

    def take_ready(self, msg: Any, planner_name: str) -> None:
        """One NodeReady: the planner is ready once it announced READY."""
        if msg.node_name == planner_name and msg.state == NodeState.READY:
            self.planner_ready = True

    def take_verdict(self, msg: Any) -> bool:
        """One PlannerVerdict; True if it is a new decision (a re-sent one is ignored).

        A refused /planner/plan request (empty tag) is no bag's decision and is not counted.
        A verdict does not make a bag line (bag numbers follow the BagEvents: scenarios 1 and
        3 plan a bag before it reaches the pick-up).
        """
        if not msg.tag_number:
            return False
        key = (msg.tag_number, int(msg.stage), int(msg.verdict), int(msg.cause),
               int(msg.method), int(msg.trajectory_id), float(msg.wall_latency_s),
               bool(msg.deadline_missed))
        if key in self.verdict_keys:
            return False
        self.verdict_keys.add(key)
        line = VerdictLine(int(msg.stage), enum_name(Verdict, msg.verdict),
                           enum_name(Cause, msg.cause), method_name(msg.method),
                           _finite_ms(msg.wall_latency_s), _finite_ms(msg.wall_budget_s),
                           bool(msg.deadline_missed),
                           enum_name(MassInformation, msg.mass_information),
                           enum_name(TargetInformation, msg.target_information))
        self.verdicts.setdefault(msg.tag_number, []).append(line)
        if line.stage == STAGE_1 and msg.verdict == Verdict.NO_CORRECTION:
            (self.nothing_new if int(msg.cause) == Cause.NONE
             else self.no_correction).add(msg.tag_number)
        if int(msg.cause) == Cause.INPUT_MISSING:
            # its wall time is the wait for an input that never came (a fault), not planning
            return True
        if line.wall_latency_ms is not None:
            self.latencies.setdefault(line.method, []).append(line.wall_latency_ms)
        if line.deadline_missed:
            self.deadline_misses[(line.method, line.stage)] += 1
            self.missed.append({"tag": msg.tag_number, **line.as_dict()})
        return True


def late_cause(b: BagLine) -> str | None:
    """Why bag ``b`` went wrong because the *system* was late (a cause name), else None.

    A CycleReport with ``manual_cause`` in LATE_MANUAL_CAUSES or ``stage1_outcome`` in
    LATE_STAGE1_OUTCOMES (aostp_planner/verdicts.py); a MANUAL_HANDLING event without a
    report (cause unknown). Outcomes the inputs call for (OVER_LIMIT, PROTECTIVE_STOP,
    NO_CORRECTION, enforced DEADLINE_MISSED ...) are not late.
    """
    r = b.report
    if r is None:
        return UNKNOWN_CAUSE if b.manual_reason else None
    if int(r.manual_cause) in LATE_MANUAL_CAUSES:
        return enum_name(ManualCause, r.manual_cause)
    if int(r.stage1_outcome) in LATE_STAGE1_OUTCOMES:
        return STAGE1_PREFIX + enum_name(Stage1Outcome, r.stage1_outcome)
    return None


def outcome_flags(r: Any) -> list[str]:
    """``manual_cause`` and ``stage1_outcome`` names of a CycleReport when they say more than
    NONE / APPLIED (for the live line)."""
    flags = []
    if int(r.manual_cause) != ManualCause.NONE:
        flags.append(f"manual_cause {enum_name(ManualCause, r.manual_cause)}")
    if int(r.stage1_outcome) not in (Stage1Outcome.NONE, Stage1Outcome.APPLIED):
        flags.append(f"stage1_outcome {enum_name(Stage1Outcome, r.stage1_outcome)}")
    return flags


def live_line(r: Any, n: int, bags: int) -> str:
    """The line printed for the n-th finished of ``bags`` bags from its CycleReport ``r``."""
    flags = []
    if r.manual_handling:
        flags.append("MANUAL")
    if r.protective_stop:
        flags.append("STOP")
    if r.late_correction:
        flags.append("late")
    flags += outcome_flags(r)
    flags += list(r.anomalies)
    return (f"bag {n:3d}/{bags} {r.tag_number}: m {r.true_mass_kg:6.2f} kg, "
            f"knew {r.knowledge or '?'} ({r.known_mass_mean_kg:.2f}/"
            f"{r.known_mass_stddev_kg:.2f} kg), {method_name(r.method)}, "
            f"motion {r.motion_time_s:.3f} s, cycle {r.cycle_time_s:.3f} s, effort "
            f"{r.control_effort_total:.3g} V^2 s" + (f" [{'; '.join(flags)}]" if flags else ""))


def late_bags(m: Monitor) -> list[dict[str, str]]:
    """``[{"tag", "cause"}]`` of the bags that were late because of the system, in order."""
    out = []
    for tag in m.order:
        cause = late_cause(m.bags[tag])
        if cause is not None:
            out.append({"tag": tag, "cause": cause})
    return out


def judge_run(code: int, reason: str, late: list[dict[str, str]], excuse: str
              ) -> tuple[int, str]:
    """(exit code, failure) of a run: late bags fail an otherwise good run, unless ``excuse``
    (an injected kill fault, a node that died) explains them. An earlier failure stands."""
    if code != 0 or not late or excuse:
        return code, reason
    named = ", ".join(f"{b['tag']} {b['cause']}" for b in late[:LATE_LISTED])
    more = f", +{len(late) - LATE_LISTED} more" if len(late) > LATE_LISTED else ""
    return 1, f"{len(late)} bag(s) late: {named}{more}"


def deadline_summary(m: Monitor, enforced: bool) -> dict[str, Any]:
    """Decisions that would have missed their real-time deadline: total, per method, per
    stage; with ``enforced`` also their consequences counted from the CycleReports."""
    reports = [m.bags[t].report for t in m.order if m.bags[t].report is not None]
    by_method: Counter[str] = Counter()
    by_stage: Counter[str] = Counter()
    for (method, stage), n in m.deadline_misses.items():
        by_method[method] += n
        by_stage[f"stage {stage}"] += n
    return {
        "total": sum(m.deadline_misses.values()),
        "by_method": dict(sorted(by_method.items())),
        "by_stage": dict(sorted(by_stage.items())),
        "missed": list(m.missed),
        "enforced": enforced,
        "manual_handling": sum(int(r.manual_cause) == ManualCause.DEADLINE_MISSED
                               for r in reports),
        "kept_stage0": sum(int(r.stage1_outcome) == Stage1Outcome.DEADLINE_MISSED
                           for r in reports),
    }


def bags_per_hour(moved: int, span_s: float | None) -> float | None:
    """Throughput [bags/h]: ``moved`` bags over the cell time span ``span_s`` [s]."""
    return S_PER_H * moved / span_s if span_s and span_s > 0 else None


CYCLE_PHASES = ("pickup_dwell_s", "reference_wait_s", "motion_time_s", "drop_dwell_s",
                "return_wait_s", "return_time_s")
"""The CycleReport fields that add up to cycle_time_s, in the order of the cycle."""
_PHASE_LABELS = ("pickup", "wait", "motion", "drop", "return wait", "return")


def cycle_budget(reports: list[Any], span_s: float | None) -> dict[str, float] | None:
    """Mean time per phase [s] of the moved bags' CycleReports (objects or dicts with the
    :data:`CYCLE_PHASES` fields), and ``idle_s``: the cell time per moved bag outside their
    cycles (span / moved - mean cycle: gaps between bags, manual bags), so that
    bags/h = 3600 / (sum of the phases + idle_s). None without reports."""
    if not reports:
        return None

    def get(r: Any, key: str) -> float:
        return float(r[key] if isinstance(r, dict) else getattr(r, key))

    n = len(reports)
    out = {k: sum(get(r, k) for r in reports) / n for k in CYCLE_PHASES}
    mean_cycle = sum(get(r, "cycle_time_s") for r in reports) / n
    out["idle_s"] = span_s / n - mean_cycle if span_s and span_s > 0 else math.nan
    return out


def cycle_budget_text(budget: dict[str, float] | None) -> str:
    """'pickup 1.250 + wait 0.000 + motion 1.330 + ... s (+ idle 0.002 s)', or '-'."""
    if not budget:
        return "-"
    text = " + ".join(f"{label} {budget[k]:.3f}" for label, k in zip(_PHASE_LABELS,
                                                                     CYCLE_PHASES, strict=True))
    idle = budget.get("idle_s", math.nan)
    return f"{text} s" + (f" (+ idle {idle:.3f} s)" if math.isfinite(idle) else "")


def latency_table(latencies: dict[str, list[float]]) -> dict[str, dict[str, Any]]:
    """Per method: n, p50, p99, max and the samples [ms]."""
    return {k: {"n": len(v), "p50": _percentile(v, 50), "p99": _percentile(v, 99),
                "max": max(v), "samples": list(v)} for k, v in sorted(latencies.items()) if v}


def summary_lines(s: dict[str, Any]) -> list[str]:
    """The printed table of a run's summary; the last line is ``cell: OK`` or
    ``cell: FAILED (<failure>)``."""

    def fmt(v: Any, unit: str = "", digits: int = 3) -> str:
        return "-" if v is None else f"{v:.{digits}f}{unit}"

    def counts(d: dict[str, int]) -> str:
        return ", ".join(f"{k} {v}" for k, v in d.items())

    p = s["planner"] or {}
    late = s["late_bags"]
    dm = s["deadline_misses"]
    rows = [
        ("scenario", str(s["scenario"])),
        ("bags finished", f"{s['bags_finished']}/{s['bags_requested']}"),
        ("bags/h (moved bags, cell time span)", fmt(s["bags_per_hour"], "", 0)),
        ("mean cycle time", fmt(s["mean_cycle_time_s"], " s")),
        ("mean motion time", fmt(s["mean_motion_time_s"], " s")),
        ("mean cycle budget", cycle_budget_text(s.get("mean_cycle_budget_s"))),
        ("mean control effort", fmt(s["mean_control_effort_V2s"], " V^2 s")),
        ("planner methods", counts(s["planner_methods"]) or "-"),
        ("planner latency p50/p99",
         f"{fmt(p.get('latency_p50_s') and MS_PER_S * p['latency_p50_s'], ' ms', 2)} / "
         f"{fmt(p.get('latency_p99_s') and MS_PER_S * p['latency_p99_s'], ' ms', 2)}"),
        *((f"planner wall latency {k}",
           f"p50 {fmt(v['p50'], ' ms', 2)}, p99 {fmt(v['p99'], ' ms', 2)}, max "
           f"{fmt(v['max'], ' ms', 2)} (n {v['n']})")
          for k, v in s["planner_wall_latency_by_method_ms"].items()),
        ("planner lookups/solves/fallbacks",
         f"{p.get('lookups', '-')}/{p.get('solves', '-')}/{p.get('fallbacks', '-')}"),
        ("deadline misses (would have missed the real-time deadline)",
         f"{dm['total']}" + (f" ({counts(dm['by_method'])})" if dm["total"] else "")),
    ]
    if dm["enforced"]:
        rows.append(("deadline consequences (enforced)",
                     f"manual handling {dm['manual_handling']}, kept stage 0 "
                     f"{dm['kept_stage0']}"))
    rows += [
        ("late corrections", str(s["late_corrections"])),
        ("no correction (principle 2 / keep stage 0)", str(s["no_correction"])),
        *([("no correction needed (nothing new at t_1)", str(s["nothing_new_at_t1"]))]
          if s.get("nothing_new_at_t1") else []),
        ("stage-1 corrections applied", str(s["stage1_applied"])),
        ("faults injected", str(s["faults"]["total"])),
        ("restarts", counts(s["restarts"]) or "0"),
        ("protective stops", str(s["protective_stops"])),
        ("manual handling", str(s["manual_handling"])),
        ("late (system)", (f"{len(late)}: " + ", ".join(f"{b['tag']} {b['cause']}"
                                                          for b in late)
                           + (f" (excused: {s['late_excused_by']})"
                              if s.get("late_excused_by") else "")) if late else "0"),
        ("anomalies", str(len(s["anomalies"]))),
        ("lost bags", ", ".join(s["lost_bags"]) or "0"),
        ("nodes died", ", ".join(s["nodes_died"]) or "0"),
        ("teardown hangs at shutdown", ", ".join(s.get("teardown_hangs", [])) or "0"),
        ("wall time", fmt(s["wall_time_s"], " s", 1)),
    ]
    width = max(len(k) for k, _ in rows)
    rule = "-" * (width + 40)
    verdict = "OK" if s["exit_code"] == 0 else f"FAILED ({s['failure']})"
    spec = SCENARIOS.get(s["scenario"])
    cases = information_lines(s.get("information_cases") or []) \
        if spec is not None and spec.per_bag else []
    return [rule, *(f"{k:<{width}}  {v}" for k, v in rows), *cases, rule, f"cell: {verdict}"]


def information_cases(bags: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per information case of the summary's per-bag records (``_report_dict``): the stage-0
    mass information x the final trajectory's target information, in order of first
    appearance - bags (with a CycleReport), moved, manual, methods of the moved bags, mean
    motion time [s] and control effort [V^2 s] of the moved bags, the planner's stage-0
    latency p50/max [ms] and the stage-1 outcomes. Bags without a report are not counted."""
    cases: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for b in bags:
        if b.get("report"):
            key = (b.get("stage0_mass_information", MassInformation.PRIOR.name),
                   b.get("target_information", TargetInformation.NOMINAL.name))
            cases.setdefault(key, []).append(b)

    def mean(values: list[float]) -> float | None:
        vals = [v for v in values if v is not None and math.isfinite(v)]
        return sum(vals) / len(vals) if vals else None

    out = []
    for (mass, target), group in cases.items():
        moved = [b for b in group if not b["manual_handling"]]
        latency = [b["stage0_latency_ms"] for b in group
                   if b.get("stage0_latency_ms") is not None]
        out.append({
            "stage0_mass_information": mass, "target_information": target,
            "bags": len(group), "moved": len(moved), "manual": len(group) - len(moved),
            "methods": dict(Counter(b["method"] for b in moved)),
            "mean_motion_time_s": mean([b["motion_time_s"] for b in moved]),
            "mean_control_effort_V2s": mean([b["control_effort_total"] for b in moved]),
            "stage0_latency_p50_ms": _percentile(latency, 50),
            "stage0_latency_max_ms": max(latency) if latency else None,
            "stage1_outcomes": dict(Counter(b["stage1_outcome"] for b in moved)),
        })
    return out


def information_lines(cases: list[dict[str, Any]]) -> list[str]:
    """The printed table of :func:`information_cases` (empty list for no cases)."""
    if not cases:
        return []

    def fmt(v: Any, digits: int) -> str:
        return "-" if v is None else f"{v:.{digits}f}"

    def counts(d: dict[str, int]) -> str:
        return ", ".join(f"{k} {v}" for k, v in d.items()) or "-"

    header = ["stage-0 mass x target", "bags", "moved", "methods", "motion [s]",
              "effort [V^2 s]", "stage-0 latency p50/max [ms]", "stage-1 outcomes"]
    rows = [[f"{c['stage0_mass_information']} x {c['target_information']}", str(c["bags"]),
             str(c["moved"]), counts(c["methods"]), fmt(c["mean_motion_time_s"], 3),
             fmt(c["mean_control_effort_V2s"], 4),
             f"{fmt(c['stage0_latency_p50_ms'], 2)} / {fmt(c['stage0_latency_max_ms'], 2)}",
             counts(c["stage1_outcomes"])] for c in cases]
    widths = [max(len(r[i]) for r in [header, *rows]) for i in range(len(header))]
    return ["per information case:"] + ["  " + "  ".join(
        cell.ljust(w) for cell, w in zip(r, widths, strict=True)).rstrip()
        for r in [header, *rows]]


def _percentile(values: list[float], q: float) -> float | None:
    if not values:
        return None
    import numpy as np

    return float(np.percentile(values, q))


def _report_dict(b: BagLine, verdicts: list[VerdictLine]) -> dict[str, Any]:
    """The per-bag record of the summary JSON: its CycleReport (cause and stage-1 outcome by
    name), the planner's decisions for it and, if it was late, why."""
    r = b.report
    typed = {"late_cause": late_cause(b), "verdicts": [v.as_dict() for v in verdicts]}
    if r is None:
        return {"tag": b.tag, "manual_handling": bool(b.manual_reason),
                "manual_reason": b.manual_reason, "report": False, "manual_cause": None,
                "stage1_outcome": None, **typed}
    return {
        "tag": b.tag, "report": True, "true_mass_kg": r.true_mass_kg,
        "known_mass_mean_kg": r.known_mass_mean_kg,
        "known_mass_stddev_kg": r.known_mass_stddev_kg, "knowledge": r.knowledge,
        "mass_information": enum_name(MassInformation, r.mass_information),
        "target_information": enum_name(TargetInformation, r.target_information),
        "stage0_mass_information": enum_name(MassInformation, r.stage0_mass_information),
        "stage0_latency_ms": _finite_ms(r.stage0_latency_s),
        "method": method_name(r.method), "motion_time_s": r.motion_time_s,
        "cycle_time_s": r.cycle_time_s, **{k: getattr(r, k) for k in CYCLE_PHASES
                                           if k != "motion_time_s"},
        "control_effort": list(r.control_effort),
        "control_effort_total": r.control_effort_total,
        "final_position_error_rad": list(r.final_position_error_rad),
        "peak_torque_ratio": r.peak_torque_ratio, "late_correction": r.late_correction,
        "protective_stop": r.protective_stop, "manual_handling": r.manual_handling,
        "manual_cause": enum_name(ManualCause, r.manual_cause),
        "stage1_outcome": enum_name(Stage1Outcome, r.stage1_outcome),
        "anomalies": list(r.anomalies), **typed,
    }


def _clean(v: Any) -> Any:
    """JSON-safe copy: NaN/inf -> None."""
    if isinstance(v, float):
        return v if math.isfinite(v) else None
    if isinstance(v, dict):
        return {str(k): _clean(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_clean(x) for x in v]
    return v
