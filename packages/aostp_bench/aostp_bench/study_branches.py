"""``aostp study branches``: maps of the local-optimum branches of the AOSTP NLP.

The NLP (dissertation section 8.1, objective k_t t_f + k_e E) has several local optima at
one input; a database stores one per grid point (build: multistart anchors, continuation,
best-of) and the criterion (8.7) flags the intervals where the stored optimum jumps from
one branch to another. This study lists, per sampled point of a parameter line, every
distinct verified local optimum met by

- a cold multistart (:meth:`AostpSolver.local_optima`, problem.py ``multistart_guesses``),
- warm continuation from each optimum of the left neighbour and, in a second pass, of the
  right neighbour (continuation both ways finds branches the cold starts miss),
- the stored optimum of the database at that point (marked; DB 2, 4 and 5 lines),

with objective, t_f [s] and energy [V^2 s] (stage 1: the stage-1 part only), and which one
is the best and which one the database stores. Lines: DB 2 (stage 0, deterministic mass),
one line of DB 4 (mean over a fixed sigma_0) and of DB 5 (stage 1 from theta_0R at t_1),
and the robust stage-0 sigma sweep of the control-effort study (Figs. 10.19/10.20): means
5/7.5/10 kg over sigma_0 = 0..20 kg, with that study's warm chain (deterministic plan, then
sigma 5, 10, 15, 20 kg each from the previous x) as one more source, and the control effort
at the extreme realised masses of the chain's and of the best plan at ``effort_sigma``.

Sampling, tolerances and lines: ``config/branches.yaml``. Edge cases: a point where no
start verifies has an empty optimum list (best and stored None); a stored optimum that
matches no other is its own entry (source ``stored`` only).
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from aostp_bench import peers as P
from aostp_common.config_schema import POSITIVE, Range, load, setting

CONFIG_FILE = Path(__file__).resolve().parent / "config" / "branches.yaml"


# -- configuration ------------------------------------------------------------------------------
@dataclass(frozen=True)
class GroupingSettings:
    """When two optima count as one."""

    objective_tol: float = setting("1", POSITIVE, doc="objective difference of one optimum")
    t_f_tol_s: float = setting("s", POSITIVE, doc="end-time difference of one optimum")
    max_branches: int = setting("1", Range(1, 50), doc="optima continued per point")
    switch_t_f_s: float = setting("s", POSITIVE, doc="t_f jump between neighbours that "
                                  "counts as a branch switch")


@dataclass(frozen=True)
class LineSettings:
    """One line of a database: the sampled grid points."""

    scenario: int = setting("1", Range(2, 7), doc="database (grids.yaml)")
    fixed: Mapping[str, float] = setting("kg", doc="the other axes' values on the line")
    every: int = setting("1", Range(1, None), doc="every k-th grid point sampled")
    multistart_every: int = setting("1", Range(1, None), doc="a multistart every k-th sample")
    include: tuple[float, ...] = setting("kg", doc="direction values always sampled")


@dataclass(frozen=True)
class LinesSettings:
    db2: LineSettings = setting()
    db4: LineSettings = setting()
    db5: LineSettings = setting()


@dataclass(frozen=True)
class SigmaSweepSettings:
    """The robust stage-0 sweep over sigma_0 at the control-effort study's means."""

    means: tuple[float, ...] = setting("kg", Range(0.0, None), doc="mass means")
    sigma_step: float = setting("kg", POSITIVE, doc="sigma_0 step from 0")
    sigma_max: float = setting("kg", POSITIVE, doc="largest sigma_0")
    multistart_sigmas: tuple[float, ...] = setting("kg", Range(0.0, None),
                                                   doc="sigma_0 with a cold multistart")
    chain_sigmas: tuple[float, ...] = setting("kg", POSITIVE,
                                              doc="study_control_effort's warm chain")
    fast_t_f_max_s: float = setting("s", POSITIVE, doc="fast branch: t_f below this")
    effort_sigma: float = setting("kg", POSITIVE, doc="sigma_0 of the effort comparison")
    quick_means: tuple[float, ...] = setting("kg", Range(0.0, None), doc="--quick means")
    quick_sigmas: tuple[float, ...] = setting("kg", Range(0.0, None), doc="--quick sigma_0")


