"""``aostp study as-published``: singularity intervals of the seed-faithful builds against
Tables 8.1-8.4 (sections 8.1-8.3) and the normal build.

The dissertation solved every grid point by SQP from one fixed start vector (section 13.4.3,
step A); the normal build (multistart anchors, continuation, best-of) keeps every point on
the best branch it finds and has almost no interval that violates criterion (8.7). The
builds listed in config/as_published.yaml (``aostp db build --as-published MODE``,
aostp_planner/database/as_published.py) are read here, nothing is solved: per build the
(8.7) intervals per grid line, split into steep ones (a coefficient slope above the absolute
bound 10, a jump between branches) and relative-only ones (the 5 % bound, e.g. a coefficient
passing through zero), the failed points, how many optima are worse / better than the
normal build's at the same node, the jump maxima if ``aostp db jumps`` was run, and the
CPU time. Builds of one scenario and mode are pooled and scaled to the full grid by the
interval count; where the table breaks the count down per line, the published count of the
same lines is the comparison.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import Any

import numpy as np

from aostp_common.config_schema import at_least, load, setting

CONFIG_FILE = Path(__file__).resolve().parent / "config" / "as_published.yaml"
REPO_ROOT = Path(__file__).resolve().parents[3]
SCENARIOS = (2, 4, 5, 6, 7)
#: Relative objective difference above which two optima at one node are different branches
#: (database/build.py: the same optimum along different paths differs by up to ~1e-6).
BRANCH_REL = 1e-5


@dataclass(frozen=True)
class RunEntry:
    """One as-published build."""

    scenario: int = setting("", choices=SCENARIOS)
    mode: str = setting(choices=("independent", "continuation"))
    axes: Mapping[str, tuple[float, float, float]] = setting(
        "kg or rad", optional=True, default_factory=lambda: MappingProxyType({}),
        doc="the grid cut to these axes: (start, stop, step)")
    solver_tol: float = setting("1", at_least(0.0), optional=True, default=0.0,
                                doc="IPOPT tolerance of --solver-tol (0: the config's)")


@dataclass(frozen=True)
class PublishedTable:
    """One of Tables 8.1-8.4 as printed."""

    table: str = setting(doc="table number")
    total: int = setting("", at_least(0), doc="the total the text states")
    intervals: int = setting("", at_least(1), doc="intervals of the full grid along the lines")
    line_axis: str = setting(doc="the axis whose values name the table's rows ('' : none)")
    line_values: tuple[float, ...] = setting("kg or rad", doc="values of line_axis per row")
    line_counts: tuple[int, ...] = setting("", at_least(0), doc="intervals per row")
    row_intervals: int = setting("", at_least(1), doc="grid intervals a row counts over")


@dataclass(frozen=True)
class AsPublishedConfig:
    """``config/as_published.yaml``."""

    directory: str = setting(doc="folder of the builds, repository-relative")
    normal_jumps: str = setting(doc="the normal build's jumps JSON, {scenario} replaced")
    runs: Mapping[str, RunEntry] = setting()
    published: Mapping[int, PublishedTable] = setting()


def load_as_published_config(path: Path | str | None = None) -> AsPublishedConfig:
    """Load ``config/as_published.yaml`` (or ``path``); ConfigError names a bad key."""
    return load(AsPublishedConfig, path if path is not None else CONFIG_FILE,
                root="as_published")


def build_command(run_id: str, entry: RunEntry, directory: str) -> str:
    axes = "".join(f" --axis {k}={a:g}:{b:g}:{s:g}" for k, (a, b, s) in entry.axes.items())
    tol = f" --solver-tol {entry.solver_tol:g}" if entry.solver_tol else ""
    return (f"nice -n 15 aostp db build --scenario {entry.scenario} --as-published "
            f"{entry.mode}{axes}{tol} --output {directory}/{run_id}.npz")


def jumps_command(run_id: str, entry: RunEntry, directory: str) -> str:
    axes = "".join(f" --axis {k}={a:g}:{b:g}:{s:g}" for k, (a, b, s) in entry.axes.items())
    return (f"nice -n 15 aostp db jumps --scenario {entry.scenario} --path "
            f"{directory}/{run_id}.npz{axes} --offgrid 0 --inside-limit 10 --json "
            f"> {directory}/{run_id}.jumps.json")


# -- pure pieces ----------------------------------------------------------------------------
def classify_intervals(x: np.ndarray, p: np.ndarray, ok: np.ndarray) -> dict[str, int]:
    """(8.7) intervals of one line, x (n, K) along p (n,), only where both nodes are verified
    (ok (n,) bool): ``singular``, of them ``steep`` (some coefficient's slope above the
    absolute bound) and ``relative_only``; ``failed`` = intervals with a failed node."""
    from aostp_planner.database.criteria import ABS_SLOPE, singular_intervals

    both = ok[:-1] & ok[1:]
    sing = singular_intervals(x, p) & both
    steep = sing & np.any(np.abs(np.diff(x, axis=0) / np.diff(p)[:, None]) > ABS_SLOPE, axis=1)
    return {"singular": int(sing.sum()), "steep": int(steep.sum()),
            "relative_only": int((sing & ~steep).sum()), "failed": int((~both).sum()),
            "intervals": len(p) - 1}


def published_for(table: PublishedTable, lines: list[dict[str, float]]) -> float | None:
    """The published count expected on the sampled lines: each line (its value of
    ``line_axis``, its ``intervals``) takes its row's count times the share of the row's
    ``row_intervals`` it covers (a window of a line, one of the 11 lines of a Table 8.4
    slice); None where the table has no rows (Table 8.1: scale the total instead)."""
    if not table.line_axis or not table.line_counts:
        return None
    rows = dict(zip((round(v, 6) for v in table.line_values), table.line_counts, strict=True))
    return float(sum(rows[round(line[table.line_axis], 6)] * line["intervals"]
                     / table.row_intervals for line in lines))


# -- one build ------------------------------------------------------------------------------
def _spec(entry: RunEntry):
    from aostp_planner.config import default_config
    from aostp_planner.database.spec import default_grids
    from aostp_planner.database.variants import make_variant

    _, spec = make_variant(default_config(), default_grids()[entry.scenario],
                           axes=dict(entry.axes) or None)
    return spec


def _normal_rows(spec, full) -> np.ndarray:
    """Flat indices in the full grid ``full`` of the nodes of the sub-grid ``spec``."""
    index = []
    for pt in spec.points:
        k = [int(round((v - a.start) / a.step)) for v, a in zip(pt, full.axes, strict=True)]
        index.append(int(np.ravel_multi_index(k, full.shape)))
    return np.array(index)


def evaluate_run(run_id: str, entry: RunEntry, cfg: AsPublishedConfig) -> dict[str, Any]:
    """Figures of one build file (``built: False`` if it is missing)."""
    from aostp_planner.database.spec import default_grids
    from aostp_planner.database.storage import default_path, read_manifest

    directory = REPO_ROOT / cfg.directory
    path = directory / f"{run_id}.npz"
    out: dict[str, Any] = {"id": run_id, "scenario": entry.scenario, "mode": entry.mode,
                           "solver_tol": entry.solver_tol or None,
                           "axes": {k: list(v) for k, v in entry.axes.items()},
                           "command": build_command(run_id, entry, cfg.directory),
                           "built": path.exists()}
    if not path.exists():
        return out
    spec = _spec(entry)
    full = default_grids()[entry.scenario]
    manifest = read_manifest(path)
    with np.load(path) as data:
        x, status, objective = data["x"], data["status"], data["objective"]
    normal = None
    shipped = default_path(entry.scenario)
    if shipped.exists():
        with np.load(shipped) as data:
            rows = _normal_rows(spec, full)
            normal = (data["x"][rows], data["status"][rows], data["objective"][rows])
    p_all = spec.points[:, spec.direction_index]
    cross = [a.name for a in spec.axes if a.name != spec.direction]
    lines, normal_lines = [], []
    for line in spec.lines():
        head = {n: float(spec.points[line[0], spec.axis_names.index(n)]) for n in cross}
        counts = classify_intervals(x[line], p_all[line], status[line] == 0)
        lines.append({**head, **counts})
        if normal is not None:
            normal_lines.append(classify_intervals(normal[0][line], p_all[line],
                                                   normal[1][line] == 0)["singular"])
    out.update({
        "points": int(spec.size), "failed": int((status != 0).sum()),
        "intervals": sum(ln["intervals"] for ln in lines),
        "singular": sum(ln["singular"] for ln in lines),
        "steep": sum(ln["steep"] for ln in lines),
        "relative_only": sum(ln["relative_only"] for ln in lines),
        "failed_intervals": sum(ln["failed"] for ln in lines),
        "per_line": lines,
        "wall_s": round(float(manifest.get("wall_seconds", 0.0)), 1),
        "cpu_s": round(float(manifest.get("cpu_seconds", 0.0)), 1),
        "built_tol": manifest.get("solver_tol"),
    })
    if normal is not None:
        ok = (status == 0) & (normal[1] == 0)
        rel = (objective - normal[2]) / np.abs(normal[2])
        out["normal_singular"] = int(sum(normal_lines))
        out["worse_than_normal"] = int(np.sum(ok & (rel > BRANCH_REL)))
        out["better_than_normal"] = int(np.sum(ok & (rel < -BRANCH_REL)))
    jumps = directory / f"{run_id}.jumps.json"
    # a --solver-tol build has another config hash: ``aostp db jumps`` refuses it
    out["jumps_command"] = (None if entry.solver_tol else
                            jumps_command(run_id, entry, cfg.directory))
    if jumps.exists():
        report = json.loads(jumps.read_text())
        out["jumps"] = {block: {k: v for k, v in report[block].items()}
                        for block in ("outside", "inside", "offgrid") if block in report}
        out["jumps_singular_intervals"] = report.get("singular_intervals")
    return out


def summarise(runs: list[dict[str, Any]], cfg: AsPublishedConfig) -> list[dict[str, Any]]:
    """Per scenario and mode: the pooled builds, scaled to the full grid, against the
    published count (of the same lines where the table has rows) and the normal build."""
    out = []
    for scenario in SCENARIOS:
        table = cfg.published[scenario]
        normal_file = REPO_ROOT / cfg.normal_jumps.format(scenario=scenario)
        normal_full = (json.loads(normal_file.read_text()).get("singular_intervals")
                       if normal_file.exists() else None)
        keys = sorted({(r["mode"], r["solver_tol"] or 0.0) for r in runs
                       if r["scenario"] == scenario}, key=lambda k: (k[0] != "independent", k))
        for mode, tol in keys:
            group = [r for r in runs if r["scenario"] == scenario and r["mode"] == mode
                     and (r["solver_tol"] or 0.0) == tol and r.get("built")]
            if not group:
                continue
            n_int = sum(r["intervals"] for r in group)
            sing = sum(r["singular"] for r in group)
            lines = [ln for r in group for ln in r["per_line"]]
            same_lines = published_for(table, lines)
            scaled = sing * table.intervals / n_int
            compare = same_lines if same_lines is not None else table.total * n_int / \
                table.intervals
            row = {
                "scenario": scenario, "mode": mode, "solver_tol": tol or None,
                "solver": f"tol {tol:g}" if tol else "default",
                "table": table.table,
                "runs": [r["id"] for r in group], "points": sum(r["points"] for r in group),
                "intervals": n_int, "full_intervals": table.intervals,
                "sampled_fraction": round(n_int / table.intervals, 4),
                "singular": sing, "steep": sum(r["steep"] for r in group),
                "relative_only": sum(r["relative_only"] for r in group),
                "failed": sum(r["failed"] for r in group),
                "failed_intervals": sum(r["failed_intervals"] for r in group),
                "scaled_singular": round(scaled, 1), "published": table.total,
                "published_same_sample": round(compare, 1),
                "ratio": round(sing / compare, 2) if compare > 0 else None,
                "ratio_scaled": round(scaled / table.total, 2) if table.total else None,
                "normal_same_sample": sum(r.get("normal_singular", 0) for r in group),
                "normal_full": normal_full,
                "worse_than_normal": sum(r.get("worse_than_normal", 0) for r in group),
                "better_than_normal": sum(r.get("better_than_normal", 0) for r in group),
                "cpu_s": round(sum(r["cpu_s"] for r in group), 1),
                "wall_s": round(sum(r["wall_s"] for r in group), 1),
            }
            ratio = row["ratio"]
            row["within_factor_2"] = (sing == 0 if compare == 0 else
                                      ratio is not None and 0.5 <= ratio <= 2.0)
            out.append(row)
    return out


def _mode(row: dict[str, Any]) -> str:
    return row["mode"] + (f" tol {row['solver_tol']:g}" if row.get("solver_tol") else "")


def _text(summary: list[dict[str, Any]]) -> str:
    head = (f"{'DB':>3} {'mode':>22} {'pts':>5} {'sampled':>8} {'sing':>5} {'steep':>5} "
            f"{'rel':>4} {'fail':>4} {'pub(same)':>9} {'ratio':>6} {'scaled':>7} {'pub':>4} "
            f"{'normal(same)':>12} {'normal':>6} {'worse':>5} {'cpu s':>7}")
    rows = [head]
    for r in summary:
        rows.append(
            f"{r['scenario']:>3} {_mode(r):>22} {r['points']:>5} "
            f"{100 * r['sampled_fraction']:>7.1f}% {r['singular']:>5} {r['steep']:>5} "
            f"{r['relative_only']:>4} {r['failed']:>4} {r['published_same_sample']:>9} "
            f"{r['ratio'] if r['ratio'] is not None else '-':>6} {r['scaled_singular']:>7} "
            f"{r['published']:>4} {r['normal_same_sample']:>12} "
            f"{r['normal_full'] if r['normal_full'] is not None else '-':>6} "
            f"{r['worse_than_normal']:>5} {r['cpu_s']:>7}")
    return "\n".join(rows)


def run(quick: bool = False) -> dict[str, Any]:
    """Read every build of config/as_published.yaml (quick: the same, nothing is solved)."""
    import time

    started = time.perf_counter()
    cfg = load_as_published_config()
    runs = [evaluate_run(k, v, cfg) for k, v in cfg.runs.items()]
    summary = summarise(runs, cfg)
    return {"runs": runs, "rows": summary, "text": _text(summary),
            "published_row_sums": {str(k): sum(t.line_counts) for k, t in
                                   cfg.published.items() if t.line_counts},
            "wall_s": round(time.perf_counter() - started, 2)}


def draw(result: dict[str, Any], out_dir: Path) -> list[Path]:
    """fig_as_published_counts.png: (8.7) intervals per scenario, published (of the same
    sample) / normal build / as-published modes, on the sampled lines."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = result["rows"]
    if not rows:
        return []
    out_dir.mkdir(parents=True, exist_ok=True)
    labels = [f"DB {r['scenario']}\n{_mode(r)}" for r in rows]
    pos = np.arange(len(rows))
    fig, ax = plt.subplots(figsize=(8, 3.6))
    width = 0.27
    ax.bar(pos - width, [r["published_same_sample"] for r in rows], width, label="published")
    ax.bar(pos, [r["normal_same_sample"] for r in rows], width, label="normal build")
    ax.bar(pos + width, [r["singular"] for r in rows], width, label="as-published build")
    ax.set_xticks(pos, labels, fontsize=7)
    ax.set_ylabel("(8.7) intervals on the sampled lines")
    ax.legend(fontsize=7)
    fig.tight_layout()
    path = out_dir / "fig_as_published_counts.png"
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return [path]
