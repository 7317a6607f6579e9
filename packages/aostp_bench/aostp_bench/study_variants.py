"""``aostp study variants``: the k_t = 0.99 and t_1 = 0.05 s databases of section 8.3, the
sigma_0 sweep of section 8.2.4 and the active-set shares of Figs. 8.28/8.29.

* variants (Figs. 8.12-8.21): the databases that ``aostp db build --k-t/--t1/--axis`` wrote
  under ``build/variants`` (config/variants.yaml lists them), read under their own
  configuration (database/variants.py): singularity intervals of criterion (8.7) per line,
  failed points, run time / energy ranges, the drawn coefficient along the figure's lines,
  each next to its baseline (the shipped database on the same lines, or another variant)
  and the published claim. A variant that is not built is reported as such.
* sigma sweep (Figs. 8.4, 8.34, 8.35): robust stage-0 optima at mean m_0 = 10 kg over
  sigma_0, each solved warm from its neighbour, with a multistart every few points that
  replaces the warm optimum where it finds a better one; the (8.7) intervals of
  gamma_beta4* and gamma_beta3* along sigma_0.
* active-set shares (Figs. 8.28/8.29): per shipped database, the share of inequality rows
  active (stored active sets) at its optima, mean / min / max over the grid.
"""

from __future__ import annotations

import json
import time
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import Any

import numpy as np

from aostp_common.config_schema import POSITIVE, Range, at_least, load, setting

CONFIG_FILE = Path(__file__).resolve().parent / "config" / "variants.yaml"
REPO_ROOT = Path(__file__).resolve().parents[3]
SCENARIOS = (2, 4, 5, 6, 7)


@dataclass(frozen=True)
class VariantEntry:
    """One variant database: how it was built and what it is compared with."""

    scenario: int = setting("", choices=SCENARIOS)
    k_t: float = setting("1", Range(0.0, 1.0, lo_open=True), doc="time weight (k_e = 1 - k_t)")
    t_1: float = setting("s", POSITIVE, key="correction_time_s",
                         doc="the variant's stage-1 correction time t_1")
    coefficient: str = setting(pattern=r"beta_[2-7]|theta_[1-3]_[3-7]",
                               what="beta_2..7 or theta_1..3_3..7", doc="the drawn coefficient")
    baseline: str = setting(doc="'shipped' or the id of another variant")
    figures: tuple[str, ...] = setting(doc="catalogue ids this variant is evidence for")
    claim: str = setting(doc="the published claim")
    axes: Mapping[str, tuple[float, float, float]] = setting(
        "kg or rad", optional=True, default_factory=lambda: MappingProxyType({}),
        doc="replaced axes: (start, stop, step)")
    line: Mapping[str, tuple[float, ...]] = setting(
        "kg or rad", optional=True, default_factory=lambda: MappingProxyType({}),
        doc="values of the non-direction axes of the drawn lines (all lines if empty)")


@dataclass(frozen=True)
class PublishedValues:
    """The dissertation's numbers the variants are compared with."""

    singular_intervals: Mapping[int, int] = setting("", at_least(0), doc="Tables 8.1-8.3")
    scenario5_t_f_kt09_s: float = setting("s", POSITIVE)
    scenario5_t_f_kt099_s: float = setting("s", POSITIVE)
    inequality_constraints: int = setting("", at_least(1))
    active_percent: tuple[float, float] = setting("%", Range(0.0, 100.0))
    inactive_percent: tuple[float, float] = setting("%", Range(0.0, 100.0))


@dataclass(frozen=True)
class SigmaSweep:
    """Robust stage-0 optima over sigma_0 at one mean (section 8.2.4)."""

    mean_kg: float = setting("kg", POSITIVE)
    start_kg: float = setting("kg", POSITIVE)
    stop_kg: float = setting("kg", POSITIVE)
    step_kg: float = setting("kg", POSITIVE)
    multistart_every: int = setting("", at_least(1))
    published_singular_sigma_kg: tuple[float, ...] = setting("kg", POSITIVE)
    quick_points: int = setting("", at_least(2))

    @property
    def values(self) -> np.ndarray:
        n = int(round((self.stop_kg - self.start_kg) / self.step_kg)) + 1
        return self.start_kg + self.step_kg * np.arange(n)


@dataclass(frozen=True)
class SharesSettings:
    """Active-set shares: besides the stored active sets, rows near their bounds."""

    near_bands: tuple[float, ...] = setting("1", Range(0.0, 1.0, lo_open=True))
    near_samples: int = setting("", at_least(1))