@dataclass(frozen=True)
class BranchesConfig:
    """``config/branches.yaml``."""

    grouping: GroupingSettings = setting()
    lines: LinesSettings = setting()
    sigma_sweep: SigmaSweepSettings = setting()


def load_branches_config(path: Path | str | None = None) -> BranchesConfig:
    """Load ``config/branches.yaml`` (or ``path``); ConfigError names a bad key."""
    return load(BranchesConfig, path if path is not None else CONFIG_FILE, root="branches")


# -- grouping (pure) ------------------------------------------------------------------------------
def candidate(sol: Any, source: str) -> dict[str, Any]:
    """A candidate optimum from a Solution: objective, t_f [s], energy [V^2 s], source."""
    return {"objective": float(sol.objective), "t_f": float(sol.t_f),
            "energy": float(sol.energy), "verified": bool(sol.verified), "source": source,
            "_solution": sol}


def distinct_optima(candidates: Sequence[Mapping[str, Any]], objective_tol: float,
                    t_f_tol: float) -> list[dict[str, Any]]:
    """The distinct verified optima among ``candidates``, ascending objective.

    Candidates are taken in ascending objective; one joins the first optimum whose objective
    lies within ``objective_tol`` and whose t_f within ``t_f_tol`` [s] of its own, else it
    opens a new one. Each optimum keeps the values of its least-objective member, the sorted
    set of ``sources`` and the number of members (``count``); ``_solution`` is the first
    member's that has one (for continuation). Unverified candidates are left out.
    """
    groups: list[dict[str, Any]] = []
    for c in sorted((c for c in candidates if c.get("verified", True)),
                    key=lambda c: c["objective"]):
        for g in groups:
            if (abs(c["objective"] - g["objective"]) <= objective_tol
                    and abs(c["t_f"] - g["t_f"]) <= t_f_tol):
                g["sources"].add(c["source"])
                g["count"] += 1
                if g["_solution"] is None:
                    g["_solution"] = c.get("_solution")
                break
        else:
            groups.append({"objective": c["objective"], "t_f": c["t_f"], "energy": c["energy"],
                           "sources": {c["source"]}, "count": 1,
                           "_solution": c.get("_solution")})
    return groups


def point_record(parameter: float, candidates: Sequence[Mapping[str, Any]],
                 objective_tol: float, t_f_tol: float) -> dict[str, Any]:
    """One point of a map: its distinct optima (JSON-ready), the best (index 0) and the
    index of the stored one (the optimum with source ``stored``; None without one), and
    ``stored_gap`` = stored objective - best objective (>= 0; None without a stored one)."""
    optima = distinct_optima(candidates, objective_tol, t_f_tol)
    stored = next((k for k, o in enumerate(optima) if "stored" in o["sources"]), None)
    return {
        "parameter": float(parameter),
        "optima": [{"objective": o["objective"], "t_f": o["t_f"], "energy": o["energy"],
                    "sources": sorted(o["sources"]), "count": o["count"]} for o in optima],
        "best": 0 if optima else None,
        "stored": stored,
        "stored_gap": (optima[stored]["objective"] - optima[0]["objective"]
                       if stored is not None else None),
        "unverified": sum(1 for c in candidates if not c.get("verified", True)),
    }


