"""The data of a run report: the MCAP recording and summary.json read into per-bag rows and
joint series (stamps on the cell's clock), and the tables recomputed from them."""

from __future__ import annotations

import json
import math
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from aostp_common.stamps import stamp_to_s
from aostp_common.verdicts import (
    LATE_MANUAL_CAUSES,
    LATE_STAGE1_OUTCOMES,
    MassInformation,
    Stage1Outcome,
    TargetInformation,
    method_name,
)
from aostp_tools.cell_monitor import UNKNOWN_CAUSE, enum_name, outcome_flags

STAGE_NAMES = {0: "stage 0", 1: "stage 1", 2: "return"}
TOPICS = ("/r3/joint_states", "/planner/reference", "/cell/cycle_report", "/estimator/mass",
          "/planner/status", "/cell/bag_event", "/clock")
EXTRA_TOPICS = ("/diagnostics",)
"""Read as well, shown in a table only (not in the coverage table of TOPICS)."""
PICKED, DROPPED = 1, 2                     # BagEvent.PICKED (t_0), BagEvent.DROPPED (t_f)
GAP_FACTOR = 2.5                           # gap > GAP_FACTOR nominal periods breaks the curves
MANUAL = "manual handling"


def get_message(type_name: str) -> Any:
    """The Python class of ``pkg/msg/Type`` (or ``pkg/Type``)."""
    import importlib

    parts = type_name.split("/")
    package, kind, name = (parts[0], "msg", parts[1]) if len(parts) == 2 else parts
    return getattr(importlib.import_module(f"{package}.{kind}"), name)


def read_run(run_dir: Path | str) -> dict[str, list[tuple[float, Any]]]:
    """Deserialized messages per topic as (log time [s], message), in log-time order; a run
    recorded in a namespace (summary.json ``namespace``) under its root-namespace names."""
    from rclpy.serialization import deserialize_message

    from aostp_tools.recording.reader import iter_cell_messages, recording_namespace

    types: dict[str, Any] = {}
    read = (*TOPICS, *EXTRA_TOPICS)
    out: dict[str, list[tuple[float, Any]]] = {t: [] for t in read}
    for m in iter_cell_messages(run_dir, read, recording_namespace(run_dir)):
        cls = types.get(m.type)
        if cls is None:
            cls = types[m.type] = get_message(m.type)
        out[m.topic].append((m.log_time * 1e-9, deserialize_message(m.data, cls)))
    return out


@dataclass
class RunData:
    """A recorded run on one time axis.

    topics: (log time [s], message) per topic; summary: the launcher's summary.json (None if
    absent); clock: (log time, sim time) pairs of /clock [s], shape (2, N); origin: subtracted
    from every time [s] (0 in sim time, so times match the node logs; the first stamp in real
    time).
    """

    topics: dict[str, list[tuple[float, Any]]]
    summary: dict[str, Any] | None
    clock: np.ndarray = field(default_factory=lambda: np.zeros((2, 0)))
    origin: float = 0.0

    @property
    def time_label(self) -> str:
        return ("cell time (sim time) [s]" if self.origin == 0.0
                else "time since the first message [s]")

    def time(self, log_time: float, stamp: Any | None = None) -> float:
        """Cell time [s] of a message: its stamp, or (stamp missing or 0, i.e. sent before the
        clock ran) its log time mapped through /clock."""
        t = stamp_to_s(stamp) if stamp is not None else 0.0
        if t <= 0.0:
            t = (float(np.interp(log_time, self.clock[0], self.clock[1]))
                 if self.clock.shape[1] else log_time)
        return t - self.origin


def load_run(run_dir: Path | str, summary_json: Path | str | None = None) -> RunData:
    """The recording of ``run_dir`` and its summary (``summary_json`` or RUN_DIR/summary.json)."""
    topics = read_run(run_dir)
    path = Path(summary_json) if summary_json else Path(run_dir) / "summary.json"
    summary = json.loads(path.read_text()) if path.is_file() else None
    clock = np.array([[lt for lt, _ in topics["/clock"]],
                      [stamp_to_s(m.clock) for _, m in topics["/clock"]]]).reshape(2, -1)
    run = RunData(topics, summary, clock)
    sim = clock.shape[1] > 0 or bool(summary and summary.get("sim_time"))
    if not sim:
        stamps = [stamp_to_s(m.header.stamp) for tp in TOPICS[:5] for _, m in topics[tp]]
        run.origin = min((s for s in stamps if s > 0.0), default=0.0)
    return run


