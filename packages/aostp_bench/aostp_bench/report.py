"""``aostp report RUN_DIR`` and ``aostp report --study NAME``: PNG plots and one HTML page.

The run report reads the MCAP recording of ``aostp cell --record DIR`` (topics
/r3/joint_states, /planner/reference, /cell/cycle_report, /estimator/mass, /planner/status,
/cell/bag_event, /clock) and the run's ``DIR/summary.json``, and shows: a summary table (the
launcher's figures next to the same figures recomputed from the recording); what the recording
covers (joint-state samples and gaps); joint angles, velocities and accelerations against their
limits; torques and voltages against their limits; the 3-D tool path; beta(s) of every
reference; planner methods and latencies; cycle and motion times per bag; control effort per
joint over the run; the mass estimates at t_1 against the true masses and their publication
time against t_1; the nodes' /diagnostics (periodic statuses and events per node); and, with
``--bench JSON``, the benchmark and peer tables.

Every time axis is the cell's clock: the messages' header stamps (sim time with
``--sim-time``), never the recorder's reception (log) time, which bunches the samples that a
busy subscriber receives late. Gaps in the recorded joint states break the curves instead of
being bridged by straight lines. Everything goes to ``OUT/*.png`` and ``OUT/index.html``
(images embedded as base64 data URIs, so the page is self-contained).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from aostp_bench.report_data import (
    CYCLE_HEADER,
    DECISION_HEADER,
    DIAGNOSTICS_HEADER,
    TOPICS,
    BagRow,
    JointSeries,
    RunData,
    bag_rows,
    coverage_rows,
    cycle_rows,
    decision_rows,
    diagnostics_rows,
    joint_series,
    load_run,
    summary_rows,
)
from aostp_bench.report_figures import (
    fig_beta,
    fig_cycles,
    fig_effort,
    fig_joints,
    fig_mass,
    fig_planner,
    fig_tool_path,
    fig_torques,
    reference_paths,
)
from aostp_bench.report_page import Page, pyplot

__all__ = ["bag_rows", "joint_series", "load_run", "run_report", "study_report",
           "summary_rows"]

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
    refs = reference_paths(bags, cfg)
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
        page.table("Per-bag decisions: what the planner knew (stage 0 and the final "
                   "trajectory)", DECISION_HEADER, decision_rows(bags), "decisions")
    if run.topics["/estimator/mass"]:
        fig_mass(page, run, bags, cfg.problem.nominal.t_1)
    if run.topics.get("/diagnostics"):
        page.table("Node status on /diagnostics (periodic statuses and events)",
                   DIAGNOSTICS_HEADER, diagnostics_rows(run), "diagnostics")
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
    from aostp_bench.suite import format_tables

    page.text("Benchmark tables (aostp bench)", format_tables(bench))
    equal = [r for r in bench.get("equal_guarantee", []) if "t_motion_s" in r]
    if equal:
        from aostp_bench.equal_guarantee import page_table

        page.table("Equal guarantee: pure-time plans that keep the limits at both ends of the "
                   "chance interval", *page_table(equal), html_id="equal_guarantee")
    peers = [p for p in bench.get("peers", []) if "t_motion_s" in p and p.get("sweep")]
    if peers:
        plt = pyplot()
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
    from aostp_bench.studies import run_study

    plt = pyplot()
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
    p.add_argument("--reproduction", action="store_true", help="the reproduction page: every "
                   "table and figure of the dissertation's chapters 8-11 next to ours "
                   "(docs/results/reproduction/catalogue.yaml)")
    p.add_argument("--out", type=Path, help="output folder (default RUN_DIR/report, "
                   "report-STUDY or report-reproduction)")
    p.set_defaults(func=main)


def main(args: Any) -> int:
    from aostp_planner.cli.main import UsageError

    if getattr(args, "reproduction", False):
        from aostp_bench.reproduction import main as reproduction_main

        return reproduction_main(args.out or Path("report-reproduction"))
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