def branch_switches(points: Sequence[Mapping[str, Any]], key: str, t_f_tol: float
                    ) -> list[dict[str, float]]:
    """Neighbouring points whose optimum ``key`` (``best`` or ``stored``) jumps in t_f by
    more than ``t_f_tol`` [s]: (left parameter, right parameter, t_f left, t_f right)."""
    out = []
    for a, b in zip(points, points[1:], strict=False):
        ia, ib = a[key], b[key]
        if ia is None or ib is None:
            continue
        ta, tb = a["optima"][ia]["t_f"], b["optima"][ib]["t_f"]
        if abs(tb - ta) > t_f_tol:
            out.append({"from": a["parameter"], "to": b["parameter"], "t_f_from": ta,
                        "t_f_to": tb})
    return out


# -- continuation along a line ----------------------------------------------------------------
def branch_line(solver: Any, inputs: Sequence[Any], parameters: Sequence[float],
                cold: Sequence[bool], seeds: Sequence[Sequence[dict[str, Any]]],
                grouping: GroupingSettings) -> tuple[list[dict[str, Any]], list[list[Any]]]:
    """The map of one line: per point the candidates of ``seeds`` (e.g. the stored optimum,
    a warm chain), of a cold multistart where ``cold``, and of warm solves from every
    optimum (at most ``max_branches``) of the left, then (second pass) of the right
    neighbour; returns :func:`point_record` per point and per point the Solutions of its
    distinct optima (same order; None where a member had none)."""
    n = len(inputs)
    cands: list[list[dict[str, Any]]] = [list(s) for s in seeds]
    tol = (grouping.objective_tol, grouping.t_f_tol_s)
    for i in range(n):
        if cold[i]:
            cands[i] += [candidate(s, "cold") for s in solver.local_optima(inputs[i])]

    def reps(i: int) -> list[Any]:
        optima = distinct_optima(cands[i], *tol)[:grouping.max_branches]
        return [o["_solution"] for o in optima if o["_solution"] is not None]

    for order, source, step in ((range(1, n), "left", -1), (range(n - 2, -1, -1), "right", 1)):
        for i in order:
            for rep in reps(i + step):
                cands[i].append(candidate(solver.solve(inputs[i], warm=rep), source))
    records = [point_record(p, c, *tol) for p, c in zip(parameters, cands, strict=True)]
    return records, [[o["_solution"] for o in distinct_optima(c, *tol)] for c in cands]


def _line_nodes(db: Any, line: LineSettings, quick: bool) -> list[int]:
    """Grid nodes of the line (ascending in the direction axis), sampled every ``every``,
    plus the ``include`` values (quick: those only); failed nodes left out."""
    from aostp_planner.database.build import STATUS_OK

    c, spec = db.contents, db.spec
    names = spec.axis_names
    d = spec.direction_index
    sel = np.ones(len(c.inputs), dtype=bool)
    for name, value in line.fixed.items():
        if name not in names or name == spec.direction:
            raise ValueError(f"DB {line.scenario}: fixed axis {name!r} is not a cross axis of "
                             f"{names}")
        sel &= np.abs(c.inputs[:, names.index(name)] - value) < 1e-9
    nodes = np.where(sel)[0]
    if nodes.size == 0:
        raise ValueError(f"DB {line.scenario}: no grid line with {dict(line.fixed)}")
    nodes = nodes[np.argsort(c.inputs[nodes, d])]
    values = c.inputs[nodes, d]
    picked = {int(k) for k in np.argmin(np.abs(values[:, None] - np.array(line.include)),
                                        axis=0)} if line.include else set()
    if not quick:
        picked |= set(range(0, len(nodes), line.every)) | {len(nodes) - 1}
    return [int(nodes[k]) for k in sorted(picked) if c.status[nodes[k]] == STATUS_OK]


