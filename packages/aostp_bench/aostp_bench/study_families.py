"""``aostp study families``: the trajectory families of chapter 10 (and Figs. 8.22/8.23).

Every family is planned at the parameter values the captions and the text print
(``config/families.yaml``):

- scenario 1 (section 10.2): deterministic optima for several masses (solves, warm along the
  family, a multistart where a warm solve does not verify), with the robust 7.5 / 2.5 kg
  trajectory of Figs. 10.2-10.5; Figs. 10.6-10.8 over s for m = 1, 7.5, 14 kg;
- scenario 3 (section 10.4): robust optima over means and sigmas; Figs. 10.21-10.23 over s for
  means 1, 7.5, 14 kg at sigma_0 = 5 kg; Figs. 10.24-10.26 deterministic 7.5 kg against robust
  7.5 kg at sigma_0 = 5-20 kg;
- scenarios 2, 4, 5, 6, 7 (sections 10.3, 10.5-10.8, 8.1.5): the stored optima gamma^g at a
  subset of the database grid points (no re-solve; scenarios 5 and 6 with the stored theta_0R
  they branch from at t_1).

For each family the properties the text claims next to the figure are computed on a fine grid
(``check_points``), never from the downsampled curves: start and end points held ((6.2)/
(6.3), joint angles [rad] and TCP [m], section 3.2), beta(0) = 0.1 1/s^2 (stage 1: beta_0R(t_1),
the branch point) and beta(1) = 0, beta > 0 inside, the limits verified, the t_f range, and the
orderings the text states (e.g. "the velocity profile decreases with growing mass" = the share
of interior samples of s on which the curves are strictly ordered). Over s (stage 0, c = 1):
thetadot = theta' sqrt(beta) (6.2.1), hand velocity J(theta) thetadot, hand acceleration
d v/d t = (d v/d s) sqrt(beta); hand distance from the base = |p_TCP| (base frame of (3.5)-(3.7))
and, as well, its horizontal part (the reach of joint 1).
"""

from __future__ import annotations

import itertools
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from aostp_common.config_schema import NONNEGATIVE, POSITIVE, Range, load, setting

CONFIG_FILE = Path(__file__).resolve().parent / "config" / "families.yaml"
DATABASE_SCENARIOS = (2, 4, 5, 6, 7)


# -- configuration ------------------------------------------------------------------------------
@dataclass(frozen=True)
class Checks:
    """Tolerances of the checked properties."""

    end_tolerance_m: float = setting("m", POSITIVE, doc="TCP start / end joined within")
    beta_tolerance: float = setting("1/s^2", POSITIVE, doc="|beta(0) - beta_j|, |beta(1)|")
    envelope_tolerance: float = setting("rad or 1/s^2", NONNEGATIVE,
                                        doc="margin of 'inside the family'")
    interior_s: tuple[float, float] = setting("1", Range(0.0, 1.0),
                                              doc="s window of the orderings")
    order_share: float = setting("1", Range(0.0, 1.0, lo_open=True),
                                 doc="share of samples on which an ordering must hold")
    weak_tolerance: float = setting("1", NONNEGATIVE, doc="relative slack of a weak ordering")


@dataclass(frozen=True)
class Scenario1Family:
    """Section 10.2: deterministic masses [kg], the robust comparison, the profile masses."""

    masses_kg: tuple[float, ...] = setting("kg", NONNEGATIVE)
    robust_mean_kg: float = setting("kg", NONNEGATIVE)
    robust_sigma_kg: float = setting("kg", POSITIVE)
    profile_masses_kg: tuple[float, ...] = setting("kg", NONNEGATIVE)


@dataclass(frozen=True)
class Scenario3Family:
    """Section 10.4: robust means / sigmas [kg], profiles (10.21-10.23), sweep (10.24-10.26)."""

    means_kg: tuple[float, ...] = setting("kg", NONNEGATIVE)
    sigmas_kg: tuple[float, ...] = setting("kg", POSITIVE)
    profile_means_kg: tuple[float, ...] = setting("kg", NONNEGATIVE)
    profile_sigma_kg: float = setting("kg", POSITIVE)
    sweep_mean_kg: float = setting("kg", NONNEGATIVE)
    sweep_sigmas_kg: tuple[float, ...] = setting("kg", POSITIVE)


@dataclass(frozen=True)
class EndBox:
    """Section 8.1.5: the workspace box of the end points of databases 6 and 7 [m]."""

    x_m: tuple[float, float] = setting("m")
    y_m: tuple[float, float] = setting("m")
    z_m: tuple[float, float] = setting("m")


@dataclass(frozen=True)
class QuickFamily:
    """``--quick``: scenario 1 at these masses [kg] and this many database-2 grid points."""

    masses_kg: tuple[float, ...] = setting("kg", NONNEGATIVE)
    grid_points: int = setting("1", Range(2, None))


