"""``aostp study jump-curves``: the chapter-9 jump figures and the approximation error.

Reads the course files ``docs/results/reproduction/jump-curves-N.json`` (written by ``aostp
db jumps --scenario N --curves FILE``, aostp_planner/database/jump_curves.py) or, where one
is missing (and always with ``quick``, into build/jump-curves/), computes it; reads the
approximation error ``docs/results/reproduction/approximation-error.json`` (``aostp db
approx-error``) if present. Prints per scenario our largest jump heights outside
singularity intervals against the printed Tables 9.1-9.5 and the approximation-error
distributions; :func:`draw` writes per scenario the figures of sections 9.1.1-9.1.3 (ours,
with the printed maxima marked), Fig. 8.44 (e_0, e_1), the inside errors of database 2 and
the error distributions.
"""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any

import numpy as np

REPO_ROOT = Path(__file__).resolve().parents[3]
SCENARIOS = (2, 4, 5, 6, 7)
CURVES = "docs/results/reproduction/jump-curves-{}.json"
APPROX = "docs/results/reproduction/approximation-error.json"
QUICK_DIR = "build/jump-curves"
QUANTITIES = (("theta_abs_rad", "Delta theta", "rad"),
              ("thetadot_abs_radps", "Delta thetadot", "rad/s"),
              ("A_abs_m", "Delta A", "m"), ("Adot_abs_mps", "Delta Adot", "m/s"))
_DPI = 90


def _compute(scenario: int, path: Path) -> None:
    from aostp_planner.database.jump_curves import jump_curves, load_jump_curve_config
    from aostp_planner.database.lookup import TrajectoryDatabase

    cfg = load_jump_curve_config()
    db = TrajectoryDatabase.load(scenario)
    curves = jump_curves(db, cfg.scenarios[scenario], cfg.time_samples,
                         cfg.coefficient_window, cfg.node_count)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(curves, separators=(",", ":")) + "\n")


def run(quick: bool = False) -> dict[str, Any]:
    """Summaries per scenario; the course files' repository-relative paths under ``files``."""
    started = time.perf_counter()
    files: dict[str, str] = {}
    rows = []
    for sc in ((2, 7) if quick else SCENARIOS):
        rel = f"{QUICK_DIR}/jump-curves-{sc}.json" if quick else CURVES.format(sc)
        path = REPO_ROOT / rel
        if quick or not path.exists():
            _compute(sc, path)
        files[str(sc)] = rel
        cur = json.loads(path.read_text())
        summ, pub = cur["summary"], cur["published"]
        row = {"scenario": sc, "singular_intervals": cur["singular_intervals"],
               "criterion_choice_holds": cur["criterion_choice_holds"],
               "largest_coefficient_jump_at": cur["coefficient_course"].get("max_at"),
               "published_max_at": cur["published_max_at"]}
        for key in ("coeff_rel_max",) + tuple(q for q, _, _ in QUANTITIES):
            row[key] = summ[key]
            row[f"{key}_published"] = pub[key]
            row[f"{key}_ratio"] = pub[key] / summ[key] if summ[key] else None
        row["points"] = [{"at": p["at"], "zone": p["zone"], "snapped": p["snapped"],
                          "maxima": (p["course"] or {}).get("maxima")} for p in cur["points"]]
        row["thetadot_sign_changes"] = [n["thetadot_sign_changes"] for n in cur["nodes"]]
        rows.append(row)
    approx_path = REPO_ROOT / APPROX
    approx = json.loads(approx_path.read_text()) if approx_path.exists() else None
    return {"rows": rows, "files": files, "approximation_error": APPROX if approx else None,
            "text": "\n".join(_text(rows, approx)), "wall_s": time.perf_counter() - started}