def db_line(solver: Any, line: LineSettings, grouping: GroupingSettings,
            quick: bool) -> dict[str, Any]:
    """The branch map of one database line, with the stored optimum of every grid node of
    the line (t_f, objective) for reference."""
    from aostp_planner.database.lookup import TrajectoryDatabase

    db = TrajectoryDatabase.load(line.scenario, solver=solver)
    c, spec = db.contents, db.spec
    d = spec.direction_index
    nodes = _line_nodes(db, line, quick)
    include = set(_line_nodes(db, line, True))
    names = spec.axis_names
    inputs, seeds, cold = [], [], []
    for k, node in enumerate(nodes):
        inp = db.input_for(dict(zip(names, (float(v) for v in c.inputs[node]), strict=True)))
        inputs.append(inp)
        stored = db._stored_solution(node, inp)
        seeds.append([candidate(stored, "stored")] if stored is not None else [])
        cold.append(node in include or k % line.multistart_every == 0)
    points, _ = branch_line(solver, inputs, [float(c.inputs[n, d]) for n in nodes], cold,
                            seeds, grouping)
    every_node = _line_nodes(db, LineSettings(line.scenario, line.fixed, 1, 1, ()), False)
    t0 = db.start_state().t
    return {"scenario": line.scenario, "direction": spec.direction, "fixed": dict(line.fixed),
            "points": points, "multistart_at": [p["parameter"] for p, k in zip(points, cold,
                                                                              strict=True) if k],
            "stored_line": {"parameter": [float(c.inputs[n, d]) for n in every_node],
                            "t_f": [t0 + float(c.duration[n]) for n in every_node],
                            "objective": [float(c.objective[n]) for n in every_node]},
            "best_switches": branch_switches(points, "best", grouping.switch_t_f_s),
            "stored_switches": branch_switches(points, "stored", grouping.switch_t_f_s),
            "stored_not_best": sum(1 for p in points if p["stored"] not in (None, 0))}


# -- the sigma sweep of Figs. 10.19/10.20 ---------------------------------------------------------
def _saving(effort: Sequence[float], det: Sequence[float]) -> list[float]:
    """Saving [%] of a plan against the deterministic one at the extreme realised masses
    (first and last), as study_control_effort reports it (0 where the det. effort is 0)."""
    return [100.0 * (1.0 - effort[i] / det[i]) if det[i] > 0 else 0.0
            for i in (0, len(det) - 1)]


def sigma_sweep(solver: Any, sweep: SigmaSweepSettings, grouping: GroupingSettings,
                quick: bool) -> dict[str, Any]:
    """Every local optimum of the robust stage 0 over sigma_0 per mean; the warm chain of
    study_control_effort; where the fast branch (t_f < fast_t_f_max_s) stops being the best
    or is no longer met; the control effort of the chain's and the best plan at
    ``effort_sigma`` against the deterministic plan (FULL_SWEEP realised masses)."""
    cfg = solver.config
    means = sweep.quick_means if quick else sweep.means
    if quick:
        sigmas = list(sweep.quick_sigmas)
    else:
        n = int(math.floor(sweep.sigma_max / sweep.sigma_step + 1e-9))
        sigmas = [round(k * sweep.sigma_step, 9) for k in range(n + 1)]
    masses = P.QUICK_SWEEP if quick else P.FULL_SWEEP
    cell = P.motion_only_cell()
    out = []
    for mean in means:
        det = solver.solve(solver.stage0_input(cfg.mass_model(mean)))
        chain, prev = {}, det
        for sigma in sweep.chain_sigmas:  # exactly study_control_effort's plans
            inp = solver.stage0_input(cfg.mass_model(mean, sigma))
            sol = solver.solve(inp, x0=prev.x)
            if not sol.verified:
                sol = solver.solve(inp, multistart=True)
            chain[sigma] = prev = sol
        inputs = [solver.stage0_input(cfg.mass_model(mean, s) if s > 0 else cfg.mass_model(mean))
                  for s in sigmas]
        seeds = [[candidate(chain[s], "chain")] if s in chain else [] for s in sigmas]
        cold = [quick or s in sweep.multistart_sigmas for s in sigmas]
        points, solutions = branch_line(solver, inputs, sigmas, cold, seeds, grouping)
        for p in points:
            fast = [o for o in p["optima"] if o["t_f"] < sweep.fast_t_f_max_s]
            slow = [o for o in p["optima"] if o["t_f"] >= sweep.fast_t_f_max_s]
            p["fast_best"] = fast[0]["objective"] if fast else None
            p["slow_best"] = slow[0]["objective"] if slow else None
            p["chain"] = next((k for k, o in enumerate(p["optima"]) if "chain" in o["sources"]),
                              None)
        row: dict[str, Any] = {
            "mean": mean, "points": points,
            "chain": {str(s): {"t_f": c.t_f, "objective": c.objective, "verified": c.verified}
                      for s, c in chain.items()},
            "fast_not_best_from": next((p["parameter"] for p in points if p["best"] is not None
                                        and p["optima"][0]["t_f"] >= sweep.fast_t_f_max_s),
                                       None),
            "fast_missing_at": [p["parameter"] for p in points if p["fast_best"] is None]}
        if sweep.effort_sigma in chain and sweep.effort_sigma in sigmas:
            k = sigmas.index(sweep.effort_sigma)
            row["effort"] = _effort_rows(solver, det, chain[sweep.effort_sigma], points[k],
                                         solutions[k], sweep, masses, mean, cell)
        out.append(row)
    return {"sigmas": sigmas, "masses": list(masses), "fast_t_f_max_s": sweep.fast_t_f_max_s,
            "effort_sigma": sweep.effort_sigma, "means": out}


