"""``aostp report RUN_DIR`` and ``aostp report --study NAME``: PNG plots and one HTML page.

The run report reads the MCAP recording of ``aostp cell --record DIR`` (topics
/r3/joint_states, /planner/reference, /cell/cycle_report, /estimator/mass, /planner/status)
and draws: joint angles, velocities and accelerations against their limits; beta(s) of the
references; the 3-D tool path; torques and voltages against their limits; control effort per
joint and bag; cycle and motion times per bag; planner methods and latencies; the mass
estimates at t_1 against the true masses; and, with ``--bench JSON``, the benchmark and peer
tables. Everything goes to ``OUT/*.png`` and ``OUT/index.html`` (images embedded as base64
data URIs, so the page is self-contained).
"""

from __future__ import annotations

import base64
import html
import io
import json
import math
from collections import Counter
from pathlib import Path
from typing import Any

import numpy as np

METHOD_NAMES = {0: "ORDER0", 1: "ORDER1", 2: "SOLVE", 3: "FALLBACK_KEEP_PREVIOUS",
                4: "FALLBACK_REFERENCE", 5: "NEIGHBOUR", 6: "APPROXIMATE_IN_SINGULARITY",
                7: "CACHED_SOLVE"}
TOPICS = ("/r3/joint_states", "/planner/reference", "/cell/cycle_report", "/estimator/mass",
          "/planner/status")


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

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

    def figure(self, fig: Any, name: str, caption: str) -> None:
        plt = _plt()
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=90, bbox_inches="tight")
        plt.close(fig)
        data = buf.getvalue()
        (self.out / f"{name}.png").write_bytes(data)
        self.items.append(("img", caption, base64.b64encode(data).decode("ascii")))

    def table(self, caption: str, header: list[str], rows: list[list[Any]]) -> None:
        head = "".join(f"<th>{html.escape(str(h))}</th>" for h in header)
        body = "".join("<tr>" + "".join(f"<td>{html.escape(_cell(c))}</td>" for c in r)
                       + "</tr>" for r in rows)
        self.items.append(("table", caption, f"<table><tr>{head}</tr>{body}</table>"))

    def text(self, caption: str, text: str) -> None:
        self.items.append(("pre", caption, f"<pre>{html.escape(text)}</pre>"))

    def write(self) -> Path:
        parts = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>"
                 f"{html.escape(self.title)}</title><style>body{{font-family:sans-serif;"
                 "margin:1em 2em;background:#fff}img{max-width:100%;border:1px solid #ccc}"
                 "table{border-collapse:collapse}td,th{border:1px solid #999;padding:2px 6px;"
                 "font-size:13px}h2{margin-top:1.5em}</style></head><body>",
                 f"<h1>{html.escape(self.title)}</h1>"]
        for kind, caption, payload in self.items:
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
    if isinstance(c, float):
        return "n/a" if math.isnan(c) else f"{c:.4g}"
    return "" if c is None else str(c)