@dataclass(frozen=True)
class VariantsConfig:
    """``config/variants.yaml``."""

    directory: str = setting(doc="folder of the variant databases, repository-relative")
    curve_points: int = setting("", at_least(10))
    variants: Mapping[str, VariantEntry] = setting()
    published: PublishedValues = setting()
    sigma_sweep: SigmaSweep = setting()
    shares: SharesSettings = setting()


def load_variants_config(path: Path | str | None = None) -> VariantsConfig:
    """Load ``config/variants.yaml`` (or ``path``); ConfigError names a bad key."""
    return load(VariantsConfig, path if path is not None else CONFIG_FILE, root="variants")


# -- pure pieces ----------------------------------------------------------------------------
def downsample(n: int, points: int) -> np.ndarray:
    """Indices of at most ``points`` (>= 2) of n samples, equally spaced, both ends kept."""
    if n <= points:
        return np.arange(n)
    return np.unique(np.round(np.linspace(0, n - 1, points)).astype(int))


def interval_list(singular: np.ndarray, p: np.ndarray) -> list[list[float]]:
    """[[p_left, p_right], ...] of the singular intervals (bool (n-1,)) along p (n,)."""
    return [[round(float(p[k]), 6), round(float(p[k + 1]), 6)] for k in np.where(singular)[0]]


def active_shares(active: np.ndarray, status: np.ndarray) -> dict[str, float]:
    """Share [%] of active inequality rows per optimum (active (N, rows) bool), over the
    points that solved (status 0): mean, min, max; and the inactive mean."""
    share = 100.0 * active[status == 0].mean(axis=1)
    if share.size == 0:
        return {"points": 0}
    return {"points": int(share.size), "rows": int(active.shape[1]),
            "active_mean": float(share.mean()), "active_min": float(share.min()),
            "active_max": float(share.max()), "inactive_mean": float(100.0 - share.mean())}


# -- the variant databases ------------------------------------------------------------------
def _contents(entry: VariantEntry | None, scenario: int, path: Path):
    """(spec, config, contents) of ``path`` loaded under the entry's variant (None: the
    shipped configuration); the load refuses a file built for anything else."""
    from aostp_planner.config import default_config
    from aostp_planner.database.spec import default_grids
    from aostp_planner.database.storage import load_database
    from aostp_planner.database.variants import make_variant

    config, spec = default_config(), default_grids()[scenario]
    if entry is not None:
        config, spec = make_variant(config, spec, k_t=entry.k_t, t_1=entry.t_1,
                                    axes=dict(entry.axes) or None)
    return spec, config, load_database(path, spec, config)


def _key(values: np.ndarray) -> tuple[float, ...]:
    return tuple(round(float(v), 6) for v in values)


#: Names of the 21 free coefficients in the order of x (reproduction.coefficient_column).
_COEFFICIENT_NAMES = ([f"beta_{k}" for k in range(2, 8)]
                      + [f"theta_{i}_{k}" for i in range(1, 4) for k in range(3, 8)])


def criterion_ratio(x: np.ndarray, p: np.ndarray) -> np.ndarray:
    """(n-1,) the largest ratio over the coefficients of |delta g_k| to the bound of (8.7),
    min(10 dp, 0.05 |g_k|): above 1 the interval is singular; how close a smooth line comes."""
    from aostp_planner.database.criteria import ABS_SLOPE, REL_CHANGE

    dp = np.diff(p)[:, None]
    bound = np.minimum(ABS_SLOPE * dp, REL_CHANGE * np.abs(x[:-1]))
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.abs(np.diff(x, axis=0)) / bound
    return np.nan_to_num(ratio, nan=0.0, posinf=1e9).max(axis=1)