@dataclass
class JointSeries:
    """Recorded joint states on the cell-time axis with a NaN column at every recording gap.

    t [s] (N,); q [rad], qd [rad/s], qdd [rad/s^2] (finite differences of qd within each
    gap-free segment), tau [N m] (commanded), u = tau / (rho V) [V]: (3, N). period_s: nominal
    sample period [s]; samples: recorded samples; expected: samples a gap-free recording of the
    same span would hold; largest_gap_s [s].
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    tau: np.ndarray
    u: np.ndarray
    period_s: float
    samples: int
    expected: int
    largest_gap_s: float
    stamps: np.ndarray = field(repr=False, default_factory=lambda: np.zeros(0))


def joint_series(run: RunData, tau_per_volt: Any) -> JointSeries | None:
    """The /r3/joint_states of ``run`` by header stamp (duplicates dropped), None if empty."""
    msgs = run.topics["/r3/joint_states"]
    if not msgs:
        return None
    t = np.array([run.time(lt, m.header.stamp) for lt, m in msgs])
    t, idx = np.unique(t, return_index=True)
    rows = [np.array([list(msgs[i][1].position)[:3] for i in idx]).T,
            np.array([list(msgs[i][1].velocity)[:3] for i in idx]).T,
            np.array([list(msgs[i][1].effort)[:3] for i in idx]).T]
    dt = np.diff(t)
    period = float(np.median(dt)) if dt.size else 0.0
    breaks = np.flatnonzero(dt > GAP_FACTOR * period) + 1 if dt.size else np.zeros(0, int)
    qdd = np.full_like(rows[1], np.nan)
    for a, b in zip(np.r_[0, breaks], np.r_[breaks, t.size], strict=True):
        if b - a >= 3:
            qdd[:, a:b] = np.gradient(rows[1][:, a:b], t[a:b], axis=1)
    u = rows[2] / np.asarray(tau_per_volt, dtype=float)[:, None]
    expected = int(round((t[-1] - t[0]) / period)) + 1 if period > 0 else t.size

    def gapped(y: np.ndarray) -> np.ndarray:
        return np.insert(y, breaks, np.nan, axis=-1)

    return JointSeries(gapped(t), gapped(rows[0]), gapped(rows[1]), gapped(qdd),
                       gapped(rows[2]), gapped(u), period, int(t.size), expected,
                       float(dt.max()) if dt.size else 0.0, t)


@dataclass
class BagRow:
    """What the recording holds of one bag; times in cell time [s] (None: not recorded)."""

    number: int
    tag: str
    report: Any | None = None
    estimate: Any | None = None
    estimate_published: float | None = None
    estimate_t1: float | None = None
    picked: float | None = None
    dropped: float | None = None
    refs: dict[int, Any] = field(default_factory=dict)

    @property
    def manual(self) -> bool:
        return bool(self.report is not None and self.report.manual_handling)

    @property
    def moved(self) -> bool:
        return self.report is not None and not self.report.manual_handling

    @property
    def stage1_applied(self) -> bool:
        return self.moved and self.report.stage1_outcome == Stage1Outcome.APPLIED

    @property
    def final_method(self) -> str:
        if self.report is None:
            return "no cycle report"
        return MANUAL if self.manual else method_name(self.report.method)

    @property
    def late(self) -> bool:
        """The system was late for this bag: its CycleReport's ``manual_cause`` or
        ``stage1_outcome`` is one of the late ones (aostp_planner/verdicts.py)."""
        return self.report is not None and (
            int(self.report.manual_cause) in LATE_MANUAL_CAUSES
            or int(self.report.stage1_outcome) in LATE_STAGE1_OUTCOMES)

    def estimate_lateness(self) -> float | None:
        """Publication time of the mass estimate minus the time it refers to (t_1) [s]."""
        if self.estimate_published is None or self.estimate_t1 is None:
            return None
        return self.estimate_published - self.estimate_t1

    def js_coverage(self, js: JointSeries | None) -> float | None:
        """Recorded fraction [1] of the joint-state samples of the loaded motion t_0..t_f."""
        if js is None or self.picked is None or self.dropped is None or js.period_s <= 0:
            return None
        n = np.count_nonzero((js.stamps >= self.picked) & (js.stamps <= self.dropped))
        return min(1.0, n / max(1.0, (self.dropped - self.picked) / js.period_s + 1.0))


def bag_rows(run: RunData) -> list[BagRow]:
    """One row per bag: in summary.json order if present, then in order of first appearance."""
    order = [b["tag"] for b in (run.summary or {}).get("bags", [])]
    rows: dict[str, BagRow] = {}

    def row(tag: str) -> BagRow:
        if tag not in rows:
            rows[tag] = BagRow(0, tag)
        return rows[tag]

    for tag in order:
        row(tag)
    for _, r in run.topics["/cell/cycle_report"]:
        row(r.tag_number).report = r
    for lt, e in run.topics["/estimator/mass"]:
        b = row(e.tag_number)
        b.estimate, b.estimate_published = e, run.time(lt, e.header.stamp)
        b.estimate_t1 = run.time(lt, e.estimate_time)
    for _, m in run.topics["/planner/reference"]:
        if m.tag_number:
            row(m.tag_number).refs[int(m.stage)] = m
    for lt, e in run.topics["/cell/bag_event"]:
        if e.event in (PICKED, DROPPED) and e.tag_number:
            t = run.time(lt, e.stamp)
            setattr(row(e.tag_number), "picked" if e.event == PICKED else "dropped", t)
    for k, b in enumerate(rows.values(), 1):
        b.number = k
    return list(rows.values())


# -- run report: tables ---------------------------------------------------------------------------
def mean_or_nan(values: list[float]) -> float:
    """Mean of the finite values, NaN if there are none."""
    vals = [v for v in values if math.isfinite(v)]
    return sum(vals) / len(vals) if vals else float("nan")


def _agree(a: Any, b: Any) -> str:
    """'yes' / 'NO' when both sides are known, '' when one is not."""
    if a is None or b is None or isinstance(b, str) and b.startswith("not "):
        return ""
    if isinstance(a, int | float) and isinstance(b, int | float):
        return "yes" if math.isclose(float(a), float(b), rel_tol=1e-6, abs_tol=1e-9) else "NO"
    return "yes" if str(a) == str(b) else "NO"


def summary_rows(run: RunData, bags: list[BagRow]) -> list[list[Any]]:
    """(figure, summary.json, recomputed from the recording, agree) rows of the summary table."""
    s = run.summary or {}
    moved = [b for b in bags if b.moved]
    reported = [b for b in bags if b.report is not None]
    methods = Counter(b.final_method for b in moved)
    rows = [
        ("scenario", s.get("scenario"),
         ", ".join(sorted({str(b.report.scenario) for b in reported})) or None),
        ("bags requested", s.get("bags_requested"), "not recorded"),
        ("bags finished (cycle report)", s.get("bags_finished"), len(reported)),
        ("bags lost", len(s["lost_bags"]) if "lost_bags" in s else None,
         sum(b.report is None for b in bags) if run.summary else "not recorded"),
        ("manual handling", s.get("manual_handling"), sum(b.manual for b in bags)),
        ("protective stops", s.get("protective_stops"),
         sum(bool(b.report.protective_stop) for b in reported)),
        ("stage-1 corrections applied", s.get("stage1_applied"),
         sum(b.stage1_applied for b in bags)),
        ("late corrections (no stage-1 reference by t_1)", s.get("late_corrections"),
         sum(bool(b.report.late_correction) for b in reported)),
        ("late (system) bags with a cycle report",
         sum(b["cause"] != UNKNOWN_CAUSE for b in s["late_bags"]) if "late_bags" in s else None,
         sum(b.late for b in bags)),
        ("mean cycle time of the moved bags [s]", s.get("mean_cycle_time_s"),
         mean_or_nan([b.report.cycle_time_s for b in moved])),
        ("mean motion time of the moved bags [s]", s.get("mean_motion_time_s"),
         mean_or_nan([b.report.motion_time_s for b in moved])),
        *((f"mean {label} of the moved bags [s] (cycle budget)",
           (s.get("mean_cycle_budget_s") or {}).get(key),
           # a recording made before the CycleReport had the budget: NaN, "not recorded"
           mean_or_nan([getattr(b.report, key, math.nan) for b in moved]))
          for key, label in _BUDGET_ROWS),
        ("mean control effort of the moved bags [V^2 s]", s.get("mean_control_effort_V2s"),
         mean_or_nan([b.report.control_effort_total for b in moved])),
        ("final planner methods (moved bags)", _counts(s.get("planner_methods")),
         _counts(methods)),
        ("bags per hour (moved bags, cell time span)", s.get("bags_per_hour"),
         "not recomputed"),
        ("wall time [s]", s.get("wall_time_s"), "not recorded"),
        ("nodes died", ", ".join(s.get("nodes_died", [])) or "none" if s else None,
         "not recorded"),
    ]
    return [[name, a, b, _agree(a, b)] for name, a, b in rows]


_BUDGET_ROWS = (("pickup_dwell_s", "pick-up dwell"),
                ("reference_wait_s", "wait for the stage-0 reference"),
                ("drop_dwell_s", "drop dwell"), ("return_wait_s", "wait for the return"),
                ("return_time_s", "return time"))
"""The CycleReport's cycle budget fields besides the motion time (shown in the summary)."""


