"""``aostp report RUN_DIR`` and ``aostp report --study NAME``: PNG plots and one HTML page.

The run report reads the MCAP recording of ``aostp cell --record DIR`` (topics
/r3/joint_states, /planner/reference, /cell/cycle_report, /estimator/mass, /planner/status,
/cell/bag_event, /clock) and the run's ``DIR/summary.json``, and shows: a summary table (the
launcher's figures next to the same figures recomputed from the recording); what the recording
covers (joint-state samples and gaps); joint angles, velocities and accelerations against their
limits; torques and voltages against their limits; the 3-D tool path; beta(s) of every
reference; planner methods and latencies; cycle and motion times per bag; control effort per
joint over the run; the mass estimates at t_1 against the true masses and their publication
time against t_1; and, with ``--bench JSON``, the benchmark and peer tables.

Every time axis is the cell's clock: the messages' header stamps (sim time with
``--sim-time``), never the recorder's reception (log) time, which bunches the samples that a
busy subscriber receives late. Gaps in the recorded joint states break the curves instead of
being bridged by straight lines. Everything goes to ``OUT/*.png`` and ``OUT/index.html``
(images embedded as base64 data URIs, so the page is self-contained).
"""

from __future__ import annotations

import base64
import html
import io
import json
import math
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

METHOD_NAMES = {0: "ORDER0", 1: "ORDER1", 2: "SOLVE", 3: "FALLBACK_KEEP_PREVIOUS",
                4: "FALLBACK_REFERENCE", 5: "NEIGHBOUR", 6: "APPROXIMATE_IN_SINGULARITY",
                7: "CACHED_SOLVE"}
STAGE_NAMES = {0: "stage 0", 1: "stage 1", 2: "return"}
TOPICS = ("/r3/joint_states", "/planner/reference", "/cell/cycle_report", "/estimator/mass",
          "/planner/status", "/cell/bag_event", "/clock")
PICKED, DROPPED = 1, 2                     # BagEvent.PICKED (t_0), BagEvent.DROPPED (t_f)
STAGE1_KNOWLEDGE = ("estimate at t_1", "vision correction at t_1")
GAP_FACTOR = 2.5                           # gap > GAP_FACTOR nominal periods breaks the curves
JOINT_COLOURS = ("tab:blue", "tab:orange", "tab:green")
MANUAL = "manual handling"


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams.update({"font.size": 10, "axes.titlesize": 11, "axes.labelsize": 10,
                         "legend.fontsize": 8.5, "xtick.labelsize": 9, "ytick.labelsize": 9})
    return plt


def _stamp(t: Any) -> float:
    return float(t.sec) + 1e-9 * float(t.nanosec)


def get_message(type_name: str) -> Any:
    """The Python class of ``pkg/msg/Type`` (or ``pkg/Type``)."""
    import importlib

    parts = type_name.split("/")
    package, kind, name = (parts[0], "msg", parts[1]) if len(parts) == 2 else parts
    return getattr(importlib.import_module(f"{package}.{kind}"), name)


def read_run(run_dir: Path | str) -> dict[str, list[tuple[float, Any]]]:
    """Deserialized messages per topic as (log time [s], message), in log-time order."""
    from rclpy.serialization import deserialize_message

    from baggage_cell_sim.mcap_format import iter_bag_messages

    types: dict[str, Any] = {}
    out: dict[str, list[tuple[float, Any]]] = {t: [] for t in TOPICS}
    for m in iter_bag_messages(run_dir, TOPICS):
        cls = types.get(m.type)
        if cls is None:
            cls = types[m.type] = get_message(m.type)
        out[m.topic].append((m.log_time * 1e-9, deserialize_message(m.data, cls)))
    return out