def analyse(grid, contents, coefficient: str, line: Mapping[str, tuple[float, ...]],
            points: int, t_start: float = 0.0) -> dict[str, Any]:
    """Criterion (8.7) along the direction lines of ``grid`` (a GridSpec), evaluated on the
    optima ``contents`` stores at those grid points (a database on this grid, or a finer
    one holding every point of it: the shipped database subsampled to a variant's coarser
    grid), an interval next to a failed point counted singular as the lookup does;
    failures, run time / energy over the grid, and the curves of the lines ``line``
    selects (all if empty), downsampled to ``points``. Lines the contents do not cover are
    left out (``lines_missing``). ``t_start`` [s]: the stage's start (t_1 at stage 1), added
    to the stored durations to give t_f."""
    from aostp_bench.reproduction import coefficient_column
    from aostp_planner.database.criteria import singular_coefficients, singular_intervals

    row_of = {_key(v): i for i, v in enumerate(contents.inputs)}
    d = grid.direction_index
    col = coefficient_column(coefficient)
    per_line, drawn, used, missing, ratio_max = [], [], [], 0, 0.0
    by_coefficient = np.zeros(contents.x.shape[1], dtype=int)
    for flat in grid.lines():
        rows = [row_of.get(_key(grid.points[f])) for f in flat]
        if any(r is None for r in rows):
            missing += 1
            continue
        rows_a = np.array(rows)
        used.extend(rows)
        p = grid.points[flat, d]
        failed = contents.status[rows_a] != 0
        sing = singular_intervals(contents.x[rows_a], p) | failed[:-1] | failed[1:]
        per_line.append(int(sing.sum()))
        by_coefficient += singular_coefficients(contents.x[rows_a], p).sum(axis=0)
        ratio = criterion_ratio(contents.x[rows_a], p)
        ratio_max = max(ratio_max, float(ratio.max(initial=0.0)))
        fixed = {n: round(float(grid.points[flat[0], i]), 9)
                 for i, n in enumerate(grid.axis_names) if n != grid.direction}
        if not all(any(abs(fixed[n] - v) < 1e-9 for v in vs) for n, vs in line.items()
                   if n in fixed):
            continue
        keep = downsample(len(rows), points)
        drawn.append({
            "fixed": fixed, "singular_intervals": int(sing.sum()),
            "intervals": interval_list(sing, p),
            "criterion_ratio_max": float(ratio.max(initial=0.0)),
            "p": [round(float(v), 6) for v in p[keep]],
            "coefficient": [float(v) for v in contents.x[rows_a[keep], col]],
            "t_f_s": [float(t_start + v) for v in contents.duration[rows_a[keep]]],
            "energy": [float(v) for v in contents.energy[rows_a[keep]]],
        })
    sel = np.unique(np.array(used, dtype=int))
    ok = sel[contents.status[sel] == 0]
    n_int = sum(len(f) - 1 for f in grid.lines()) - missing * (grid.shape[d] - 1)
    return {
        "grid": {"axes": [{"name": a.name, "start": a.start, "stop": a.stop, "step": a.step}
                          for a in grid.axes], "direction": grid.direction,
                 "points": int(len(sel))},
        "singular_intervals": int(sum(per_line)), "intervals": int(n_int),
        "singular_percent": 100.0 * sum(per_line) / max(n_int, 1),
        "singular_per_line": per_line, "lines_missing": missing,
        "criterion_ratio_max": ratio_max, "t_start_s": t_start,
        "singular_by_coefficient": {_COEFFICIENT_NAMES[k]: int(n)
                                    for k, n in enumerate(by_coefficient) if n},
        "coefficient_range": {_COEFFICIENT_NAMES[k]: [float(contents.x[sel, k].min()),
                                                      float(contents.x[sel, k].max())]
                              for k, n in enumerate(by_coefficient) if n},
        "failed": int(len(sel) - len(ok)),
        "t_f_s": [float(t_start + contents.duration[ok].min()),
                  float(t_start + contents.duration[ok].max())] if len(ok) else None,
        "energy": [float(contents.energy[ok].min()), float(contents.energy[ok].max())]
        if len(ok) else None,
        "coefficient": coefficient, "lines": drawn,
    }


def _command(vid: str, entry: VariantEntry, directory: str) -> str:
    axes = "".join(f" --axis {n}={a:g}:{b:g}:{s:g}" for n, (a, b, s) in entry.axes.items())
    return (f"aostp db build --scenario {entry.scenario} --k-t {entry.k_t:g} --t1 "
            f"{entry.t_1:g}{axes} --workers 1 --no-inner --output {directory}/{vid}.npz; "
            f"aostp db jumps --scenario {entry.scenario} --path {directory}/{vid}.npz --k-t "
            f"{entry.k_t:g} --t1 {entry.t_1:g}{axes} --offgrid 0 --inside-limit 0 --json")