def _effort_rows(solver: Any, det: Any, chained: Any, point: Mapping[str, Any],
                 solutions: Sequence[Any], sweep: SigmaSweepSettings, masses: Sequence[float],
                 mean: float, cell: Any) -> dict[str, Any]:
    """Control effort [V^2 s] over realised masses of the det. plan, the chain's plan, the
    best optimum of the sweep point and its best fast-branch optimum (``point``/``solutions``
    of :func:`branch_line`)."""
    cfg = solver.config
    plans = {"deterministic": det, "chain": chained}
    if solutions and solutions[0] is not None:
        plans["best"] = solutions[0]
    fast = [s for o, s in zip(point["optima"], solutions, strict=True)
            if o["t_f"] < sweep.fast_t_f_max_s and s is not None]
    if fast:
        plans["best_fast"] = fast[0]
    rows, done = {}, {}
    for name, sol in plans.items():
        if id(sol) not in done:  # the best optimum may be the chain's or the fast one
            done[id(sol)] = [P.execute(sol.trajectory, m, cfg, mean, cell)["control_effort"]
                             for m in masses]
        rows[name] = {"t_f": sol.t_f, "objective": sol.objective, "effort": done[id(sol)]}
    for r in rows.values():
        r["saving_percent_at_extremes"] = _saving(r["effort"], rows["deterministic"]["effort"])
    return rows


# -- the study ------------------------------------------------------------------------------------
def run(quick: bool = False) -> dict[str, Any]:
    """All maps (config/branches.yaml); quick: the ``include`` points and the quick sweep."""
    from aostp_planner.solve import AostpSolver

    cfg = load_branches_config()
    solver = AostpSolver()
    started, cpu = time.perf_counter(), time.process_time()
    lines = {}
    for name in ("db2", "db4", "db5"):
        t = time.process_time()
        lines[name] = db_line(solver, getattr(cfg.lines, name), cfg.grouping, quick)
        lines[name]["cpu_s"] = time.process_time() - t
    t = time.process_time()
    sweep = sigma_sweep(solver, cfg.sigma_sweep, cfg.grouping, quick)
    sweep["cpu_s"] = time.process_time() - t
    result = {"study": "branches", "quick": quick, "lines": lines, "sigma_sweep": sweep,
              "grouping": {"objective_tol": cfg.grouping.objective_tol,
                           "t_f_tol_s": cfg.grouping.t_f_tol_s}}
    result["text"] = "\n".join(_text(result))
    result["wall_s"] = time.perf_counter() - started
    result["cpu_s"] = time.process_time() - cpu
    return result