@dataclass(frozen=True)
class FamiliesConfig:
    """``config/families.yaml``."""

    samples: int = setting("1", Range(2, None), doc="points per stored time curve")
    profile_samples: int = setting("1", Range(2, None), doc="points per stored curve over s")
    check_points: int = setting("1", Range(11, None), doc="points of the property checks")
    multistart_profiles: bool = setting(doc="profile families: best of warm and multistart")
    checks: Checks = setting()
    scenario1: Scenario1Family = setting()
    scenario3: Scenario3Family = setting()
    grid_points: dict[int, tuple[int, ...]] = setting("1", Range(1, None),
                                                      keys=DATABASE_SCENARIOS)
    end_box: EndBox = setting()
    quick: QuickFamily = setting()


def load_families_config(path: Path | str | None = None) -> FamiliesConfig:
    """Load ``config/families.yaml`` (or ``path``); ConfigError names a bad key."""
    return load(FamiliesConfig, path if path is not None else CONFIG_FILE, root="families")


# -- sampling -----------------------------------------------------------------------------------
def _r(a: Any, digits: int = 4) -> Any:
    """A JSON-ready list of ``a`` rounded to ``digits`` significant digits."""
    arr = np.asarray(a, dtype=float)
    out = np.vectorize(lambda v: float(f"{v:.{digits}g}") if np.isfinite(v) else None,
                       otypes=[object])(arr)
    return out.tolist()


def time_curve(traj: Any, samples: int) -> dict[str, Any]:
    """theta_i(t) [rad], TCP (x, y, z)(t) [m] and beta(t) [1/s^2] on ``samples`` equal time
    steps from the stage's start to its end (a stage-1 curve starts at t_1)."""
    from aostp_planner.model.kinematics import tcp_position

    t = np.linspace(traj.t_start, traj.t_end, samples)
    th, _, _ = traj.kinematic_state(t)
    beta = traj.path(traj.path_parameter(t))[3]
    return {"t": _r(t), "theta": _r(th), "tcp": _r(tcp_position(traj.config.robot, th)),
            "beta": _r(np.maximum(beta, 0.0))}


def s_profiles(traj: Any, points: int) -> dict[str, np.ndarray]:
    """Over s in [0, 1] (stage 0, c = 1): beta [1/s^2], thetadot_1 [rad/s], hand distance
    |p_TCP| and horizontal reach [m], hand acceleration magnitude [m/s^2]."""
    from aostp_planner.model.kinematics import tcp_position, tcp_velocity

    s = np.linspace(0.0, 1.0, points)
    th, d1, _, beta, _ = traj.path(s)
    beta = np.maximum(beta, 0.0)
    root = np.sqrt(beta) * traj.c
    qd = d1 * root
    p = tcp_position(traj.config.robot, th)
    v = tcp_velocity(traj.config.robot, th, qd)
    acc = np.gradient(v, s, axis=1) * root
    return {"s": s, "beta": beta, "theta1dot": qd[0], "distance": np.linalg.norm(p, axis=0),
            "reach": np.hypot(p[0], p[1]), "hand_accel": np.linalg.norm(acc, axis=0)}


def curve_checks(traj: Any, theta_start: Any, theta_f: Any, beta_start: float,
                 points: int) -> dict[str, float]:
    """The per-trajectory properties on ``points`` samples: joint and TCP errors at the start
    (theta(t_j) - theta_start) and at the end (theta(t_f) - theta_f) [rad, m], beta at s~ = 0
    minus ``beta_start`` and at s~ = 1 [1/s^2], the smallest beta before s~ = 1, the end speed
    [rad/s], t_f [s]. A trajectory that does not reach theta_f shows a large end error."""
    from aostp_planner.model.kinematics import tcp_position

    robot = traj.config.robot
    t = np.linspace(traj.t_start, traj.t_end, points)
    th, qd, _ = traj.kinematic_state(t)
    beta = traj.path(np.linspace(0.0, 1.0, points))[3]
    q0 = np.asarray(theta_start, dtype=float)
    qf = np.asarray(theta_f, dtype=float)
    tcp = tcp_position(robot, th)
    return {
        "start_joint_error_rad": float(np.max(np.abs(th[:, 0] - q0))),
        "end_joint_error_rad": float(np.max(np.abs(th[:, -1] - qf))),
        "start_tcp_error_m": float(np.linalg.norm(tcp[:, 0] - tcp_position(robot, q0))),
        "end_tcp_error_m": float(np.linalg.norm(tcp[:, -1] - tcp_position(robot, qf))),
        "beta_0": float(beta[0]),
        "beta_start_error": float(beta[0] - beta_start),
        "beta_end": float(beta[-1]),
        "min_beta_inside": float(np.min(beta[:-1])),
        "end_speed_rad_s": float(np.max(np.abs(qd[:, -1]))),
        "t_f": float(traj.t_end),
    }