def study_databases(cfg: VariantsConfig, root: Path = REPO_ROOT) -> dict[str, Any]:
    """Every configured variant (those built) with its baseline, on the same lines."""
    from aostp_planner.database.storage import default_path

    out: dict[str, Any] = {}
    loaded: dict[str, tuple[Any, Any, Any]] = {}
    for vid, entry in cfg.variants.items():
        path = root / cfg.directory / f"{vid}.npz"
        row: dict[str, Any] = {"scenario": entry.scenario, "claim": entry.claim,
                               "figures": list(entry.figures), "baseline": entry.baseline,
                               "command": _command(vid, entry, cfg.directory)}
        if not path.exists():
            out[vid] = {**row, "built": False}
            continue
        spec, config, contents = loaded[vid] = _contents(entry, entry.scenario, path)
        row.update(built=True, config={"k_t": config.problem.k_t, "k_e": config.problem.k_e,
                                       "t_1": spec.reference.t_1},
                   wall_seconds=contents.manifest.get("wall_seconds"),
                   **analyse(spec, contents, entry.coefficient, entry.line, cfg.curve_points,
                             spec.reference.t_1 if spec.stage == 1 else 0.0))
        jumps = path.with_suffix(".jumps.json")
        if jumps.exists():
            report = json.loads(jumps.read_text())
            row["jumps"] = {k: report[k] for k in ("singular_intervals", "intervals",
                                                    "verified_fraction", "outside", "inside",
                                                    "offgrid") if k in report}
        base = None
        if entry.baseline == "shipped":
            base_path = default_path(entry.scenario)
            if base_path.exists():
                bspec, bconfig, bcontents = _contents(None, entry.scenario, base_path)
                base = analyse(spec, bcontents, entry.coefficient, entry.line,
                               cfg.curve_points,
                               bspec.reference.t_1 if bspec.stage == 1 else 0.0)
                base["config"] = {"k_t": bconfig.problem.k_t, "k_e": bconfig.problem.k_e,
                                  "t_1": bconfig.problem.nominal.t_1}
                base["source"] = "shipped database on the variant's grid points"
        elif entry.baseline in loaded:
            bspec, bconfig, bcontents = loaded[entry.baseline]
            base = analyse(spec, bcontents, entry.coefficient, entry.line, cfg.curve_points,
                           bspec.reference.t_1 if bspec.stage == 1 else 0.0)
            base["config"] = out[entry.baseline]["config"]
            base["source"] = f"variant {entry.baseline} on this variant's grid points"
        if base is not None:
            row["baseline_result"] = _same_lines(base, row)
        out[vid] = row
    return out


def _same_lines(base: dict[str, Any], row: dict[str, Any]) -> dict[str, Any]:
    """The baseline's counts on the lines the variant drew (and its totals)."""
    fixed = [ln["fixed"] for ln in row["lines"]]
    lines = [ln for ln in base["lines"] if ln["fixed"] in fixed]
    return {"config": base["config"], "grid": base["grid"], "source": base.get("source"),
            "singular_intervals": base["singular_intervals"], "intervals": base["intervals"],
            "singular_on_lines": sum(ln["singular_intervals"] for ln in lines),
            "lines": lines, "t_f_s": base["t_f_s"], "energy": base["energy"],
            "criterion_ratio_max": base["criterion_ratio_max"],
            "failed": base["failed"]}