class Page:
    """Figures and tables collected for one HTML page."""

    def __init__(self, title: str, out_dir: Path) -> None:
        self.title = title
        self.out = Path(out_dir)
        self.out.mkdir(parents=True, exist_ok=True)
        self.items: list[tuple[str, str, str]] = []  # (kind, title, payload)

    def figure(self, fig: Any, name: str, caption: str, note: str = "") -> None:
        """Save ``fig`` as OUT/name.png and embed it; ``note``: a sentence under the image."""
        plt = _plt()
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=100, bbox_inches="tight")
        plt.close(fig)
        data = buf.getvalue()
        (self.out / f"{name}.png").write_bytes(data)
        self.items.append(("img", caption, base64.b64encode(data).decode("ascii")))
        if note:
            self.items.append(("note", "", f"<p class='note'>{html.escape(note)}</p>"))

    def table(self, caption: str, header: list[str], rows: list[list[Any]],
              html_id: str = "") -> None:
        head = "".join(f"<th>{html.escape(str(h))}</th>" for h in header)
        body = "".join("<tr>" + "".join(f"<td>{html.escape(_cell(c))}</td>" for c in r)
                       + "</tr>" for r in rows)
        ident = f" id='{html.escape(html_id)}'" if html_id else ""
        self.items.append(("table", caption, f"<table{ident}><tr>{head}</tr>{body}</table>"))

    def text(self, caption: str, text: str) -> None:
        self.items.append(("pre", caption, f"<pre>{html.escape(text)}</pre>"))

    def paragraph(self, text: str) -> None:
        """A plain paragraph under the previous item (no heading)."""
        self.items.append(("note", "", f"<p class='note'>{html.escape(text)}</p>"))

    def write(self) -> Path:
        parts = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>"
                 f"{html.escape(self.title)}</title><style>body{{font-family:sans-serif;"
                 "margin:1em 2em;background:#fff}img{max-width:100%;border:1px solid #ccc}"
                 "table{border-collapse:collapse}td,th{border:1px solid #999;padding:2px 6px;"
                 "font-size:13px}h2{margin-top:1.5em}p.note{max-width:75em;color:#333;"
                 "font-size:14px}</style></head><body>",
                 f"<h1>{html.escape(self.title)}</h1>"]
        for kind, caption, payload in self.items:
            if caption:
                parts.append(f"<h2>{html.escape(caption)}</h2>")
            if kind == "img":
                parts.append(f"<img alt='{html.escape(caption)}' "
                             f"src='data:image/png;base64,{payload}'>")
            else:
                parts.append(payload)
        parts.append("</body></html>")
        path = self.out / "index.html"
        path.write_text("\n".join(parts), encoding="utf-8")
        return path


def _cell(c: Any) -> str:
    if isinstance(c, bool):
        return "yes" if c else "no"
    if isinstance(c, float):
        return "n/a" if math.isnan(c) else f"{c:.4g}"
    return "" if c is None else str(c)


# -- run data -------------------------------------------------------------------------------------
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
        t = _stamp(stamp) if stamp is not None else 0.0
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
                      [_stamp(m.clock) for _, m in topics["/clock"]]]).reshape(2, -1)
    run = RunData(topics, summary, clock)
    sim = clock.shape[1] > 0 or bool(summary and summary.get("sim_time"))
    if not sim:
        stamps = [_stamp(m.header.stamp) for tp in TOPICS[:5] for _, m in topics[tp]]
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
        return self.moved and self.report.knowledge in STAGE1_KNOWLEDGE

    @property
    def final_method(self) -> str:
        if self.report is None:
            return "no cycle report"
        return MANUAL if self.manual else METHOD_NAMES.get(self.report.method,
                                                           str(self.report.method))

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
def _mean(values: list[float]) -> float:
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
        ("mean cycle time of the moved bags [s]", s.get("mean_cycle_time_s"),
         _mean([b.report.cycle_time_s for b in moved])),
        ("mean motion time of the moved bags [s]", s.get("mean_motion_time_s"),
         _mean([b.report.motion_time_s for b in moved])),
        ("mean control effort of the moved bags [V^2 s]", s.get("mean_control_effort_V2s"),
         _mean([b.report.control_effort_total for b in moved])),
        ("final planner methods (moved bags)", _counts(s.get("planner_methods")),
         _counts(methods)),
        ("bags per hour", s.get("bags_per_hour"), "not recomputed"),
        ("wall time [s]", s.get("wall_time_s"), "not recorded"),
        ("nodes died", ", ".join(s.get("nodes_died", [])) or "none" if s else None,
         "not recorded"),
    ]
    return [[name, a, b, _agree(a, b)] for name, a, b in rows]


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
                     "" if r is None else "; ".join(r.anomalies)])
    return rows


CYCLE_HEADER = ["bag", "tag", "true mass [kg]", "estimate at t_1 ± SE [kg]",
                "estimate published - t_1 [s]", "planned mean [kg]", "final method",
                "stage 1 applied", "late", "motion [s]", "cycle [s]", "effort [V^2 s]",
                "peak tau ratio [1]", "joint states in motion [%]", "anomalies"]


# -- run report: figures --------------------------------------------------------------------------
def _plot_joints(ax: Any, t: np.ndarray, y: np.ndarray, limit: Any, ylabel: str) -> None:
    """Three joint curves, each with its +- limit dashed in the same colour (if a limit)."""
    for i in range(3):
        ax.plot(t, y[i], lw=0.8, color=JOINT_COLOURS[i], label=f"joint {i + 1}")
        if limit is not None:
            for sign in (1.0, -1.0):
                ax.axhline(sign * limit[i], color=JOINT_COLOURS[i], ls="--", lw=0.9,
                           label=f"± limit joint {i + 1}" if sign > 0 else None)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)


def _legend_outside(ax: Any, **kw: Any) -> None:
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, **kw)