def family_checks(rows: list[dict[str, Any]], checks: Checks) -> dict[str, Any]:
    """The family's properties from its curves' checks: worst errors, beta, t_f range, and
    whether each claim holds (1.0 / 0.0, so the catalogue can read it as a number)."""
    c = [r["checks"] for r in rows]
    worst = lambda k: max(abs(x[k]) for x in c)  # noqa: E731
    out = {
        "curves": len(rows),
        "verified": sum(bool(r["verified"]) for r in rows),
        "max_start_tcp_error_m": worst("start_tcp_error_m"),
        "max_end_tcp_error_m": worst("end_tcp_error_m"),
        "max_start_joint_error_rad": worst("start_joint_error_rad"),
        "max_end_joint_error_rad": worst("end_joint_error_rad"),
        "max_beta_start_error": worst("beta_start_error"),
        "max_abs_beta_end": worst("beta_end"),
        "beta_0_min": min(x["beta_0"] for x in c),
        "beta_0_max": max(x["beta_0"] for x in c),
        "min_beta_inside": min(x["min_beta_inside"] for x in c),
        "t_f_min": min(x["t_f"] for x in c),
        "t_f_max": max(x["t_f"] for x in c),
    }
    tol = checks.end_tolerance_m
    out["joins_start_and_end"] = float(out["max_start_tcp_error_m"] <= tol
                                       and out["max_end_tcp_error_m"] <= tol)
    out["beta_ends_held"] = float(out["max_beta_start_error"] <= checks.beta_tolerance
                                  and out["max_abs_beta_end"] <= checks.beta_tolerance)
    out["beta_positive"] = float(out["min_beta_inside"] > 0.0)
    out["all_verified"] = float(out["verified"] == out["curves"])
    return out


def ordered_share(curves: list[np.ndarray], s: np.ndarray, window: tuple[float, float],
                  weak: float | None = None) -> float:
    """Share of the samples of s inside ``window`` on which curves[0] > curves[1] > ...
    (strictly decreasing from the first curve to the last); ``weak``: curves[k+1] <=
    curves[k] + weak * max|curves| instead (equal counts, e.g. where a speed limit is active
    for all of them). 1.0 for fewer than two curves."""
    if len(curves) < 2:
        return 1.0
    sel = (s >= window[0]) & (s <= window[1])
    stack = np.stack([np.asarray(c)[sel] for c in curves])
    step = np.diff(stack, axis=0)
    ok = step < 0.0 if weak is None else step <= weak * float(np.max(np.abs(stack)))
    return float(np.mean(np.all(ok, axis=0)))


def envelope_share(member: np.ndarray, family: np.ndarray, tol: float) -> float:
    """Share of the samples on which ``member`` (N,) lies within [min, max] of ``family``
    (K, N) widened by ``tol``."""
    lo, hi = family.min(axis=0) - tol, family.max(axis=0) + tol
    return float(np.mean((member >= lo) & (member <= hi)))


def spread(points: np.ndarray) -> float:
    """Largest distance of the points (3, K) from their centroid [m]."""
    return float(np.max(np.linalg.norm(points - points.mean(axis=1, keepdims=True), axis=0)))


# -- planning -----------------------------------------------------------------------------------
def _solve_family(solver: Any, models: list[Any], multistart: bool = False
                  ) -> list[tuple[Any, str]]:
    """Solutions of stage-0 inputs for ``models`` (MassModels), warm along the list; a
    multistart where the warm solve does not verify, or (``multistart``) always, keeping the
    verified one of lower objective. Returns (solution, how) pairs."""
    out: list[tuple[Any, str]] = []
    prev = None
    for mm in models:
        inp = solver.stage0_input(mm)
        sol = solver.solve(inp, warm=prev) if prev is not None else solver.solve(inp)
        how = "warm" if prev is not None else "cold"
        if multistart or not sol.verified:
            ms = solver.solve(inp, multistart=True)
            if ms.verified and (not sol.verified or ms.objective < sol.objective - 1e-9):
                sol, how = ms, "multistart"
        out.append((sol, how))
        prev = sol if sol.verified else prev
    return out


def _row(label: str, sol_traj: Any, verified: bool, params: dict[str, float],
         theta_start: Any, theta_f: Any, beta_start: float, cfg: FamiliesConfig,
         extra: dict[str, Any] | None = None) -> dict[str, Any]:
    return {"label": label, **params, "verified": bool(verified), **(extra or {}),
            "checks": curve_checks(sol_traj, theta_start, theta_f, beta_start,
                                   cfg.check_points),
            "curve": time_curve(sol_traj, cfg.samples)}