# -- sigma sweep (Figs. 8.4, 8.34, 8.35) -------------------------------------------------
def sigma_sweep(sweep: SigmaSweep, quick: bool = False) -> dict[str, Any]:
    """Robust stage-0 optima over sigma_0 at mean ``sweep.mean_kg``: warm from the left
    neighbour, a multistart at both ends and every ``multistart_every`` points (kept where
    its objective is lower by more than 1e-9 relative); (8.7) along sigma_0 per coefficient."""
    from aostp_bench.reproduction import coefficient_column
    from aostp_planner.database.criteria import singular_coefficients
    from aostp_planner.solve import AostpSolver

    started = time.perf_counter()
    sigmas = sweep.values
    if quick:
        sigmas = sigmas[:sweep.quick_points]
    solver = AostpSolver()
    cfg = solver.config
    xs, durations, energies, objectives, replaced, verified = [], [], [], [], [], []
    prev = None
    for i, s in enumerate(sigmas):
        inp = solver.stage0_input(cfg.mass_model(sweep.mean_kg, float(s)))
        sol = solver.solve(inp, warm=prev) if prev is not None else None
        if sol is None or i % sweep.multistart_every == 0 or i == len(sigmas) - 1 \
                or not sol.verified:
            multi = solver.solve(inp, multistart=True,
                                 x0=None if sol is None else sol.x)
            if sol is None or (multi.verified and (not sol.verified or multi.objective
                                                   < sol.objective * (1 - 1e-9))):
                replaced.append(bool(sol is not None))
                sol = multi
            else:
                replaced.append(False)
        else:
            replaced.append(False)
        prev = sol
        xs.append(sol.x)
        durations.append(sol.duration)
        energies.append(sol.energy)
        objectives.append(sol.objective)
        verified.append(sol.verified)
    x = np.array(xs)
    flags = singular_coefficients(x, sigmas) if len(sigmas) > 1 else np.zeros((0, x.shape[1]))
    out: dict[str, Any] = {"mean_kg": sweep.mean_kg, "sigma_kg": [float(v) for v in sigmas],
                           "duration_s": durations, "energy": energies,
                           "objective": objectives, "verified": verified,
                           "multistart_replaced": int(sum(replaced)),
                           "published_singular_sigma_kg": list(sweep.published_singular_sigma_kg),
                           "wall_s": time.perf_counter() - started}
    for name in ("beta_4", "beta_3"):
        col = coefficient_column(name)
        out[name] = [float(v) for v in x[:, col]]
        out[f"{name}_singular"] = interval_list(flags[:, col], sigmas)
    out["any_singular"] = interval_list(flags.any(axis=1), sigmas) if len(flags) else []
    return out


def _cached_sweep(cfg: VariantsConfig, quick: bool, root: Path = REPO_ROOT) -> dict[str, Any]:
    """The sigma sweep, reused from ``<directory>/sigma-sweep.json`` when that was computed
    with the same settings (the solves dominate the study's run time); written after a run."""
    from dataclasses import asdict

    settings = {**asdict(cfg.sigma_sweep), "quick": quick}
    cache = root / cfg.directory / "sigma-sweep.json"
    if cache.exists():
        try:
            cached = json.loads(cache.read_text())
        except ValueError:
            cached = {}
        if cached.get("settings") == json.loads(json.dumps(settings)):
            return cached["result"]
    result = sigma_sweep(cfg.sigma_sweep, quick)
    if cache.parent.is_dir():
        cache.write_text(json.dumps({"settings": settings, "result": result}))
    return result


# -- active-set shares (Figs. 8.28/8.29) ---------------------------------------------------
def shares(settings: SharesSettings) -> dict[str, Any]:
    """Per shipped database: share of active / inactive inequality rows at its optima (the
    stored strictly active sets), and the share of rows within each band of their bound at
    ``near_samples`` points (g evaluated at the stored optimum; the dissertation's "active"
    may count such near-active rows: its 15-17 % of 3800 rows exceed what 21 free
    coefficients can make strictly active)."""
    from aostp_bench.reproduction import _read_grid
    from aostp_planner.database.lookup import TrajectoryDatabase
    from aostp_planner.database.storage import default_path

    out = {}
    for sc in SCENARIOS:
        path = default_path(sc)
        if not path.exists():
            continue
        g = _read_grid(path)
        row = active_shares(g["active"], g["status"])
        db = TrajectoryDatabase.load(sc)
        solver, c = db.solver, db.contents
        lbg, ubg = solver.problem.constraint_bounds()
        picks = downsample(len(c.x), settings.near_samples)
        near = {b: [] for b in settings.near_bands}
        for flat in picks:
            if c.status[flat] != 0:
                continue
            inp = db.input_for(db.spec.values(int(flat)))
            p = inp.parameter_vector(db.config.problem.k_t, db.config.problem.k_e)
            val = np.asarray(solver.constraint_function(c.x[flat], p)).ravel()
            for b in settings.near_bands:
                with np.errstate(invalid="ignore"):
                    hit = (np.isfinite(ubg) & (val > ubg - b * np.maximum(1.0, np.abs(ubg)))) | \
                        (np.isfinite(lbg) & (val < lbg + b * np.maximum(1.0, np.abs(lbg))))
                near[b].append(100.0 * hit.mean())
        row["near_active_mean"] = {f"{b:g}": float(np.mean(v)) for b, v in near.items() if v}
        out[str(sc)] = row
    return out