def fig_joints(page: Page, run: RunData, js: JointSeries, lim: Any) -> None:
    """Measured angles [rad], velocities [rad/s], accelerations [rad/s^2] against the limits."""
    plt = _plt()
    fig, axes = plt.subplots(3, 1, figsize=(12, 8.5), sharex=True)
    _plot_joints(axes[0], js.t, js.q, lim.theta_max, "angle θ [rad]")
    _plot_joints(axes[1], js.t, js.qd, lim.thetadot_max, "velocity dθ/dt [rad/s]")
    _plot_joints(axes[2], js.t, js.qdd, None, "acceleration d²θ/dt² [rad/s²]")
    for ax in axes:
        _legend_outside(ax)
    axes[2].text(0.005, 0.03, "no acceleration limit in the planning model", fontsize=8.5,
                 transform=axes[2].transAxes)
    axes[0].set_title(f"Measured joint states ({js.samples} of {js.expected} samples "
                      "recorded; gaps left blank), dashed: ± limits")
    axes[2].set_xlabel(run.time_label)
    page.figure(fig, "joints", "Joint angles, velocities and accelerations against limits",
                "Angles and velocities are the measured (encoder, tachometer) values of "
                "/r3/joint_states; accelerations are finite differences of the measured "
                "velocities within each gap-free stretch of the recording.")


def fig_torques(page: Page, run: RunData, js: JointSeries, cfg: Any) -> None:
    """Commanded torques [N m] and motor voltages [V] against tau_max and u_max."""
    plt = _plt()
    u_max = float(cfg.robot.u_max)
    fig, axes = plt.subplots(2, 1, figsize=(12, 6.5), sharex=True)
    _plot_joints(axes[0], js.t, js.tau, cfg.limits.tau_max, "torque τ [N m]")
    _plot_joints(axes[1], js.t, js.u, (u_max,) * 3, "voltage u [V]")
    for ax in axes:
        _legend_outside(ax)
    rho = ", ".join(f"{v:g}" for v in cfg.robot.tau_per_volt)
    axes[0].set_title("Commanded torques and motor voltages u = τ / (ρ V), "
                      f"ρ V = ({rho}) N m/V; dashed: ± limits")
    axes[1].set_xlabel(run.time_label)
    page.figure(fig, "torques", "Torques and voltages against limits",
                "Torque: the commanded torque of /r3/joint_states (mean over the sample "
                "period) against the planning limit tau_max; voltage: the same divided by the "
                f"signed motor constant, against u_max = {u_max:g} V.")


def _ref_paths(bags: list[BagRow], cfg: Any) -> list[tuple[Any, Any]]:
    """(message, Trajectory) of every recorded reference that matches the configured basis."""
    from aostp_planner.planner_node import msg_to_trajectory

    out = []
    for b in bags:
        for _, msg in sorted(b.refs.items()):
            try:
                out.append((msg, msg_to_trajectory(msg, cfg)))
            except ValueError:
                continue
    return out


STAGE_STYLE = {0: ("tab:blue", "--"), 1: ("tab:red", "-"), 2: ("tab:purple", ":")}


def fig_tool_path(page: Page, js: JointSeries, refs: list[tuple[Any, Any]], cfg: Any) -> None:
    """The measured TCP path and every planned path [m], in 3-D and seen from above."""
    from matplotlib.ticker import MaxNLocator

    from aostp_planner.model.kinematics import tcp_position

    plt = _plt()
    fig = plt.figure(figsize=(13, 5.0))
    grid = fig.add_gridspec(1, 2, width_ratios=(1.15, 1.0), wspace=0.3)
    ax = fig.add_subplot(grid[0], projection="3d")
    top = fig.add_subplot(grid[1])
    xyz = np.asarray(tcp_position(cfg.robot, js.q))
    ax.plot(*xyz, lw=0.7, color="0.35", label="measured TCP (loaded and return motions)")
    top.plot(xyz[0], xyz[1], lw=0.7, color="0.35")
    counts = Counter(int(m.stage) for m, _ in refs)
    seen: set[int] = set()
    for msg, traj in refs:
        st = int(msg.stage)
        p = np.asarray(tcp_position(cfg.robot, traj.path(np.linspace(0.0, 1.0, 150))[0]))
        colour, ls = STAGE_STYLE.get(st, ("k", "-."))
        label = (None if st in seen else
                 f"planned {STAGE_NAMES.get(st, st)} ({counts[st]} references)")
        seen.add(st)
        ax.plot(*p, color=colour, ls=ls, lw=0.9, label=label)
        top.plot(p[0], p[1], color=colour, ls=ls, lw=0.9)
    nominal = cfg.problem.nominal
    for q, name, marker in ((nominal.theta_0, "pick-up θ_0", "o"),
                            (nominal.theta_f, "drop-off θ_f", "s")):
        pt = np.asarray(tcp_position(cfg.robot, np.asarray(q, dtype=float)))
        ax.scatter(*pt, marker=marker, s=40, color="k", label=name, depthshade=False)
        top.scatter(pt[0], pt[1], marker=marker, s=40, color="k")
    span = np.nanmax(xyz, axis=1) - np.nanmin(xyz, axis=1)
    ax.set_box_aspect(np.maximum(span, 0.15 * span.max()))
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_major_locator(MaxNLocator(4))
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]", labelpad=2)
    ax.set_title("Tool path in 3-D")
    top.set_aspect("equal", adjustable="box")
    top.set_xlabel("x [m]")
    top.set_ylabel("y [m]")
    top.set_title("Seen from above (x-y)")
    top.grid(alpha=0.3)
    fig.legend(*ax.get_legend_handles_labels(), loc="lower center", ncol=5,
               bbox_to_anchor=(0.5, 0.0))
    page.figure(fig, "tool_path", "3-D tool path",
                "Measured: forward kinematics of the recorded joint angles (gaps left blank); "
                "planned: the path theta(s) of every recorded reference.")