def _solution_row(label: str, sol: Any, how: str, params: dict[str, float],
                  cfg: FamiliesConfig, config: Any) -> dict[str, Any]:
    nominal = config.problem.nominal
    return _row(label, sol.trajectory, sol.verified, params, nominal.theta_0, nominal.theta_f,
                config.problem.beta_start, cfg,
                {"objective": sol.objective, "how": how, "status": sol.status})


def _grid_nodes(shape: tuple[int, ...], per_axis: tuple[int, ...]) -> list[int]:
    """Flat indices of ``per_axis`` equally spaced indices (ends included) per axis."""
    if len(per_axis) != len(shape):
        raise ValueError(f"grid_points {list(per_axis)} does not match the grid's "
                         f"{len(shape)} axes")
    picks = [np.unique(np.round(np.linspace(0, n - 1, min(k, n))).astype(int))
             for n, k in zip(shape, per_axis, strict=True)]
    mesh = np.meshgrid(*picks, indexing="ij")
    return sorted(int(i) for i in np.ravel_multi_index([m.ravel() for m in mesh], shape))


def database_family(scenario: int, per_axis: tuple[int, ...], cfg: FamiliesConfig,
                    solver: Any) -> dict[str, Any] | None:
    """The stored optima gamma^g of a database at a subset of its grid points (None: the
    database is not built). Stage 1: each curve starts at t_1 from the stored theta_0R."""
    from aostp_planner.database.lookup import TrajectoryDatabase
    from aostp_planner.database.storage import STATUS_OK, default_path

    if not Path(default_path(scenario)).exists():
        return None
    db = TrajectoryDatabase.load(scenario, solver=solver)
    c = db.contents
    start = db.start_state()
    rows: list[dict[str, Any]] = []
    ref = None
    if db.spec.stage == 1:
        ref_sol = db.reference_solution()
        ref = ref_sol.trajectory
        nominal = db.config.problem.nominal
        reference = _row("theta_0R", ref, ref_sol.verified,
                         {"mass_mean": ref_sol.input.mass.mean,
                          "mass_sigma": ref_sol.input.mass.sigma}, nominal.theta_0,
                         nominal.theta_f, db.config.problem.beta_start, cfg)
    for node in _grid_nodes(db.spec.shape, per_axis):
        if c.status[node] != STATUS_OK:
            continue
        values = dict(zip(db.spec.axis_names, (float(v) for v in c.inputs[node]), strict=True))
        inp = db.input_for(values, start)
        traj = db.solver.trajectory(inp, c.x[node])
        ver = traj.verify(inp.mass.interval)
        label = ", ".join(f"{k} {v:g}" for k, v in values.items())
        row = _row(label, traj, ver.ok, {**values, "node": node}, start.theta, inp.theta_f,
                   start.beta, cfg, {"objective": float(c.objective[node])})
        if ref is not None:  # the branch at t_1: the velocity continues theta_0R's
            _, qd1, _ = traj.kinematic_state(start.t)
            _, qd0, _ = ref.kinematic_state(start.t)
            row["checks"]["branch_velocity_error_rad_s"] = float(np.max(np.abs(qd1 - qd0)))
        rows.append(row)
    group: dict[str, Any] = {"scenario": scenario, "stage": db.spec.stage,
                             "grid_shape": list(db.spec.shape), "grid_points": list(per_axis),
                             "curves": rows, "checks": family_checks(rows, cfg.checks)}
    if ref is not None:
        group["reference"] = reference
        group["t_1"] = start.t
        group["checks"]["max_branch_velocity_error_rad_s"] = max(
            r["checks"]["branch_velocity_error_rad_s"] for r in rows)
    return group