# -- run report -----------------------------------------------------------------------------------
def run_report(run_dir: Path | str, out_dir: Path | str | None = None,
               bench_json: Path | str | None = None) -> Path:
    from aostp_planner.config import default_config
    from aostp_planner.model.kinematics import tcp_position
    from aostp_planner.planner_node import msg_to_trajectory

    plt = _plt()
    cfg = default_config()
    lim = cfg.limits
    data = read_run(run_dir)
    out = Path(out_dir) if out_dir else Path(run_dir) / "report"
    page = Page(f"AOSTP cell run {Path(run_dir).name}", out)
    js = data["/r3/joint_states"]
    t0 = min((v[0][0] for v in data.values() if v), default=0.0)
    if js:
        t = np.array([x[0] for x in js]) - t0
        q = np.array([list(x[1].position)[:3] for x in js]).T
        qd = np.array([list(x[1].velocity)[:3] for x in js]).T
        tau = np.array([list(x[1].effort)[:3] for x in js]).T
        qdd = np.gradient(qd, t, axis=1) if t.size > 2 else np.zeros_like(qd)
        fig, axes = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
        for ax, y, unit, limit, label in ((axes[0], q, "rad", lim.theta_max, "angle"),
                                          (axes[1], qd, "rad/s", lim.thetadot_max, "velocity"),
                                          (axes[2], qdd, "rad/s^2", None, "acceleration")):
            _plot_joints(ax, t, y, limit, f"{label} [{unit}]")
        axes[0].set_title("Joint angles, velocities, accelerations (dashed: limits)")
        axes[2].set_xlabel("time since start of recording [s]")
        page.figure(fig, "joints", "Joint angles, velocities and accelerations against limits")

        fig, axes = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
        u = tau / np.abs(np.asarray(cfg.robot.tau_per_volt))[:, None]
        for ax, y, limit, unit, label in ((axes[0], tau, lim.tau_max, "N m", "torque"),
                                          (axes[1], u, (7.5, 7.5, 7.5), "V", "voltage")):
            _plot_joints(ax, t, y, limit, f"{label} [{unit}]")
        axes[0].set_title("Applied torques and motor voltages u = tau/(rho V) (dashed: limits)")
        axes[1].set_xlabel("time since start of recording [s]")
        page.figure(fig, "torques", "Torques and voltages against limits")

        fig = plt.figure(figsize=(7, 6))
        ax = fig.add_subplot(projection="3d")
        xyz = np.asarray(tcp_position(cfg.robot, q))
        ax.plot(xyz[0], xyz[1], xyz[2], lw=0.8, label="measured TCP (joint states)")
        refs = data["/planner/reference"][:6]
        for _, msg in refs:
            try:
                traj = msg_to_trajectory(msg, cfg)
            except ValueError:
                continue
            th = traj.path(np.linspace(0.0, 1.0, 200))[0]
            p = np.asarray(tcp_position(cfg.robot, th))
            ax.plot(p[0], p[1], p[2], ls="--", lw=0.8,
                    label=f"planned stage {msg.stage} {msg.tag_number[-4:]}")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_zlabel("z [m]")
        ax.set_title("Tool path in 3-D")
        ax.legend(fontsize=7)
        page.figure(fig, "tool_path", "3-D tool path")

    refs = data["/planner/reference"]
    if refs:
        fig, ax = plt.subplots(figsize=(10, 4))
        s = np.linspace(0.0, 1.0, 200)
        for _, msg in refs[:10]:
            try:
                traj = msg_to_trajectory(msg, cfg)
            except ValueError:
                continue
            beta = traj.path(s)[3]
            s_global = traj.s_start + s * (1.0 - traj.s_start)
            ax.plot(s_global, beta, lw=0.9, label=f"{msg.tag_number[-4:] or 'return'} "
                    f"stage {msg.stage} ({METHOD_NAMES.get(msg.method, msg.method)})")
        ax.set_xlabel("path parameter s [1]")
        ax.set_ylabel("beta(s) = (ds/dt)^2 [1/s^2]")
        ax.set_title("Velocity profiles beta(s) of the references")
        ax.legend(fontsize=7, ncol=2)
        page.figure(fig, "beta", "Velocity profile beta(s)")

        fig, axes = plt.subplots(1, 2, figsize=(11, 4))
        methods = Counter(METHOD_NAMES.get(m.method, str(m.method)) for _, m in refs)
        axes[0].bar(list(methods), list(methods.values()), label="references")
        axes[0].set_ylabel("count [1]")
        axes[0].set_title("Planner methods of the published references")
        axes[0].tick_params(axis="x", rotation=30, labelsize=7)
        axes[0].legend()
        st = data["/planner/status"]
        if st:
            ts = np.array([x[0] for x in st]) - t0
            axes[1].plot(ts, [1e3 * x[1].latency_p50_s for x in st], label="p50")
            axes[1].plot(ts, [1e3 * x[1].latency_p99_s for x in st], label="p99")
        axes[1].set_xlabel("time [s]")
        axes[1].set_ylabel("planning latency [ms]")
        axes[1].set_title("Planner latencies (/planner/status)")
        axes[1].legend()
        page.figure(fig, "planner", "Planner methods and latencies")

    reports = data["/cell/cycle_report"]
    if reports:
        n = np.arange(1, len(reports) + 1)
        fig, axes = plt.subplots(1, 2, figsize=(11, 4))
        axes[0].plot(n, [r.cycle_time_s for _, r in reports], "o-", label="cycle time")
        axes[0].plot(n, [r.motion_time_s for _, r in reports], "s-", label="motion time")
        axes[0].set_xlabel("bag [#]")
        axes[0].set_ylabel("time [s]")
        axes[0].set_title("Cycle and motion time per bag")
        axes[0].legend()
        eff = np.array([list(r.control_effort) for _, r in reports])
        te = np.array([x[0] for x in reports]) - t0
        for i in range(3):
            axes[1].plot(te, eff[:, i], "o-", label=f"joint {i + 1}")
        axes[1].set_xlabel("time of the cycle report [s]")
        axes[1].set_ylabel("control effort [V^2 s]")
        axes[1].set_title("Control effort per joint over time (one point per bag)")
        axes[1].legend()
        page.figure(fig, "cycles", "Per-bag cycle and motion times; control effort per joint")
        page.table("Cycle reports", ["bag", "tag", "true mass [kg]", "planned mean [kg]",
                                     "method", "motion [s]", "cycle [s]", "effort [V^2 s]",
                                     "peak tau ratio", "anomalies"],
                   [[k, r.tag_number, r.true_mass_kg, r.known_mass_mean_kg,
                     METHOD_NAMES.get(r.method, r.method), r.motion_time_s, r.cycle_time_s,
                     r.control_effort_total, r.peak_torque_ratio, "; ".join(r.anomalies)]
                    for k, (_, r) in enumerate(reports, 1)])

    est = data["/estimator/mass"]
    if est:
        truth = {r.tag_number: r.true_mass_kg for _, r in reports}
        fig, axes = plt.subplots(1, 2, figsize=(11, 4))
        k = np.arange(1, len(est) + 1)
        mean = np.array([e.mean_kg for _, e in est])
        se = np.array([e.standard_error_kg for _, e in est])
        axes[0].errorbar(k, mean, yerr=3 * se, fmt="o", label="estimate +- 3 SE")
        axes[0].plot(k, [truth.get(e.tag_number, np.nan) for _, e in est], "kx",
                     label="true mass")
        axes[0].set_xlabel("estimate [#]")
        axes[0].set_ylabel("mass [kg]")
        axes[0].set_title("Mass estimates at t_1 against the true masses")
        axes[0].legend()
        axes[1].plot(k, [e.elapsed_since_t0_s for _, e in est], "o", label="estimate time")
        axes[1].axhline(0.2, ls="--", color="k", lw=0.7, label="t_1 = 0.2 s")
        axes[1].set_xlabel("estimate [#]")
        axes[1].set_ylabel("time since t_0 [s]")
        axes[1].set_title("Estimate time relative to t_1")
        axes[1].legend()
        page.figure(fig, "mass", "Mass-estimate convergence to t_1")
    if bench_json:
        add_bench(page, json.loads(Path(bench_json).read_text()))
    return page.write()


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
        path = run_report(args.run_dir, args.out, args.bench)
    print(f"report: {path}")
    return 0


def _plot_joints(ax, t, y, limit, ylabel: str) -> None:
    """Three joint curves, each with its +- limit dashed in the same colour (if a limit)."""
    for i in range(3):
        line, = ax.plot(t, y[i], lw=0.8, label=f"joint {i + 1}")
        if limit is not None:
            ax.axhline(limit[i], color=line.get_color(), ls="--", lw=0.6)
            ax.axhline(-limit[i], color=line.get_color(), ls="--", lw=0.6)
    ax.set_ylabel(ylabel)
    ax.legend(loc="upper right", fontsize=7, ncol=3)