def fig_beta(page: Page, refs: list[tuple[Any, Any]]) -> None:
    """beta(s) = (ds/dt)^2 [1/s^2] over the global path parameter s of every reference."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(12, 4.5))
    s = np.linspace(0.0, 1.0, 200)
    groups = Counter((int(m.stage), METHOD_NAMES.get(m.method, str(m.method))) for m, _ in refs)
    colours = dict(zip(sorted(groups), plt.rcParams["axes.prop_cycle"].by_key()["color"],
                       strict=False))
    seen: set[tuple[int, str]] = set()
    for msg, traj in refs:
        key = (int(msg.stage), METHOD_NAMES.get(msg.method, str(msg.method)))
        s_global = traj.s_start + s * (1.0 - traj.s_start)
        label = None if key in seen else (f"{STAGE_NAMES.get(key[0], key[0])} {key[1]} "
                                          f"({groups[key]} references)")
        seen.add(key)
        ax.plot(s_global, traj.path(s)[3], lw=1.0, alpha=0.75, color=colours.get(key, "k"),
                label=label)
        if traj.s_start > 0.0:
            ax.plot(s_global[0], traj.path(s[:1])[3][0], "o", ms=4, color=colours.get(key, "k"))
    ax.set_xlabel("path parameter s [1]")
    ax.set_ylabel("β(s) = (ds/dt)² [1/s²]")
    ax.set_title(f"Velocity profiles β(s) of all {len(refs)} recorded references "
                 "(dots: start s_1 of a stage-1 correction)")
    ax.set_xlim(0.0, 1.0)
    ax.grid(alpha=0.3)
    _legend_outside(ax)
    page.figure(fig, "beta", "Velocity profile beta(s)",
                "Identical references (e.g. every stage-0 fallback to the robust reference) "
                "lie on top of each other; the legend gives how many there are.")


def fig_planner(page: Page, run: RunData, bags: list[BagRow]) -> None:
    """Methods per stage and per bag; latency percentiles over time; latency per method [ms]."""
    plt = _plt()
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6), gridspec_kw={"width_ratios": [1.3, 1, 1]})
    _methods_panel(axes[0], run, bags)
    _latency_panel(axes[1], run)
    _method_latency_panel(axes[2], run)
    fig.tight_layout()
    page.figure(fig, "planner", "Planner methods and latencies",
                "Left: methods of the recorded references per stage and the final method "
                "per bag (cycle reports). Middle: the planner's running latency percentiles "
                "(/planner/status). Right: every planning latency per method as logged "
                "by the planner (summary.json).")


def _methods_panel(ax: Any, run: RunData, bags: list[BagRow]) -> None:
    refs = [m for _, m in run.topics["/planner/reference"]]
    series = [(f"{STAGE_NAMES.get(st, st)} references",
               Counter(METHOD_NAMES.get(m.method, str(m.method)) for m in refs if m.stage == st))
              for st in sorted({int(m.stage) for m in refs})]
    series.append(("final method per bag", Counter(b.final_method for b in bags if b.report)))
    names = sorted({k for _, c in series for k in c})
    y = np.arange(len(names))
    h = 0.8 / max(1, len(series))
    for k, (label, counts) in enumerate(series):
        vals = [counts.get(n, 0) for n in names]
        bars = ax.barh(y + (k - (len(series) - 1) / 2) * h, vals, h, label=label)
        ax.bar_label(bars, labels=[str(v) if v else "" for v in vals], fontsize=8, padding=2)
    ax.set_yticks(y, names)
    ax.invert_yaxis()
    ax.set_xlabel("count [1]")
    ax.set_title("Planner methods")
    ax.margins(x=0.15)
    ax.legend(loc="lower right")


def _latency_panel(ax: Any, run: RunData) -> None:
    st = run.topics["/planner/status"]
    ts = np.array([run.time(lt, m.header.stamp) for lt, m in st])
    for key, label in (("latency_p50_s", "p50"), ("latency_p99_s", "p99")):
        v = np.array([1e3 * getattr(m, key) for _, m in st])
        ok = v > 0.0
        ax.plot(ts[ok], v[ok], lw=1.2, label=f"{label} since start")
    ax.set_yscale("log")
    ax.set_xlabel(run.time_label)
    ax.set_ylabel("planning latency [ms]")
    ax.set_title("Running latency percentiles")
    ax.grid(alpha=0.3, which="major")
    if st:
        ax.legend(loc="center right")


def _method_latency_panel(ax: Any, run: RunData) -> None:
    by_method = (run.summary or {}).get("planner_latency_by_method_ms") or {}
    ax.set_title("Planning latency per method")
    ax.set_ylabel("planning latency [ms]")
    if not by_method:
        ax.text(0.5, 0.5, "not available\n(no summary.json with\nplanner_latency_by_method_ms)",
                ha="center", va="center", transform=ax.transAxes)
        return
    rng = np.random.default_rng(0)
    names = sorted(by_method)
    ticks = []
    for k, name in enumerate(names):
        v = np.asarray(by_method[name]["samples"], dtype=float)
        ax.plot(k + rng.uniform(-0.15, 0.15, v.size), v, "o", ms=4, alpha=0.6, color=f"C{k}")
        ticks.append(f"{name.replace('_', '_' + chr(10), 1)}\nn {v.size}, p50 "
                     f"{np.median(v):.2g} ms\nmax {v.max():.2g} ms")
    ax.set_xticks(range(len(names)), ticks, fontsize=8)
    ax.set_xlim(-0.6, len(names) - 0.4)
    ax.margins(y=0.1)
    ax.grid(alpha=0.3, axis="y")


def fig_cycles(page: Page, bags: list[BagRow]) -> None:
    """Cycle and motion time [s] per bag, coloured by final method, manual handling marked."""
    plt = _plt()
    fig, axes = plt.subplots(2, 1, figsize=(12, 6.5), sharex=True)
    moved = [b for b in bags if b.moved]
    methods = sorted({b.final_method for b in moved})
    for ax, key, label in ((axes[0], "cycle_time_s", "cycle time [s]"),
                           (axes[1], "motion_time_s", "motion time t_f - t_0 [s]")):
        ax.plot([b.number for b in moved], [getattr(b.report, key) for b in moved], "-",
                color="0.7", lw=0.8, zorder=1)
        for k, m in enumerate(methods):
            sel = [b for b in moved if b.final_method == m]
            ax.plot([b.number for b in sel], [getattr(b.report, key) for b in sel], "o",
                    color=f"C{k}", label=f"final method {m}", zorder=2)
        late = [b for b in moved if b.report.late_correction]
        ax.plot([b.number for b in late], [getattr(b.report, key) for b in late], "o",
                ms=11, mfc="none", mec="tab:red", label="late correction", zorder=3)
        ax.axhline(_mean([getattr(b.report, key) for b in moved]), ls=":", color="k", lw=1.0,
                   label=f"mean {_mean([getattr(b.report, key) for b in moved]):.3f} s")
        ax.set_ylabel(label)
        ax.ticklabel_format(axis="y", useOffset=False)
        ax.grid(alpha=0.3)
        _mark_manual(ax, bags)
        _legend_outside(ax)
    axes[0].set_title(f"Cycle and motion time per bag ({len(moved)} moved, "
                      f"{sum(b.manual for b in bags)} to manual handling)")
    axes[1].set_xlabel("bag [#] (check-in order)")
    axes[1].set_xticks([b.number for b in bags])
    page.figure(fig, "cycles", "Per-bag cycle and motion times",
                "Bags that went to manual handling did not move and are shown as grey "
                "bands, not as points; the means are over the moved bags, as in summary.json.")


def _mark_manual(ax: Any, bags: list[BagRow]) -> None:
    manual = [b.number for b in bags if b.manual]
    for k, n in enumerate(manual):
        ax.axvspan(n - 0.4, n + 0.4, color="0.85", zorder=0, label=MANUAL if k == 0 else None)


def fig_effort(page: Page, run: RunData, bags: list[BagRow]) -> None:
    """Control effort integral of Delta u_i^2 dt [V^2 s] per joint and bag over the run."""
    plt = _plt()
    moved = [b for b in bags if b.moved]
    t = [run.time(0.0, b.report.header.stamp) for b in moved]
    eff = np.array([list(b.report.control_effort) for b in moved]).reshape(-1, 3)
    fig, ax = plt.subplots(figsize=(12, 4.5))
    for i in range(3):
        ax.plot(t, eff[:, i], "o-", ms=4, lw=0.9, color=JOINT_COLOURS[i],
                label=f"joint {i + 1}")
    ax.plot(t, eff.sum(axis=1), "k.--", lw=0.8, label="total")
    ax.set_yscale("log")
    ax.set_xlabel(f"end of the bag's cycle, {run.time_label}")
    ax.set_ylabel("control effort ∫Δu² dt [V² s]")
    ax.grid(alpha=0.3, which="both")
    _legend_outside(ax)
    top = ax.twiny()
    top.set_xlim(ax.get_xlim())
    top.set_xticks(t, [str(b.number) for b in moved], fontsize=8)
    top.set_xlabel("bag [#]")
    ax.set_title("Control effort per joint over the run (one point per moved bag)", pad=8)
    page.figure(fig, "effort", "Control effort per joint over time",
                "The effort of the feedback correction voltage Δu_i over the loaded motion, "
                "per joint, from the cycle reports (log scale).")


def fig_mass(page: Page, run: RunData, bags: list[BagRow], t_1: float) -> None:
    """Estimates at t_1 [kg] against the truth, their error [kg] and publication time [s]."""
    plt = _plt()
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6))
    _mass_panel(axes[0], bags)
    _mass_error_panel(axes[1], bags)
    _mass_timing_panel(axes[2], bags, t_1)
    for ax in axes:
        ax.set_xlabel("bag [#]")
        ax.set_xticks([b.number for b in bags][::2])
        ax.grid(alpha=0.3)
    fig.tight_layout()
    page.figure(fig, "mass", "Mass-estimate convergence to t_1",
                "The recording holds one estimate per bag, the one for t_1 = t_0 + "
                f"{t_1:g} s (/estimator/mass); the estimator's intermediate values before t_1 "
                "are not published, so their convergence over time cannot be drawn. Right: "
                "when the estimate was published relative to the t_1 it refers to - later "
                "than 0 means the stage-1 correction could not be planned in time.")


def _valid_estimates(bags: list[BagRow]) -> list[BagRow]:
    return [b for b in bags if b.estimate is not None and b.estimate.valid]


def _mass_panel(ax: Any, bags: list[BagRow]) -> None:
    good = _valid_estimates(bags)
    bad = [b for b in bags if b.estimate is not None and not b.estimate.valid]
    ax.errorbar([b.number for b in good], [b.estimate.mean_kg for b in good],
                yerr=[3 * b.estimate.standard_error_kg for b in good], fmt="o", ms=4,
                capsize=3, label="estimate ± 3 SE")
    truth = [b for b in bags if b.report is not None and math.isfinite(b.report.true_mass_kg)]
    ax.plot([b.number for b in truth], [b.report.true_mass_kg for b in truth], "kx",
            label="true mass")
    if bad:
        ax.plot([b.number for b in bad], [b.estimate.mean_kg for b in bad], "v",
                color="tab:red", label="invalid (prior returned)")
    missing = [b.number for b in bags if b.estimate is None]
    if missing:
        ax.plot(missing, [0.03] * len(missing), "^", ms=7, color="0.5",
                transform=ax.get_xaxis_transform(), label="no estimate recorded")
    ax.set_ylabel("mass [kg]")
    ax.set_title("Estimates at t_1 and true masses")
    ax.legend(loc="upper left", fontsize=7.5, ncol=2)
    ax.margins(y=0.25)


def _mass_error_panel(ax: Any, bags: list[BagRow]) -> None:
    good = [b for b in _valid_estimates(bags) if b.report is not None]
    err = [b.estimate.mean_kg - b.report.true_mass_kg for b in good]
    ax.errorbar([b.number for b in good], err,
                yerr=[3 * b.estimate.standard_error_kg for b in good], fmt="o", ms=4,
                capsize=3, label="estimate - true mass ± 3 SE")
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_ylabel("estimation error [kg]")
    ax.set_title("Error of the valid estimates")
    ax.legend(loc="upper left", fontsize=7.5)


def _correction_outcome(b: BagRow) -> str:
    """'applied', 'late' (no stage-1 reference by t_1), 'kept' (planner kept stage 0), ''."""
    if not b.moved:
        return ""
    if b.stage1_applied:
        return "applied"
    return "late" if b.report.late_correction else "kept"


def _mass_timing_panel(ax: Any, bags: list[BagRow], t_1: float) -> None:
    rows = [(b, d) for b in bags if (d := b.estimate_lateness()) is not None]
    for outcome, colour, label in (("applied", "tab:green", "stage-1 correction applied"),
                                   ("late", "tab:red", "late correction (kept stage 0)"),
                                   ("kept", "0.45", "no correction (planner kept stage 0)")):
        sel = [(b, d) for b, d in rows if _correction_outcome(b) == outcome]
        if sel:
            ax.vlines([b.number for b, _ in sel], 0.0, [d for _, d in sel], color=colour, lw=2)
            ax.plot([b.number for b, _ in sel], [d for _, d in sel], "o", color=colour,
                    label=label)
    ax.axhline(0.0, color="k", ls="--", lw=0.9, label=f"t_1 = t_0 + {t_1:g} s (deadline)")
    ax.set_ylabel("estimate published - t_1 [s]")
    ax.set_title("Publication time of the estimate")
    ax.legend(loc="upper left", fontsize=7.5)


# -- run report -----------------------------------------------------------------------------------
def run_report(run_dir: Path | str, out_dir: Path | str | None = None,
               bench_json: Path | str | None = None,
               summary_json: Path | str | None = None) -> Path:
    """Render the report of a recorded run into OUT (default RUN_DIR/report); the page path."""
    from aostp_planner.config import default_config

    cfg = default_config()
    run = load_run(run_dir, summary_json)
    bags = bag_rows(run)
    js = joint_series(run, cfg.robot.tau_per_volt)
    out = Path(out_dir) if out_dir else Path(run_dir) / "report"
    page = Page(_title(run_dir, run), out)
    _summary_section(page, run, bags, js)
    refs = _ref_paths(bags, cfg)
    if js is None:
        page.paragraph("No /r3/joint_states in the recording: no joint, torque, voltage or "
                       "tool-path plots.")
    else:
        fig_joints(page, run, js, cfg.limits)
        fig_torques(page, run, js, cfg)
        fig_tool_path(page, js, refs, cfg)
    if refs:
        fig_beta(page, refs)
    if run.topics["/planner/reference"] or run.topics["/planner/status"]:
        fig_planner(page, run, bags)
    if any(b.report is not None for b in bags):
        fig_cycles(page, bags)
        fig_effort(page, run, bags)
        page.table("Cycle reports", CYCLE_HEADER, cycle_rows(bags, js), "cycles")
    if run.topics["/estimator/mass"]:
        fig_mass(page, run, bags, cfg.problem.nominal.t_1)
    missing = [t for t in TOPICS[:6] if not run.topics[t]]
    if missing:
        page.paragraph("Not in the recording (no plot drawn from them): " + ", ".join(missing))
    if bench_json:
        add_bench(page, json.loads(Path(bench_json).read_text()))
    return page.write()


def _title(run_dir: Path | str, run: RunData) -> str:
    s = run.summary
    if not s:
        return f"AOSTP cell run {Path(run_dir).name}"
    clock = "sim time" if s.get("sim_time") else "real time"
    return (f"AOSTP cell run {Path(run_dir).name}: scenario {s.get('scenario')}, "
            f"{s.get('bags_requested')} bags, seed {s.get('seed')}, {clock}")


def _summary_section(page: Page, run: RunData, bags: list[BagRow],
                     js: JointSeries | None) -> None:
    if run.summary is None:
        page.paragraph("No summary.json next to the recording: the summary column is empty.")
    page.table("Summary", ["figure", "summary.json", "from the recording", "agree"],
               summary_rows(run, bags), "summary")
    page.table("What the recording holds", ["topic", "messages", "first [s]", "last [s]",
                                            "note"], coverage_rows(run, js, bags), "coverage")



def add_bench(page: Page, bench: dict[str, Any]) -> None:
    """The benchmark and peer tables of a ``aostp bench --json`` file, and a peer chart."""
    from baggage_cell_sim.bench.suite import format_tables

    page.text("Benchmark tables (aostp bench)", format_tables(bench))
    peers = [p for p in bench.get("peers", []) if "t_motion_s" in p and p.get("sweep")]
    if peers:
        plt = _plt()
        fig, axes = plt.subplots(1, 2, figsize=(11, 4))
        names = [p["name"][:28] for p in peers]
        axes[0].barh(names, [p["t_motion_s"] for p in peers], label="motion time")
        axes[0].set_xlabel("motion time [s]")
        axes[0].set_title("Motion time at 7.5 kg")
        axes[0].legend()
        for p in peers:
            rows = p["sweep"]["rows"]
            axes[1].plot([r["true_mass"] for r in rows], [r["control_effort"] for r in rows],
                         "o-", label=p["name"][:28])
        axes[1].set_xlabel("true mass [kg]")
        axes[1].set_ylabel("control effort [V^2 s]")
        axes[1].set_title("Executed with feed-forward at 7.5 kg")
        axes[1].legend(fontsize=7)
        page.figure(fig, "peers", "Peers: motion time and control effort over the mass sweep")


# -- study report ---------------------------------------------------------------------------------
def study_report(name: str, out_dir: Path | str, study_json: Path | str | None = None,
                 quick: bool = False) -> Path:
    from baggage_cell_sim.bench.studies import run_study

    plt = _plt()
    result = (json.loads(Path(study_json).read_text()) if study_json
              else run_study(name, quick))
    page = Page(f"AOSTP study {name}", Path(out_dir))
    rows = result["rows"]
    if name == "table-11-1":
        fig, axes = plt.subplots(1, 2, figsize=(11, 4))
        sc = [r["scenario"] for r in rows]
        w = 0.38
        x = np.arange(len(sc))
        for ax, key, unit in ((axes[0], "run_time_s", "s"), (axes[1], "energy", "V^2 s")):
            ax.bar(x - w / 2, [r[key] for r in rows], w, label="ours")
            ax.bar(x + w / 2, [r["dissertation"][key] for r in rows], w, label="dissertation")
            ax.set_xticks(x, [str(s) for s in sc])
            ax.set_xlabel("scenario")
            ax.set_ylabel(f"{key.replace('_s', '').replace('_', ' ')} [{unit}]")
            ax.set_title(f"Table 11.1: {key.replace('_s', '').replace('_', ' ')}")
            ax.legend()
            lo = min(min(r[key] for r in rows), min(r["dissertation"][key] for r in rows))
            ax.set_ylim(0.97 * lo, None)
        page.figure(fig, "table_11_1", "Table 11.1, ours against the dissertation")
    elif name == "control-effort":
        fig, ax = plt.subplots(figsize=(10, 5))
        for r in rows:
            label = (f"det. {r['mean']:g} kg" if r["sigma"] == 0 else
                     f"robust {r['mean']:g}/{r['sigma']:g} kg")
            ax.plot(r["masses"], r["effort"], "o-" if r["sigma"] == 0 else ".--", label=label)
        ax.set_xlabel("realised mass [kg]")
        ax.set_ylabel("control effort [V^2 s]")
        ax.set_title("Fig. 10.19: control effort over the realised mass")
        ax.legend(fontsize=7, ncol=2)
        page.figure(fig, "control_effort", "Control effort, deterministic vs robust")
    elif name == "scenario5-cases":
        fig, ax = plt.subplots(figsize=(10, 5))
        for case in sorted({r["case"] for r in rows}):
            sel = [r for r in rows if r["case"] == case]
            ax.plot([r["true_mass"] for r in sel], [r["effort_total"] for r in sel], "o-",
                    label=f"case {case} total")
            ax.plot([r["true_mass"] for r in sel], [r["effort_after_t1"] for r in sel], ".--",
                    label=f"case {case} after t_1")
        ax.set_xlabel("true mass [kg]")
        ax.set_ylabel("control effort [V^2 s]")
        ax.set_title("Fig. 10.37/10.38: scenario 5 cases 1-4")
        ax.legend(fontsize=7, ncol=2)
        page.figure(fig, "scenario5_cases", "Scenario 5 cases")
    elif name == "weighting":
        fig, ax = plt.subplots(figsize=(8, 4))
        labels = [f"k_t {r['k_t']}, t_1 {r['t_1']}" for r in rows]
        ax.bar(labels, [r["scenario5_t_f"] for r in rows], label="scenario-5 t_f")
        ax.axhline(1.35, ls="--", color="k", lw=0.7, label="dissertation 1.35 s")
        ax.axhline(1.25, ls=":", color="k", lw=0.7, label="dissertation 1.25 s")
        ax.set_ylabel("run time [s]")
        ax.set_ylim(1.1, None)
        ax.set_title("Weighting study: run time")
        ax.legend()
        page.figure(fig, "weighting", "Run time by weighting and correction time")
    page.text("Our figures next to the dissertation's", result["text"])
    return page.write()


def register(subparsers: Any) -> None:
    p = subparsers.add_parser(
        "report", help="visual report (PNG + one self-contained HTML page) of a recorded run "
        "or a study",
        description="Render plots of a cell run recorded with `aostp cell --record DIR`, or of "
        "a study (--study NAME), into PNG files and one HTML page with embedded images.")
    p.add_argument("run_dir", nargs="?", type=Path, metavar="RUN_DIR")
    p.add_argument("--study", choices=("table-11-1", "control-effort", "scenario5-cases",
                                       "weighting"))
    p.add_argument("--study-json", type=Path, help="use this `aostp study --json` output "
                   "instead of running the study")
    p.add_argument("--bench", type=Path, metavar="JSON", help="add the tables of an "
                   "`aostp bench --json` file")
    p.add_argument("--summary", type=Path, metavar="JSON", help="the run's `aostp cell` JSON "
                   "summary (default RUN_DIR/summary.json)")
    p.add_argument("--quick", action="store_true", help="run the study in its quick form")
    p.add_argument("--out", type=Path, help="output folder (default RUN_DIR/report or "
                   "report-STUDY)")
    p.set_defaults(func=main)


def main(args: Any) -> int:
    from aostp_planner.cli.main import UsageError

    if args.study:
        path = study_report(args.study, args.out or Path(f"report-{args.study}"),
                            args.study_json, args.quick)
    else:
        if args.run_dir is None or not Path(args.run_dir).exists():
            raise UsageError("give RUN_DIR (a bag directory recorded with aostp cell --record) "
                             "or --study NAME")
        path = run_report(args.run_dir, args.out, args.bench, args.summary)
    print(f"report: {path}")
    return 0