# -- the study ----------------------------------------------------------------------------
def run(quick: bool = False) -> dict[str, Any]:
    """The whole study (quick: a sigma sweep of ``quick_points`` points)."""
    started = time.perf_counter()
    cfg = load_variants_config()
    variants = study_databases(cfg)
    sweep = _cached_sweep(cfg, quick)
    share = shares(cfg.shares)
    pub = cfg.published
    result = {"study": "variants", "variants": variants, "sigma_sweep": sweep,
              "active_shares": share,
              "published": {"singular_intervals": {str(k): v for k, v in
                                                   pub.singular_intervals.items()},
                            "scenario5_t_f_kt09_s": pub.scenario5_t_f_kt09_s,
                            "scenario5_t_f_kt099_s": pub.scenario5_t_f_kt099_s,
                            "inequality_constraints": pub.inequality_constraints,
                            "active_percent": list(pub.active_percent),
                            "inactive_percent": list(pub.inactive_percent)}}
    result["summary"] = summary(result)
    result["text"] = _text(result)
    result["wall_s"] = time.perf_counter() - started
    return result


def energy_claims(robust_lines: list[dict[str, Any]], det: dict[str, Any] | None
                  ) -> dict[str, float]:
    """The energy claims of Figs. 8.20/8.21 over the robust lines (one per sigma_0, energy
    [V^2 s] over the mean ``p`` [kg]) as shares in [0, 1]: ``decreasing_with_sigma`` of the
    means at which the energy falls from each sigma_0 to the next (Fig. 8.21);
    ``growing_with_mean`` of the steps along each line where it grows (Fig. 8.20);
    ``robust_below_deterministic`` of the (mean, sigma_0) points whose energy lies below the
    deterministic line ``det`` (energy over m, linearly interpolated; points outside its range
    are left out; NaN without ``det``). Edge case: fewer than two lines -> NaN for the first."""
    lines = sorted(robust_lines, key=lambda ln: ln["fixed"].get("mass_sigma", 0.0))
    out: dict[str, float] = {}
    if len(lines) >= 2 and all(ln["p"] == lines[0]["p"] for ln in lines):
        e = np.array([ln["energy"] for ln in lines])              # (n_sigma, n_mean)
        out["decreasing_with_sigma"] = float(np.mean(np.all(np.diff(e, axis=0) < 0, axis=0)))
    else:
        out["decreasing_with_sigma"] = float("nan")
    steps = [np.diff(ln["energy"]) > 0 for ln in lines if len(ln["energy"]) > 1]
    out["growing_with_mean"] = float(np.mean(np.concatenate(steps))) if steps else float("nan")
    if det is None:
        out["robust_below_deterministic"] = float("nan")
        return out
    dp, de = np.asarray(det["p"], float), np.asarray(det["energy"], float)
    below = [e_r < np.interp(m, dp, de) for ln in lines
             for m, e_r in zip(ln["p"], ln["energy"], strict=True) if dp[0] <= m <= dp[-1]]
    out["robust_below_deterministic"] = float(np.mean(below)) if below else float("nan")
    return out


def summary(result: dict[str, Any]) -> dict[str, Any]:
    """The checkable numbers the catalogue reads, under key-safe names (``s2_kt099``,
    ``db2``: the reproduction page's keys take identifiers and list indices only)."""
    out: dict[str, Any] = {}
    for vid, row in result["variants"].items():
        if not row.get("built"):
            continue
        item = {"singular_intervals": row["singular_intervals"],
                "intervals": row["intervals"],
                "singular_on_lines": sum(ln["singular_intervals"] for ln in row["lines"]),
                "t_f_min_s": row["t_f_s"][0], "t_f_max_s": row["t_f_s"][1],
                "criterion_ratio_max": row["criterion_ratio_max"],
                "energy_min": row["energy"][0], "energy_max": row["energy"][1],
                "failed": row["failed"],
                "singular_by_coefficient": row.get("singular_by_coefficient", {})}
        base = row.get("baseline_result")
        if base:
            item["baseline_singular_on_lines"] = base["singular_on_lines"]
            item["baseline_t_f_min_s"] = base["t_f_s"][0]
            item["baseline_t_f_max_s"] = base["t_f_s"][1]
            item["baseline_criterion_ratio_max"] = base["criterion_ratio_max"]
        out[vid.replace("-", "_")] = item
    s4, s2 = result["variants"].get("s4-kt099", {}), result["variants"].get("s2-kt099", {})
    if s4.get("built"):
        det = s2["lines"][0] if s2.get("built") and s2.get("lines") else None
        out["s4_kt099"]["energy_claims"] = energy_claims(s4["lines"], det)
    sw = result["sigma_sweep"]
    out["sigma_sweep"] = {"beta_4_singular": len(sw["beta_4_singular"]),
                          "beta_3_singular": len(sw["beta_3_singular"]),
                          "points": len(sw["sigma_kg"])}
    act = []
    for sc, s in result["active_shares"].items():
        if s.get("points"):
            item = {"active_mean": round(s["active_mean"], 4),
                    "inactive_mean": round(s["inactive_mean"], 4)}
            for band, v in s.get("near_active_mean", {}).items():
                item[f"near_active_{round(100 * float(band))}pct"] = round(v, 3)
            out[f"db{sc}"] = item
            act.append(s["active_mean"])
    if act:
        out["shares"] = {"active_min": round(min(act), 4), "active_max": round(max(act), 4),
                         "inactive_min": round(100 - max(act), 4),
                         "inactive_max": round(100 - min(act), 4)}
    return out