def _text(rows: list[dict[str, Any]], approx: dict[str, Any] | None) -> list[str]:
    lines = ["largest jump heights outside singularity intervals on the figures' grid lines, "
             "ours / printed (ratio printed/ours; whole grids: docs/results/jumpsN.json)",
             f"{'sc':>3} {'Delta_r gamma':>22} {'theta rad':>22} {'thetadot rad/s':>22} "
             f"{'A m':>22} {'Adot m/s':>22}"]
    for r in rows:
        cells = []
        for key in ("coeff_rel_max", "theta_abs_rad", "thetadot_abs_radps", "A_abs_m",
                    "Adot_abs_mps"):
            ratio = r[f"{key}_ratio"]
            cells.append(f"{r[key]:.1e}/{r[key + '_published']:.2g} ({ratio:.0f}x)"
                         if ratio else f"{r[key]:.1e}/{r[key + '_published']:.2g}")
        lines.append(f"{r['scenario']:>3} " + " ".join(f"{c:>22}" for c in cells))
    if approx:
        lines.append("approximation error (lookup vs fresh optimum), median / p99 / max")
        for rep in approx["databases"]:
            sc, d = rep["scenario"], rep["distributions"]
            parts = [f"{k} {d[k]['median']:.1e}/{d[k]['p99']:.1e}/{d[k]['max']:.1e}"
                     for k in ("coeff_rel", "objective_gap_pct", "theta_abs_rad", "A_abs_m")
                     if d[k]["n"]]
            lines.append(f"{sc:>3} n={rep['sample']}: " + ", ".join(parts))
    return lines


# -- figures ---------------------------------------------------------------------------------
def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _pos(values: list) -> np.ndarray:
    a = np.array([np.nan if v is None else v for v in values], dtype=float)
    return np.where(a > 0, a, np.nan)


def _save(fig, out_dir: Path, name: str, written: list[Path]) -> None:
    path = out_dir / name
    fig.savefig(path, dpi=_DPI)
    _plt().close(fig)
    written.append(path)


def _mark(ax, value: float, label: str = "printed maximum") -> None:
    ax.axhline(value, color="tab:red", ls="--", lw=1, label=f"{label} {value:g}")


def _fig_coefficient(cur: dict, out_dir: Path, written: list[Path]) -> None:
    plt = _plt()
    sc, name = cur["scenario"], cur["coefficient"]
    line = cur["lines"][cur["coefficient_line"]]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 3.6))
    p = np.array(line["p"], dtype=float)
    out = ~np.array(line["singular"], dtype=bool)
    a1.semilogy(p[out], _pos(line["coeff_rel"])[out], ".", ms=3, label=f"ours, Delta_r {name}")
    if (~out).any():
        a1.semilogy(p[~out], _pos(line["coeff_rel"])[~out], "s", color="tab:green", ms=4,
                    label="ours inside (lookup at midpoint)")
    _mark(a1, cur["published"]["coeff_rel_max"], "printed Delta_r gamma^max")
    for m in cur["published_max_at"]:
        a1.axvline(m, color="tab:red", ls=":", lw=1)
    a1.set_xlabel(f"{cur['direction']} ({cur['coefficient_line']})")
    a1.set_ylabel("relative jump (9.5)")
    a1.set_title(f"Scenario {sc}: Delta_r gamma ({name}) along the line", fontsize=9)
    a1.legend(fontsize=7)
    course = cur["coefficient_course"]
    for i, (p0, x0, p1, xp, x1) in enumerate(course.get("ramps", [])):
        a2.plot([p0, p1], [x0, xp], "-", color="tab:blue", lw=1,
                label="gamma^g (ramp, criterion order)" if i == 0 else None)
        a2.plot([p1, p1], [xp, x1], "-", color="tab:orange", lw=1.5,
                label="jump to the optimum" if i == 0 else None)
        a2.plot([p1], [x1], "o", color="k", ms=2)
    a2.set_xlabel(cur["direction"])
    a2.set_ylabel(f"{name} (free coefficient)")
    a2.set_title(f"around our largest relative jump at {course.get('max_at')}", fontsize=9)
    a2.legend(fontsize=7)
    fig.tight_layout()
    _save(fig, out_dir, f"fig_9_coeff_s{sc}.png", written)