def _end_points(group: dict[str, Any], config: Any, box: EndBox, checks: Checks) -> None:
    """Scenarios 6/7: the end TCPs inside the box of section 8.1.5, and the fan-out (the
    spread of the family grows from the start or branch point to the end)."""
    from aostp_planner.model.kinematics import tcp_position

    ends = np.array([tcp_position(config.robot, np.asarray(
        [r["theta_f1"], r["theta_f2"], r["theta_f3"]])) for r in group["curves"]]).T
    inside = ((ends[0] >= box.x_m[0]) & (ends[0] <= box.x_m[1]) & (ends[1] >= box.y_m[0])
              & (ends[1] <= box.y_m[1]) & (ends[2] >= box.z_m[0]) & (ends[2] <= box.z_m[1]))
    # the spec's reading of the printed box: x and y swapped and x's sign flipped
    swapped = ((ends[1] >= box.x_m[0]) & (ends[1] <= box.x_m[1]) & (-ends[0] >= box.y_m[0])
               & (-ends[0] <= box.y_m[1]) & (ends[2] >= box.z_m[0]) & (ends[2] <= box.z_m[1]))
    ch = group["checks"]
    ch["end_box_swapped_share"] = float(np.mean(swapped))
    ch["end_points_in_box"] = int(np.sum(inside))
    ch["end_box_share"] = float(np.mean(inside))
    ch["end_x_range_m"] = [float(ends[0].min()), float(ends[0].max())]
    ch["end_y_range_m"] = [float(ends[1].min()), float(ends[1].max())]
    ch["end_z_range_m"] = [float(ends[2].min()), float(ends[2].max())]
    # spread at 0, 1/2 and 1 of each curve's own time span (first stored sample = start)
    tcp = [np.asarray(r["curve"]["tcp"], dtype=float) for r in group["curves"]]
    n = tcp[0].shape[1]
    at = {k: spread(np.stack([p[:, i] for p in tcp], axis=1))
          for k, i in (("start", 0), ("middle", n // 2), ("end", n - 1))}
    ch["spread_start_m"], ch["spread_middle_m"], ch["spread_end_m"] = (
        at["start"], at["middle"], at["end"])
    ch["fans_out"] = float(at["start"] <= at["middle"] < at["end"])
    ch["joins_start_and_end"] = float(ch["max_start_tcp_error_m"] <= checks.end_tolerance_m
                                      and ch["max_end_tcp_error_m"] <= checks.end_tolerance_m)


def _profile_group(label_fmt: str, sols: list[tuple[Any, str]], params: list[dict[str, float]],
                   cfg: FamiliesConfig, fine: int, sweep: bool = False) -> dict[str, Any]:
    """Curves over s of a profile family and the orderings (first curve on top: strict share,
    weak share and whether the weak one reaches ``order_share``). ``sweep`` (Figs.
    10.24-10.26, first curve deterministic): also every robust curve below the deterministic
    one and the robust curves decreasing with sigma."""
    rows, prof = [], []
    for (sol, how), par in zip(sols, params, strict=True):
        full = s_profiles(sol.trajectory, fine)
        prof.append(full)
        idx = np.linspace(0, fine - 1, cfg.profile_samples).round().astype(int)
        rows.append({"label": label_fmt.format(**par), **par, "t_f": sol.t_f,
                     "objective": sol.objective, "verified": sol.verified, "how": how,
                     **{k: _r(v[idx]) for k, v in full.items() if k != "reach"}})
    s = prof[0]["s"]
    w, weak = cfg.checks.interior_s, cfg.checks.weak_tolerance
    checks: dict[str, Any] = {}
    for k in ("beta", "theta1dot", "distance", "reach", "hand_accel"):
        share = ordered_share([p[k] for p in prof], s, w)
        checks[f"{k}_ordered_share"] = share
        checks[f"{k}_ordered_weak_share"] = ordered_share([p[k] for p in prof], s, w, weak)
        checks[f"{k}_ordered"] = float(checks[f"{k}_ordered_weak_share"] >= cfg.checks.order_share)
    t_f = [r["t_f"] for r in rows]
    checks["t_f"] = t_f
    checks["t_f_increasing"] = float(all(b > a for a, b in itertools.pairwise(t_f)))
    checks["all_verified"] = float(all(r["verified"] for r in rows))
    if sweep:
        for k in ("beta", "theta1dot", "hand_accel"):
            rob = [p[k] for p in prof[1:]]
            checks[f"{k}_robust_below_det_share"] = _below_share(prof[0][k], rob, s, w)
            checks[f"{k}_robust_below_det_weak_share"] = _below_share(prof[0][k], rob, s, w,
                                                                      weak)
            checks[f"{k}_robust_decreasing_share"] = ordered_share(rob, s, w)
            checks[f"{k}_robust_decreasing_weak_share"] = ordered_share(rob, s, w, weak)
    return {"curves": rows, "checks": checks}


def _below_share(top: np.ndarray, others: list[np.ndarray], s: np.ndarray,
                 window: tuple[float, float], weak: float | None = None) -> float:
    """Share of interior samples on which every curve of ``others`` lies below ``top``
    (``weak``: at most weak * max|curves| above it, as in :func:`ordered_share`)."""
    sel = (s >= window[0]) & (s <= window[1])
    stack = np.stack([o[sel] for o in others])
    if weak is None:
        return float(np.mean(np.all(stack < top[sel], axis=0)))
    slack = weak * float(max(np.max(np.abs(stack)), np.max(np.abs(top[sel]))))
    return float(np.mean(np.all(stack <= top[sel] + slack, axis=0)))


def _best_of(solver: Any, sol: Any) -> tuple[Any, str]:
    """``sol`` or the verified multistart optimum of its input if that has a lower objective."""
    ms = solver.solve(sol.input, multistart=True)
    if ms.verified and (not sol.verified or ms.objective < sol.objective - 1e-9):
        return ms, "multistart"
    return sol, "continuation"


# -- the study ----------------------------------------------------------------------------------
def run(quick: bool = False, config_path: Path | str | None = None) -> dict[str, Any]:
    """All families (``quick``: scenario 1 at the quick masses and a few database-2 points)."""
    from aostp_planner.solve import AostpSolver

    cfg = load_families_config(config_path)
    started = time.perf_counter()
    solver = AostpSolver()
    config = solver.config
    groups: dict[str, Any] = {}
    timing: dict[str, float] = {}
    fine = cfg.check_points

    t0 = time.perf_counter()
    s1 = cfg.scenario1
    masses = cfg.quick.masses_kg if quick else s1.masses_kg
    det = _solve_family(solver, [config.mass_model(m) for m in masses])
    rows = [_solution_row(f"m = {m:g} kg", sol, how, {"mass_mean": m, "mass_sigma": 0.0}, cfg,
                          config) for m, (sol, how) in zip(masses, det, strict=True)]
    # the robust trajectory warm from the family member nearest its mean (continuation in
    # sigma; a multistart only where that does not verify)
    near = min(range(len(masses)), key=lambda i: abs(masses[i] - s1.robust_mean_kg))
    rob_inp = solver.stage0_input(config.mass_model(s1.robust_mean_kg, s1.robust_sigma_kg))
    rob, rob_how = solver.solve(rob_inp, warm=det[near][0]), "warm"
    if not rob.verified:
        rob, rob_how = _solve_family(solver, [rob_inp.mass], True)[0]
    robust = _solution_row(f"robust {s1.robust_mean_kg:g} / {s1.robust_sigma_kg:g} kg", rob,
                           rob_how, {"mass_mean": s1.robust_mean_kg,
                                     "mass_sigma": s1.robust_sigma_kg}, cfg, config)
    g1 = {"curves": rows, "robust": robust, "checks": family_checks(rows + [robust], cfg.checks)}
    # Figs. 10.2-10.5: the robust curve inside the deterministic family (common time axis;
    # a finished trajectory rests at theta_f)
    t_all = np.linspace(0.0, max(r["checks"]["t_f"] for r in rows + [robust]), fine)
    fam = [sol.trajectory for sol, _ in det]
    states = [tr.kinematic_state(t_all)[0] for tr in fam]
    betas = [tr.path(tr.path_parameter(t_all))[3] for tr in fam]
    r_th = rob.trajectory.kinematic_state(t_all)[0]
    r_beta = rob.trajectory.path(rob.trajectory.path_parameter(t_all))[3]
    tol = cfg.checks.envelope_tolerance
    for i in range(3):
        g1["checks"][f"robust_inside_theta{i + 1}_share"] = envelope_share(
            r_th[i], np.stack([s[i] for s in states]), tol)
    g1["checks"]["robust_inside_beta_share"] = envelope_share(r_beta, np.stack(betas), tol)
    t_f = [r["checks"]["t_f"] for r in rows]
    g1["checks"]["t_f_increasing_with_mass"] = float(all(b > a for a, b in itertools.pairwise(t_f)))
    groups["s1"] = g1
    timing["s1"] = time.perf_counter() - t0

    if quick:
        t0 = time.perf_counter()
        g2 = database_family(2, (cfg.quick.grid_points,), cfg, solver)
        if g2 is not None:
            groups["s2"] = g2
        timing["s2"] = time.perf_counter() - t0
    else:
        t0 = time.perf_counter()
        s3 = cfg.scenario3
        rows3, branch3 = [], {}
        for sigma in s3.sigmas_kg:
            sols = _solve_family(solver, [config.mass_model(m, sigma) for m in s3.means_kg])
            branch3.update({(m, sigma): sol for m, sol in zip(s3.means_kg, sols, strict=True)})
            rows3 += [_solution_row(f"{m:g} / {sigma:g} kg", sol, how,
                                    {"mass_mean": m, "mass_sigma": sigma}, cfg, config)
                      for m, (sol, how) in zip(s3.means_kg, sols, strict=True)]
        groups["s3"] = {"curves": rows3, "checks": family_checks(rows3, cfg.checks)}
        timing["s3"] = time.perf_counter() - t0

        # the profile families: on the branch the continuation follows (members of the
        # families above, missing ones solved warm from there), and the best optimum of a
        # multistart per member (which may lie on another branch of local optima)
        t0 = time.perf_counter()
        branch1 = {(m, 0.0): sol for m, sol in zip(masses, det, strict=True)}
        known = {**branch1, **branch3}
        best_of: dict[tuple[float, float], tuple[Any, str]] = {}
        sweep_sigmas = (0.0, *s3.sweep_sigmas_kg)
        specs = {
            "s1_profiles": ("m = {mass_mean:g} kg", [(m, 0.0) for m in s1.profile_masses_kg]),
            "s3_profiles": ("{mass_mean:g} / {mass_sigma:g} kg",
                            [(m, s3.profile_sigma_kg) for m in s3.profile_means_kg]),
            "s3_sigma_sweep": ("{mass_mean:g} / {mass_sigma:g} kg",   # from the det. member
                               [(s3.sweep_mean_kg, sg) for sg in sweep_sigmas]),
        }
        for name, (fmt, members) in specs.items():
            sols = []
            for key in members:
                if name == "s3_sigma_sweep" and sols:  # continuation in sigma (10.24-10.26)
                    inp = solver.stage0_input(config.mass_model(*key))
                    sol = solver.solve(inp, warm=sols[-1][0])
                    sols.append((sol, "warm") if sol.verified else _solve_family(
                        solver, [inp.mass], True)[0])
                    continue
                if key not in known:  # warm from the nearest known member (sigma, then mean)
                    near = min((k for k in known if k[1] <= key[1]),
                               key=lambda k: (abs(k[1] - key[1]), abs(k[0] - key[0])))
                    inp = solver.stage0_input(config.mass_model(*key))
                    sol = solver.solve(inp, warm=known[near][0])
                    known[key] = (sol, "warm") if sol.verified else _solve_family(
                        solver, [inp.mass], True)[0]
                sols.append(known[key])
            params = [{"mass_mean": m, "mass_sigma": sg} for m, sg in members]
            sweep = name == "s3_sigma_sweep"
            groups[name] = _profile_group(fmt, sols, params, cfg, fine, sweep)
            if cfg.multistart_profiles:
                for key, (sol, _) in zip(members, sols, strict=True):
                    if key not in best_of or best_of[key][0].objective > sol.objective:
                        best_of[key] = _best_of(solver, sol)
                best = [best_of[key] for key in members]
                groups[f"{name}_best"] = _profile_group(fmt, best, params, cfg, fine, sweep)
        timing["profiles"] = time.perf_counter() - t0

        for sc in DATABASE_SCENARIOS:
            t0 = time.perf_counter()
            g = database_family(sc, cfg.grid_points[sc], cfg, solver)
            if g is None:
                groups[f"s{sc}"] = {"note": f"database {sc} not built"}
                continue
            if sc in (6, 7):
                _end_points(g, config, cfg.end_box, cfg.checks)
            groups[f"s{sc}"] = g
            timing[f"s{sc}"] = time.perf_counter() - t0
    result = {"study": "families", "quick": quick, "groups": groups, "timing_s": timing,
              "config": "aostp_bench/config/families.yaml"}
    result["text"] = _text(result)
    result["wall_s"] = time.perf_counter() - started
    return result


# -- printed table ------------------------------------------------------------------------------
def _fmt(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:.4g}"
    if isinstance(v, list):
        return "[" + ", ".join(_fmt(x) for x in v) + "]"
    return str(v)


def _text(result: dict[str, Any]) -> str:
    lines = ["trajectory families: checked properties per group (1 = holds, 0 = does not)"]
    for name, g in result["groups"].items():
        if "checks" not in g:
            lines.append(f"{name}: {g.get('note', '')}")
            continue
        n = len(g.get("curves", []))
        lines.append(f"{name} ({n} curves):")
        for k, v in g["checks"].items():
            lines.append(f"  {k:<38} {_fmt(v)}")
    return "\n".join(lines)


# -- figures ------------------------------------------------------------------------------------
_TITLES = {"s1": "scenario 1 (Figs. 10.1-10.5)", "s2": "scenario 2 (Figs. 10.9-10.13)",
           "s3": "scenario 3 (Figs. 10.14-10.18)", "s4": "scenario 4 (Figs. 10.27-10.31)",
           "s5": "scenario 5 (Figs. 10.32-10.36)", "s6": "scenario 6 (Figs. 8.22, 10.39-10.43)",
           "s7": "scenario 7 (Figs. 8.23, 10.44-10.48)"}
_PROFILE_TITLES = {
    "s1_profiles": "deterministic, m = 1 / 7.5 / 14 kg (Figs. 10.6-10.8)",
    "s3_profiles": "robust, mean 1 / 7.5 / 14 kg, sigma 5 kg (Figs. 10.21-10.23)",
    "s3_sigma_sweep": "det. 7.5 kg vs robust 7.5 kg, sigma 5-20 kg (Figs. 10.24-10.26)"}
_BEST = " - best of multistart"


def _draw_family(name: str, g: dict[str, Any], out: Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 3, figsize=(13, 7.5))
    ax3 = fig.add_subplot(2, 3, 1, projection="3d")
    axes[0, 0].remove()
    panels = [axes[0, 1], axes[0, 2], axes[1, 0], axes[1, 1]]
    extra = [("robust", g["robust"], "k")] if "robust" in g else []
    if "reference" in g:
        extra = [("theta_0R", g["reference"], "k")]
    cmap = plt.get_cmap("viridis")
    curves = g["curves"]
    for k, r in enumerate(curves):
        col = cmap(k / max(len(curves) - 1, 1))
        c = r["curve"]
        p = np.asarray(c["tcp"], dtype=float)
        ax3.plot(p[0], p[1], p[2], color=col, lw=0.8)
        for i in range(3):
            panels[i].plot(c["t"], c["theta"][i], color=col, lw=0.8)
        panels[3].plot(c["t"], c["beta"], color=col, lw=0.8)
    for lab, r, col in extra:
        c = r["curve"]
        p = np.asarray(c["tcp"], dtype=float)
        ax3.plot(p[0], p[1], p[2], color=col, lw=1.6, ls="--", label=lab)
        for i in range(3):
            panels[i].plot(c["t"], c["theta"][i], color=col, lw=1.6, ls="--", label=lab)
        panels[3].plot(c["t"], c["beta"], color=col, lw=1.6, ls="--", label=lab)
    ax3.set_title("(a) TCP paths [m]")
    ax3.set_xlabel("x")
    ax3.set_ylabel("y")
    ax3.set_zlabel("z")
    for i, ax in enumerate(panels[:3]):
        ax.set_title(f"({'bcd'[i]}) theta_{i + 1}(t) [rad]")
        ax.set_xlabel("t [s]")
    panels[3].set_title("(e) beta(t) [1/s^2]")
    panels[3].set_xlabel("t [s]")
    if extra:
        panels[3].legend(fontsize=8)
    ch = g["checks"]
    info = [f"{len(curves)} curves, {ch['verified']} verified",
            f"t_f {ch['t_f_min']:.3f}-{ch['t_f_max']:.3f} s",
            f"max end TCP error {ch['max_end_tcp_error_m']:.1e} m",
            f"beta(0) err {ch['max_beta_start_error']:.1e}, |beta(1)| {ch['max_abs_beta_end']:.1e}",
            f"min beta inside {ch['min_beta_inside']:.3g} 1/s^2"]
    if "end_box_share" in ch:
        info.append(f"end points in the 8.1.5 box: {ch['end_points_in_box']}/{len(curves)}")
    axes[1, 2].axis("off")
    axes[1, 2].text(0.0, 0.95, "(f) checks\n" + "\n".join(info), va="top", fontsize=9,
                    family="monospace")
    fig.suptitle(_TITLES.get(name, name))
    fig.tight_layout()
    path = out / f"fig_families_{name}.png"
    fig.savefig(path, dpi=80)
    plt.close(fig)
    return path


def _draw_profiles(groups: dict[str, Any], out: Path, suffix: str = "") -> Path | None:
    """The profile groups over s (``suffix`` "_best": the best-of-multistart groups)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = [n for n in _PROFILE_TITLES if n + suffix in groups]
    if not names:
        return None
    keys = [("beta", "beta(s) [1/s^2]"), ("distance", "|p_TCP|(s) [m]"),
            ("theta1dot", "thetadot_1(s) [rad/s]"), ("hand_accel", "|a_hand|(s) [m/s^2]")]
    fig, axes = plt.subplots(len(names), 4, figsize=(15, 3.3 * len(names)), squeeze=False)
    for row, name in enumerate(names):
        curves = groups[name + suffix]["curves"]
        for col, (k, title) in enumerate(keys):
            ax = axes[row, col]
            for r in curves:
                ls = "-" if r["mass_sigma"] == 0 else "--"
                ax.plot(r["s"], r[k], ls=ls, lw=1.0, label=f"{r['label']} ({r['t_f']:.3f} s)")
            ax.set_title(f"({'abcdefghijkl'[row * 4 + col]}) {title}", fontsize=9)
            ax.set_xlabel("s")
            if col == 0:
                ax.set_ylabel(_PROFILE_TITLES[name] + (_BEST if suffix else ""), fontsize=7)
                ax.legend(fontsize=7)
    fig.tight_layout()
    path = out / f"fig_families_profiles{suffix}.png"
    fig.savefig(path, dpi=75)
    plt.close(fig)
    return path


def draw(result: dict[str, Any], out_dir: Path) -> list[Path]:
    """One PNG per scenario family (TCP paths, theta_1..3(t), beta(t), the checks) and the
    profiles over s (Figs. 10.6-10.8, 10.21-10.26): the continuation branch and the best of
    multistart."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = [_draw_family(n, g, out) for n, g in result["groups"].items()
             if n in _TITLES and "curves" in g]
    prof = [_draw_profiles(result["groups"], out, sfx) for sfx in ("", "_best")]
    return paths + [p for p in prof if p is not None]


__all__ = ["load_families_config", "run", "draw", "curve_checks", "family_checks",
           "ordered_share", "envelope_share"]