def _text(result: dict[str, Any]) -> str:
    lines = [f"{'variant':<22} {'k_t':>5} {'t_1':>5} {'sing.':>6} {'of':>6} {'on lines':>8} "
             f"{'baseline':>8} {'failed':>6} {'t_f range [s]':>15}"]
    for vid, row in result["variants"].items():
        if not row.get("built"):
            lines.append(f"{vid:<22} not built ({row['command'].split(';')[0]})")
            continue
        base = row.get("baseline_result") or {}
        on = sum(ln["singular_intervals"] for ln in row["lines"])
        lines.append(f"{vid:<22} {row['config']['k_t']:5.2f} {row['config']['t_1']:5.2f} "
                     f"{row['singular_intervals']:6d} {row['intervals']:6d} {on:8d} "
                     f"{base.get('singular_on_lines', '-'):>8} {row['failed']:6d} "
                     f"{row['t_f_s'][0]:7.3f}-{row['t_f_s'][1]:.3f}")
    sw = result["sigma_sweep"]
    lines.append(f"sigma_0 sweep at m_0 = {sw['mean_kg']:g} kg, {len(sw['sigma_kg'])} points "
                 f"{sw['sigma_kg'][0]:g}-{sw['sigma_kg'][-1]:g} kg: (8.7) intervals "
                 f"gamma_beta4 {sw['beta_4_singular']}, gamma_beta3 {sw['beta_3_singular']} "
                 f"(published: beta4 none, beta3 at {sw['published_singular_sigma_kg']} kg); "
                 f"multistart replaced {sw['multistart_replaced']}")
    pub = result["published"]
    for sc, s in result["active_shares"].items():
        if s.get("points"):
            lines.append(f"DB {sc}: active {s['active_mean']:.2f} % "
                         f"({s['active_min']:.2f}-{s['active_max']:.2f}) of {s['rows']} rows")
    lines.append(f"published: active {pub['active_percent']} %, inactive "
                 f"{pub['inactive_percent']} % of {pub['inequality_constraints']} rows")
    return "\n".join(lines)