def _fig_line(cur: dict, out_dir: Path, written: list[Path]) -> None:
    plt = _plt()
    sc = cur["scenario"]
    point = cur["points"][0]
    line = cur["lines"][point["line"]]
    j = point["joint"]
    p = np.array(line["p"], dtype=float)
    fig, axes = plt.subplots(1, 4, figsize=(13, 3.2))
    cols = (f"theta_{j}", f"thetadot_{j}", "A", "Adot")
    for ax, col, (key, label, unit) in zip(axes, cols, QUANTITIES, strict=True):
        ax.semilogy(p, _pos(line[col]), ".", ms=3, label="ours, max over t")
        for t, cut in line["cuts"].items():
            q = "theta" if col.startswith("theta_") else "thetadot" if col.startswith(
                "thetadot") else None
            if q:
                ax.semilogy(p, _pos(cut[q]), ".", ms=2, label=f"ours at t = {t} s")
        _mark(ax, cur["published"][key])
        ax.set_title(f"{label}{'_' + str(j) if col.startswith('theta') else ''} [{unit}]",
                     fontsize=9)
        ax.set_xlabel(f"{cur['direction']} ({point['line']})", fontsize=8)
        ax.legend(fontsize=6)
    fig.suptitle(f"Scenario {sc}: jump heights per interval along the line", fontsize=10)
    fig.tight_layout()
    _save(fig, out_dir, f"fig_9_line_s{sc}.png", written)


def _fig_time(cur: dict, out_dir: Path, written: list[Path]) -> None:
    plt = _plt()
    sc = cur["scenario"]
    fig, axes = plt.subplots(1, 4, figsize=(13, 3.2))
    styles = {"outside": "-", "inside": "--"}
    for k, point in enumerate(cur["points"]):
        c = point["course"]
        if c is None:
            continue
        t = np.array(c["t"])
        j = point["joint"]
        where = ", ".join(f"{v:g}" for v in c["values"].values())
        lab = f"{point['zone']} (printed), ours at {where}{' snapped' if point['snapped'] else ''}"
        series = (np.array(c["theta"])[j - 1], np.array(c["thetadot"])[j - 1], c["A"], c["Adot"])
        for ax, y in zip(axes, series, strict=True):
            ax.semilogy(t, _pos(list(y)), styles[point["zone"]], lw=1, color=f"C{k}", label=lab)
    worst = next(iter(cur["worst"].values()), None)
    if worst is not None:
        j = cur["points"][0]["joint"]
        series = (np.array(worst["theta"])[j - 1], np.array(worst["thetadot"])[j - 1],
                  worst["A"], worst["Adot"])
        for ax, y in zip(axes, series, strict=True):
            ax.semilogy(worst["t"], _pos(list(y)), ":", color="k", lw=1,
                        label=f"ours, largest on the line ({worst['p']:g})")
    for ax, (key, label, unit) in zip(axes, QUANTITIES, strict=True):
        _mark(ax, cur["published"][key])
        ax.set_title(f"{label} [{unit}] over t", fontsize=9)
        ax.set_xlabel("t [s]")
        ax.legend(fontsize=5)
    fig.suptitle(f"Scenario {sc}: time courses of the jump heights at the printed points "
                 f"(joint {cur['points'][0]['joint']})", fontsize=10)
    fig.tight_layout()
    _save(fig, out_dir, f"fig_9_time_s{sc}.png", written)