def _counts(counts: dict[str, int] | None) -> str | None:
    if counts is None:
        return None
    return ", ".join(f"{k} {v}" for k, v in sorted(counts.items())) or "none"


def coverage_rows(run: RunData, js: JointSeries | None, bags: list[BagRow]) -> list[list[Any]]:
    """(topic, messages, first [s], last [s], note) rows: what the recording holds."""
    rows: list[list[Any]] = []
    for topic in TOPICS:
        msgs = run.topics[topic]
        times = [run.time(lt, getattr(getattr(m, "header", None), "stamp", None))
                 if topic != "/clock" else run.time(lt, m.clock) for lt, m in msgs]
        note = ""
        if topic == "/r3/joint_states" and js is not None:
            note = (f"{js.samples} of {js.expected} samples at {1e3 * js.period_s:.3g} ms "
                    f"({100.0 * js.samples / max(1, js.expected):.0f} %); largest gap "
                    f"{js.largest_gap_s:.3g} s")
        rows.append([topic, len(msgs), min(times) if times else None,
                     max(times) if times else None, note or ("none recorded" if not msgs else "")])
    cov = [(b.number, c) for b in bags if b.moved and (c := b.js_coverage(js)) is not None]
    if cov:
        worst = min(cov, key=lambda x: x[1])
        rows.append(["joint states of the loaded motions", len(cov), None, None,
                     f"median {100 * float(np.median([c for _, c in cov])):.0f} % of the samples;"
                     f" worst bag {worst[0]}: {100 * worst[1]:.0f} %"])
    unseen = [str(b.number) for b in bags if b.moved and (b.picked is None or b.dropped is None)]
    if unseen:
        rows.append(["motions without PICKED/DROPPED event", len(unseen), None, None,
                     "bag " + ", ".join(unseen) + " (before the recording started or lost)"])
    return rows