def _text(result: dict[str, Any]) -> list[str]:
    out = []
    for name, line in result["lines"].items():
        pts = line["points"]
        counts = [len(p["optima"]) for p in pts]
        out.append(f"{name.upper()} ({line['direction']}, {line['fixed'] or 'no cross axis'}): "
                   f"{len(pts)} points, {len(line['multistart_at'])} multistarts, "
                   f"{min(counts, default=0)}-{max(counts, default=0)} distinct optima per "
                   f"point; stored not the best at {line['stored_not_best']} points "
                   f"(largest gap {max((p['stored_gap'] or 0.0) for p in pts):.2e})")
        for key in ("stored", "best"):
            for s in line[f"{key}_switches"]:
                out.append(f"  {key} switches branch {s['from']:g} -> {s['to']:g}: "
                           f"t_f {s['t_f_from']:.4f} -> {s['t_f_to']:.4f} s")
    sw = result["sigma_sweep"]
    out.append(f"sigma sweep (fast branch: t_f < {sw['fast_t_f_max_s']} s): per sigma_0 the "
               "best fast / best slow objective (t_f of the best)")
    for row in sw["means"]:
        out.append(f"  mean {row['mean']:g} kg: fast branch not the best from sigma_0 = "
                   f"{row['fast_not_best_from']}; not met at {row['fast_missing_at'] or 'none'}")
        for p in row["points"]:
            if not p["optima"]:
                out.append(f"    sigma {p['parameter']:5.1f}: no verified optimum")
                continue
            f = "-" if p["fast_best"] is None else f"{p['fast_best']:.6f}"
            s = "-" if p["slow_best"] is None else f"{p['slow_best']:.6f}"
            ch = "" if p["chain"] is None else (
                f"  chain: t_f {p['optima'][p['chain']]['t_f']:.3f} s "
                f"(optimum {p['chain'] + 1} of {len(p['optima'])})")
            out.append(f"    sigma {p['parameter']:5.1f}: fast {f}  slow {s}  best t_f "
                       f"{p['optima'][0]['t_f']:.3f} s{ch}")
        for name, r in (row.get("effort") or {}).items():
            sv = r["saving_percent_at_extremes"]
            out.append(f"    effort at sigma {sw['effort_sigma']:g} kg, {name:<13} t_f "
                       f"{r['t_f']:.3f} s, objective {r['objective']:.6f}: saving at "
                       f"{sw['masses'][0]:g}/{sw['masses'][-1]:g} kg {sv[0]:+.1f}% / "
                       f"{sv[1]:+.1f}%")
    return out


# -- figures --------------------------------------------------------------------------------------
def _scatter_map(axes: Any, points: Sequence[Mapping[str, Any]], label: str) -> None:
    """Objective - best (symlog) and t_f of every optimum over the parameter; best in red,
    stored ringed black."""
    ax_d, ax_t = axes
    for p in points:
        if not p["optima"]:
            continue
        best = p["optima"][0]["objective"]
        xs = [p["parameter"]] * len(p["optima"])
        ax_d.scatter(xs, [o["objective"] - best for o in p["optima"]], s=8, c="0.55", lw=0)
        ax_t.scatter(xs, [o["t_f"] for o in p["optima"]], s=8, c="0.55", lw=0)
        ax_t.scatter([p["parameter"]], [p["optima"][0]["t_f"]], s=14, c="tab:red", marker="x",
                     lw=1)
        if p["stored"] is not None:
            o = p["optima"][p["stored"]]
            ax_d.scatter([p["parameter"]], [o["objective"] - best], s=28, facecolors="none",
                         edgecolors="k", lw=0.7)
            ax_t.scatter([p["parameter"]], [o["t_f"]], s=28, facecolors="none",
                         edgecolors="k", lw=0.7)
    ax_d.set_yscale("symlog", linthresh=1e-5)
    ax_d.set_ylim(bottom=-2e-6)
    ax_d.set_ylabel("objective - best")
    ax_t.set_ylabel("t_f [s]")
    ax_t.set_xlabel(label)