def _fig_nodes(cur: dict, out_dir: Path, written: list[Path]) -> None:
    plt = _plt()
    sc = cur["scenario"]
    fig, axes = plt.subplots(1, 4, figsize=(13, 3.2))
    for k, node in enumerate(cur["nodes"]):
        t = node["t"]
        lab = ", ".join(f"{v:g}" for v in node["values"].values())
        qd = np.array(node["thetadot"])
        axes[0].plot(t, qd[1], color=f"C{k}", lw=1, label=f"thetadot_2 at {lab}")
        axes[0].plot(t, qd[2], color=f"C{k}", lw=1, ls="--", label=f"thetadot_3 at {lab}")
        axes[1].plot(t, node["tcp_norm"], color=f"C{k}", lw=1.5, label=f"|A| at {lab}")
        axes[2].plot(t, node["tcp_speed"], color=f"C{k}", lw=1.5, label=f"|Adot| at {lab}")
        if k == 0:
            for i, comp in enumerate("xyz"):
                axes[1].plot(t, node["tcp"][i], lw=0.8, ls=":", label=comp)
                axes[2].plot(t, node["tcp_velocity"][i], lw=0.8, ls=":", label=f"v_{comp}")
            axes[3].plot(t, qd[0], lw=1, label="thetadot_1")
            axes[3].plot(t, qd[1], lw=1, label="thetadot_2")
            axes[3].plot(t, qd[2], lw=1, label="thetadot_3")
    axes[0].axhline(0.0, color="k", lw=0.5)
    titles = ("joint velocities 2, 3 [rad/s]", "TCP position [m]", "TCP velocity [m/s]",
              "joint velocities at the first node")
    for ax, title in zip(axes, titles, strict=True):
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("t [s]")
        ax.legend(fontsize=5)
    fig.suptitle(f"Scenario {sc}: optima of neighbouring grid points (SQP, database)",
                 fontsize=10)
    fig.tight_layout()
    _save(fig, out_dir, f"fig_9_nodes_s{sc}.png", written)


def _fig_8_44(curves: dict[int, dict], out_dir: Path, written: list[Path]) -> None:
    plt = _plt()
    scs = [sc for sc in (2, 4, 5) if sc in curves]
    if not scs:
        return
    fig, axes = plt.subplots(1, len(scs), figsize=(4.3 * len(scs), 3.3), squeeze=False)
    for ax, sc in zip(axes[0], scs, strict=True):
        cur = curves[sc]
        line = cur["lines"][cur["coefficient_line"]]
        p = np.array(line["p"], dtype=float)
        out = ~np.array(line["singular"], dtype=bool)
        ax.semilogy(p[out], np.abs(np.array(line["e0"], dtype=float))[out], ".", ms=2,
                    label="|e_0| (8.10)")
        ax.semilogy(p[out], np.abs(np.array(line["e1"], dtype=float))[out], ".", ms=2,
                    label="|e_1| (8.11)")
        ax.set_title(f"Scenario {sc}: {cur['coefficient']} at the right node", fontsize=9)
        ax.set_xlabel(f"{cur['direction']} ({cur['coefficient_line']})", fontsize=8)
        ax.legend(fontsize=7)
    fig.tight_layout()
    _save(fig, out_dir, "fig_8_44.png", written)


def _fig_9_2(curves: dict[int, dict], out_dir: Path, written: list[Path]) -> None:
    plt = _plt()
    scs = [sc for sc in (2, 4, 5) if sc in curves]
    if not scs:
        return
    fig, ax = plt.subplots(figsize=(10, 3.4))
    names = curves[scs[0]]["coefficient_names"]
    x = np.arange(len(names))
    w = 0.8 / len(scs)
    for k, sc in enumerate(scs):
        cur = curves[sc]
        line = cur["lines"][cur["coefficient_line"]]
        ax.bar(x + k * w, _pos(line["per_coefficient_max"]), w, label=f"scenario {sc} (ours)")
        ax.axhline(cur["published"]["coeff_rel_max"], color=f"C{k}", ls="--", lw=1,
                   label=f"scenario {sc} printed max")
    ax.set_yscale("log")
    ax.set_xticks(x + 0.4 - w / 2, names, rotation=60, fontsize=7)
    ax.set_ylabel("largest Delta_r gamma_k outside")
    ax.set_title("Scenarios 2, 4, 5: largest relative jump per coefficient along the line",
                 fontsize=9)
    ax.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    _save(fig, out_dir, "fig_9_2.png", written)