def cycle_rows(bags: list[BagRow], js: JointSeries | None) -> list[list[Any]]:
    """One row per bag for the cycle table."""
    rows = []
    for b in bags:
        r, e = b.report, b.estimate
        cov = b.js_coverage(js)
        est = ("none" if e is None else f"{e.mean_kg:.3f} ± {e.standard_error_kg:.3f}"
               + ("" if e.valid else " (invalid)"))
        late = b.estimate_lateness()
        rows.append([b.number, b.tag, None if r is None else r.true_mass_kg, est,
                     None if late is None else f"{late:+.3f}",
                     None if r is None or b.manual else r.known_mass_mean_kg, b.final_method,
                     None if r is None else b.stage1_applied,
                     None if r is None else bool(r.late_correction),
                     None if not b.moved else r.motion_time_s,
                     None if not b.moved else r.cycle_time_s,
                     None if not b.moved else r.control_effort_total,
                     None if not b.moved else r.peak_torque_ratio,
                     None if cov is None else f"{100 * cov:.0f}",
                     "" if r is None else "; ".join(r.anomalies),
                     "" if r is None else ", ".join(outcome_flags(r))
                     + (" (system late)" if b.late else "")])
    return rows


CYCLE_HEADER = ["bag", "tag", "true mass [kg]", "estimate at t_1 ± SE [kg]",
                "estimate published - t_1 [s]", "planned mean [kg]", "final method",
                "stage 1 applied", "late", "motion [s]", "cycle [s]", "effort [V^2 s]",
                "peak tau ratio [1]", "joint states in motion [%]", "anomalies",
                "manual cause / stage-1 outcome"]


