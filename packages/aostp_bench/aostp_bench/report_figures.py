"""The figures of a run report (matplotlib, Agg): joints, torques, tool path, beta(s), planner,
cycles, control effort and mass estimates; each adds itself to a Page."""

from __future__ import annotations

import math
from collections import Counter
from typing import Any

import numpy as np

from aostp_bench.report_data import (
    MANUAL,
    STAGE_NAMES,
    BagRow,
    JointSeries,
    RunData,
    mean_or_nan,
)
from aostp_bench.report_page import Page, pyplot
from aostp_common.verdicts import method_name

JOINT_COLOURS = ("tab:blue", "tab:orange", "tab:green")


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
    plt = pyplot()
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
    plt = pyplot()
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


def reference_paths(bags: list[BagRow], cfg: Any) -> list[tuple[Any, Any]]:
    """(message, Trajectory) of every recorded reference that matches the configured basis."""
    from aostp_planner.conversions import msg_to_trajectory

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

    plt = pyplot()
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
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(12, 4.5))
    s = np.linspace(0.0, 1.0, 200)
    groups = Counter((int(m.stage), method_name(m.method)) for m, _ in refs)
    colours = dict(zip(sorted(groups), plt.rcParams["axes.prop_cycle"].by_key()["color"],
                       strict=False))
    seen: set[tuple[int, str]] = set()
    for msg, traj in refs:
        key = (int(msg.stage), method_name(msg.method))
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
    plt = pyplot()
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6), gridspec_kw={"width_ratios": [1.3, 1, 1]})
    _methods_panel(axes[0], run, bags)
    _latency_panel(axes[1], run)
    _method_latency_panel(axes[2], run)
    fig.tight_layout()
    page.figure(fig, "planner", "Planner methods and latencies",
                "Left: methods of the recorded references per stage and the final method "
                "per bag (cycle reports). Middle: the planner's running latency percentiles "
                "(/planner/status). Right: the wall latency of every planner decision per "
                "method, from its PlannerVerdict (summary.json), red: would have missed its "
                "real-time deadline.")


def _methods_panel(ax: Any, run: RunData, bags: list[BagRow]) -> None:
    refs = [m for _, m in run.topics["/planner/reference"]]
    series = [(f"{STAGE_NAMES.get(st, st)} references",
               Counter(method_name(m.method) for m in refs if m.stage == st))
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
    summary = run.summary or {}
    # planner_latency_by_method_ms: the name of the same figure in older summaries
    by_method = (summary.get("planner_wall_latency_by_method_ms")
                 or summary.get("planner_latency_by_method_ms") or {})
    missed = [d for d in (summary.get("deadline_misses") or {}).get("missed", [])
              if d.get("wall_latency_ms") is not None]
    ax.set_title("Planner wall latency per method")
    ax.set_ylabel("wall latency of the decision [ms]")
    if not by_method:
        ax.text(0.5, 0.5, "not available\n(no summary.json with\n"
                "planner_wall_latency_by_method_ms)",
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
    late = [(names.index(d["method"]), d["wall_latency_ms"]) for d in missed
            if d.get("method") in names]
    if late:
        x, y = zip(*late, strict=True)
        ax.plot(x, y, "x", ms=8, mew=1.5, color="red", zorder=3,
                label=f"would have missed its real-time deadline ({len(late)})")
        ax.legend(loc="upper right")
    ax.set_xticks(range(len(names)), ticks, fontsize=8)
    ax.set_xlim(-0.6, len(names) - 0.4)
    ax.margins(y=0.1)
    ax.grid(alpha=0.3, axis="y")


def fig_cycles(page: Page, bags: list[BagRow]) -> None:
    """Cycle and motion time [s] per bag, coloured by final method, manual handling marked."""
    plt = pyplot()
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
        ax.axhline(mean_or_nan([getattr(b.report, key) for b in moved]), ls=":", color="k", lw=1.0,
                   label=f"mean {mean_or_nan([getattr(b.report, key) for b in moved]):.3f} s")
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
    plt = pyplot()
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
    plt = pyplot()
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