def draw(result: dict[str, Any], out_dir: Path) -> list[Path]:
    """fig_branches_db2/db4/db5.png (objective - best and t_f of every optimum per point;
    grey: every optimum, red x: the best, black ring: the stored one; line: the stored t_f at
    every grid node) and fig_branches_sigma.png (the sigma sweep per mean; diamond: the warm
    chain of study_control_effort)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = Path(out_dir)
    written = []
    units = {"mass": "m [kg]", "mass_mean": "mean [kg]"}
    for name, line in result["lines"].items():
        switches = line["stored_switches"] or line["best_switches"]
        fig, axes = plt.subplots(3 if switches else 2, 1, figsize=(8, 8 if switches else 5.5))
        sl = line["stored_line"]
        label = units.get(line["direction"], line["direction"])
        axes[1].plot(sl["parameter"], sl["t_f"], c="k", lw=0.5, alpha=0.5,
                     label="stored t_f (every node)")
        _scatter_map(axes[:2], line["points"], label)
        axes[1].legend(loc="best", fontsize=7)
        if switches:  # zoom on the first switch: t_f of every optimum near it
            mid = 0.5 * (switches[0]["from"] + switches[0]["to"])
            near = [p for p in line["points"] if abs(p["parameter"] - mid) <= 0.5]
            sel = [k for k, v in enumerate(sl["parameter"]) if abs(v - mid) <= 0.5]
            axes[2].plot([sl["parameter"][k] for k in sel], [sl["t_f"][k] for k in sel],
                         c="k", lw=0.6, alpha=0.6, label="stored t_f (every node)")
            for p in near:
                axes[2].scatter([p["parameter"]] * len(p["optima"]),
                                [o["t_f"] for o in p["optima"]], s=10, c="0.55", lw=0)
                if p["optima"]:
                    axes[2].scatter([p["parameter"]], [p["optima"][0]["t_f"]], s=16,
                                    c="tab:red", marker="x", lw=1)
            axes[2].set_xlabel(f"{label} (zoom on the branch switch)")
            axes[2].set_ylabel("t_f [s]")
            axes[2].legend(loc="best", fontsize=7)
        fixed = ", ".join(f"{k} = {v:g}" for k, v in line["fixed"].items())
        axes[0].set_title(f"DB {line['scenario']}{' (' + fixed + ')' if fixed else ''}: every "
                          "local optimum (grey), best (red x), stored (ring)", fontsize=9)
        fig.tight_layout()
        path = out_dir / f"fig_branches_{name}.png"
        fig.savefig(path, dpi=90)
        plt.close(fig)
        written.append(path)
    sw = result["sigma_sweep"]
    rows = sw["means"]
    fig, axes = plt.subplots(2, len(rows), figsize=(4 * len(rows), 5.5), squeeze=False)
    for k, row in enumerate(rows):
        _scatter_map(axes[:, k], row["points"], "sigma_0 [kg]")
        for p in row["points"]:
            if p["chain"] is not None:
                o = p["optima"][p["chain"]]
                axes[1, k].scatter([p["parameter"]], [o["t_f"]], s=30, marker="D",
                                   facecolors="none", edgecolors="tab:blue", lw=0.8)
        axes[1, k].axhline(sw["fast_t_f_max_s"], c="0.7", lw=0.5, ls="--")
        axes[0, k].set_title(f"mean {row['mean']:g} kg (diamond: warm chain)", fontsize=9)
    fig.tight_layout()
    path = out_dir / "fig_branches_sigma.png"
    fig.savefig(path, dpi=90)
    plt.close(fig)
    written.append(path)
    return written