def decision_rows(bags: list[BagRow]) -> list[list[Any]]:
    """One row per bag: what the planner knew for its stage-0 answer and for the final
    trajectory (CycleReport's typed fields), the stage-0 wall latency [ms], the final method
    and the stage-1 outcome."""
    rows = []
    for b in bags:
        r = b.report
        if r is None:
            rows.append([b.number, b.tag, None, None, None, None, b.final_method, None, ""])
            continue
        latency = float(r.stage0_latency_s)
        rows.append([b.number, b.tag, enum_name(MassInformation, r.stage0_mass_information),
                     f"{1e3 * latency:.2f}" if math.isfinite(latency) else None,
                     None if b.manual else enum_name(MassInformation, r.mass_information),
                     None if b.manual else enum_name(TargetInformation, r.target_information),
                     b.final_method,
                     None if b.manual else enum_name(Stage1Outcome, r.stage1_outcome),
                     r.knowledge])
    return rows


DECISION_HEADER = ["bag", "tag", "stage-0 mass information", "stage-0 latency [ms]",
                   "final mass information", "final target information", "final method",
                   "stage-1 outcome", "knowledge"]


# -- run report: figures --------------------------------------------------------------------------


DIAGNOSTICS_HEADER = ["status", "periodic", "events", "worst level", "last periodic status",
                      "its values"]
LEVEL_NAMES = {0: "OK", 1: "WARN", 2: "ERROR", 3: "STALE"}


def diagnostics_rows(run: RunData) -> list[list[Any]]:
    """One row per /diagnostics status name: periodic statuses (value ``periodic`` = "true",
    DiagnosticsPublisher.start_periodic) and event statuses counted, the worst level of
    either, the last periodic message and its key values (``key=value``, the marker left out).
    Names in order of first appearance; an empty list without /diagnostics. A run in a
    namespace (summary ``namespace``) shows only its own nodes' statuses (named ``NS/node``,
    aostp_common.diagnostics.status_name): /diagnostics is global, other cells' are on it too."""
    rows: dict[str, list[Any]] = {}
    worst: dict[str, int] = {}
    ns = str((run.summary or {}).get("namespace") or "/").strip("/")
    for _lt, array in run.topics.get("/diagnostics", []):
        for st in array.status:
            if ns and not st.name.startswith(ns + "/"):
                continue
            values = {kv.key: kv.value for kv in st.values}
            row = rows.setdefault(st.name, [st.name, 0, 0, "", "", ""])
            level = st.level[0] if isinstance(st.level, bytes) else int(st.level)
            worst[st.name] = max(worst.get(st.name, 0), level)
            if values.pop("periodic", None) == "true":
                row[1] += 1
                row[4] = st.message
                row[5] = ", ".join(f"{k}={v}" for k, v in values.items())
            else:
                row[2] += 1
    for name, row in rows.items():
        row[3] = LEVEL_NAMES.get(worst[name], str(worst[name]))
    return list(rows.values())