def _fig_inside(cur: dict, out_dir: Path, written: list[Path]) -> None:
    plt = _plt()
    line = cur["lines"][cur["coefficient_line"]]
    inside = [k for k, s in enumerate(line["singular"]) if s]
    if not inside:
        return
    fig, ax = plt.subplots(figsize=(6, 3.2))
    labels = [f"{line['p'][k]:g}" for k in inside]
    x = np.arange(len(inside))
    j = cur["points"][0]["joint"]
    for off, (col, lab) in enumerate((("coeff_rel_max", "Delta_r gamma max"),
                                      (f"theta_{j}", f"Delta theta_{j} [rad]"),
                                      ("A", "Delta A [m]"))):
        ax.bar(x + 0.27 * off, [line[col][k] for k in inside], 0.27, label=lab)
    ax.set_yscale("log")
    ax.set_xticks(x + 0.27, labels)
    ax.set_xlabel(f"{cur['direction']} (midpoints of our singularity intervals)")
    ax.set_title(f"Scenario {cur['scenario']}: lookup vs true optimum inside singularity "
                 "intervals (printed: 0, a full solve)", fontsize=8)
    ax.legend(fontsize=7)
    fig.tight_layout()
    _save(fig, out_dir, f"fig_9_inside_s{cur['scenario']}.png", written)


def _fig_approx(approx: dict, out_dir: Path, written: list[Path]) -> None:
    plt = _plt()
    keys = (("coeff_rel", "relative coefficient error"),
            ("objective_gap_pct", "objective gap [%]"), ("runtime_gap_pct", "run-time gap [%]"),
            ("theta_abs_rad", "Delta theta [rad]"), ("A_abs_m", "Delta A [m]"),
            ("Adot_abs_mps", "Delta Adot [m/s]"))
    reps = {str(r["scenario"]): r for r in approx["databases"]}
    dbs = sorted(reps, key=int)
    fig, axes = plt.subplots(1, len(keys), figsize=(15, 3.4))
    for ax, (key, label) in zip(axes, keys, strict=True):
        for k, sc in enumerate(dbs):
            d = reps[sc]["distributions"][key]
            if not d["n"]:
                continue
            stats = [abs(d[s]) for s in ("median", "p90", "p99", "max")]
            ax.plot([k] * 4, stats, "-", color="0.7", lw=3)
            for s, mk in zip(stats, ("o", "^", "s", "x"), strict=True):
                ax.plot([k], [s], mk, color=f"C{k}", ms=5)
        ax.set_yscale("log")
        ax.set_xticks(range(len(dbs)), [f"DB {s}" for s in dbs], fontsize=7)
        ax.set_title(label, fontsize=9)
    axes[0].plot([], [], "o", color="k", label="median")
    axes[0].plot([], [], "^", color="k", label="p90")
    axes[0].plot([], [], "s", color="k", label="p99")
    axes[0].plot([], [], "x", color="k", label="max")
    axes[0].legend(fontsize=6)
    fig.suptitle("Approximation error: the lookup against a fresh optimum at interval midpoints "
                 "and cell centres (|value|)", fontsize=10)
    fig.tight_layout()
    _save(fig, out_dir, "fig_approximation_error.png", written)


def draw(result: dict[str, Any], out_dir: Path) -> list[Path]:
    """The PNGs listed in the module docstring, from the course files the result names."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    written: list[Path] = []
    curves = {int(sc): json.loads((REPO_ROOT / rel).read_text())
              for sc, rel in result["files"].items()}
    for cur in curves.values():
        _fig_coefficient(cur, out_dir, written)
        _fig_line(cur, out_dir, written)
        _fig_time(cur, out_dir, written)
        _fig_nodes(cur, out_dir, written)
        _fig_inside(cur, out_dir, written)
    _fig_8_44(curves, out_dir, written)
    _fig_9_2(curves, out_dir, written)
    if result.get("approximation_error"):
        path = REPO_ROOT / result["approximation_error"]
        if path.exists():
            _fig_approx(json.loads(path.read_text()), out_dir, written)
    return written