# -- figures ------------------------------------------------------------------------------
def draw(result: dict[str, Any], out_dir: Path) -> list[Path]:
    """PNGs of Figs. 8.13, 8.15, 8.17-8.21, 8.28/8.29, 8.34/8.35 (those with data)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    written: list[Path] = []
    v = result["variants"]

    def save(fig, name: str) -> None:
        path = out_dir / name
        fig.tight_layout()
        fig.savefig(path, dpi=90)
        plt.close(fig)
        written.append(path)

    def curve(ax, row: dict[str, Any], key: str, label: str, **kw) -> None:
        for ln in row["lines"]:
            extra = ", ".join(f"{n} {x:g}" for n, x in ln["fixed"].items())
            ax.plot(ln["p"], ln[key], label=f"{label}{', ' + extra if extra else ''}", **kw)

    def coeff_fig(name: str, vids: list[tuple[str, str]], xlabel: str, title: str) -> None:
        rows = [(v[k], lab) for k, lab in vids if k in v and v[k].get("built")]
        if not rows:
            return
        fig, ax = plt.subplots(figsize=(7, 4))
        for row, lab in rows:
            base = row.get("baseline_result")
            if base and lab.startswith("+"):
                bc = base["config"]
                curve(ax, base, "coefficient", f"k_t {bc['k_t']:g}, t_1 {bc['t_1']:g} s",
                      lw=1, color="0.5")
            curve(ax, row, "coefficient", f"{lab.lstrip('+')} ({row['singular_intervals']} "
                  "(8.7) intervals)", lw=1)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(rows[0][0]["coefficient"].replace("beta_", "gamma_beta"))
        ax.set_title(title, fontsize=9)
        ax.legend(fontsize=6)
        save(fig, name)

    coeff_fig("fig_8_13.png", [("s5-t005-line", "+k_t 0.9, t_1 0.05 s")], "mean m_1 [kg]",
              "Scenario 5 (sigma_1 0.04 kg): t_1 0.2 s (grey) vs 0.05 s")
    coeff_fig("fig_8_15.png", [("s2-kt099", "+k_t 0.99")], "mass m [kg]",
              "Scenario 2: k_t 0.9 (grey) vs 0.99")
    coeff_fig("fig_8_17.png", [("s4-kt099", "+k_t 0.99")], "mean m_0 [kg]",
              "Scenario 4: k_t 0.9 (grey) vs 0.99 (reduced grid)")
    coeff_fig("fig_8_18.png", [("s5-kt099-line", "k_t 0.99, t_1 0.2 s"),
                               ("s5-kt099-t005-line", "k_t 0.99, t_1 0.05 s")],
              "mean m_1 [kg]", "Scenario 5 (sigma_1 0.04 kg), k_t 0.99")
    for key, name, ylabel in (("t_f_s", "fig_8_19.png", "run time t_f [s]"),
                              ("energy", "fig_8_20.png", "energy [V^2 s]")):
        rows = [(v[k], lab) for k, lab in (("s2-kt099", "DB 2 (m)"), ("s4-kt099", "DB 4 (m_0)"))
                if k in v and v[k].get("built")]
        if rows:
            fig, ax = plt.subplots(figsize=(7, 4))
            for row, lab in rows:
                curve(ax, row, key, lab, lw=1)
            ax.set_xlabel("m, m_0 [kg]")
            ax.set_ylabel(ylabel)
            ax.set_title("Scenarios 2 and 4, k_t 0.99", fontsize=9)
            ax.legend(fontsize=6)
            save(fig, name)
    s4 = v.get("s4-kt099")
    if s4 and s4.get("built"):
        fig, ax = plt.subplots(figsize=(7, 4))
        sig = [ln["fixed"]["mass_sigma"] for ln in s4["lines"]]
        p = np.array(s4["lines"][0]["p"])
        energy = np.array([ln["energy"] for ln in s4["lines"]])   # (n_sigma, n_mean)
        for target in 6.0 + 0.3 * np.arange(10):
            j = int(np.argmin(np.abs(p - target)))
            if abs(p[j] - target) < 1e-6:
                ax.plot(sig, energy[:, j], marker=".", lw=1, label=f"m_0 {p[j]:.1f} kg")
        ax.set_xlabel("sigma_0 [kg]")
        ax.set_ylabel("energy [V^2 s]")
        ax.set_title("Scenario 4, k_t 0.99: energy over sigma_0", fontsize=9)
        ax.legend(fontsize=6)
        save(fig, "fig_8_21.png")
    sw = result["sigma_sweep"]
    for name, key in (("fig_8_34.png", "beta_4"), ("fig_8_35.png", "beta_3")):
        fig, ax = plt.subplots(figsize=(6, 3.5))
        ax.plot(sw["sigma_kg"], sw[key], marker=".", lw=1)
        for a, b in sw[f"{key}_singular"]:
            ax.axvspan(a, b, color="r", alpha=0.3)
        ax.set_xlabel("sigma_0 [kg]")
        ax.set_ylabel(key.replace("beta_", "gamma_beta") + "*")
        ax.set_title(f"stage 0, m_0 = {sw['mean_kg']:g} kg ({len(sw[f'{key}_singular'])} "
                     "(8.7) intervals, red)", fontsize=9)
        save(fig, name)
    sh = {k: s for k, s in result["active_shares"].items() if s.get("points")}
    if sh:
        pub = result["published"]
        for name, key, band in (("fig_8_28.png", "active", pub["active_percent"]),
                                ("fig_8_29.png", "inactive", pub["inactive_percent"])):
            fig, ax = plt.subplots(figsize=(5, 3.5))
            vals = [s["active_mean"] if key == "active" else s["inactive_mean"]
                    for s in sh.values()]
            ax.bar([f"DB {k}" for k in sh], vals)
            ax.axhspan(band[0], band[1], color="g", alpha=0.25, label="published range")
            ax.set_ylabel(f"{key} inequality rows [%]")
            ax.legend(fontsize=7)
            save(fig, name)
    return written
