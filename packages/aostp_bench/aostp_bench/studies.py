"""``aostp study NAME``: the dissertation's studies, our figures next to the printed ones.

Studies (printed values from the condensed specification, sections 1.5, 9.6, 11 and 12):

- ``table-11-1``: run time, energy and objective of the seven scenarios (Table 11.1);
- ``control-effort``: Figs. 10.19/10.20, deterministic m_0 = 5/7.5/10 kg against robust
  means 5/7.5/10 kg with sigma 5/10/15/20 kg (continued in sigma_0 in the steps of
  config/control_effort.yaml) over realised masses (pure simulated controller,
  feed-forward at the planned mean): control effort and the third joint's end error, with
  the cell's controller gains; ``control-effort-published-gains``: the same with the printed
  gains of section 5.1.2 (aostp_bench/control_effort_gains.py);
- ``families``: the trajectory families of chapter 10 (aostp_bench/study_families.py);
- ``scenario5-cases``: Fig. 10.37/10.38, cases 1-4 (keep theta_0R; switch at t_1 = 0.2 s
  with mean = m; m = mean - 3 sigma; m = mean + 3 sigma);
- ``weighting``: k_t = 0.9 vs 0.99 and t_1 = 0.2 vs 0.05 s: run times; singularity counts
  only where a database has been built (the other weightings would need their own builds);
  the time/energy front over k_t with every local optimum the multistart meets (is the
  published 1.25 s at k_t = 0.99 another optimum of the same problem?);
- ``variants``: the k_t = 0.99 and t_1 = 0.05 s databases (built with ``aostp db build
  --k-t/--t1/--axis``) against the shipped ones, the sigma_0 sweep of Figs. 8.4/8.34/8.35
  and the active-set shares of Figs. 8.28/8.29 (aostp_bench/study_variants.py).

Each study returns a JSON-ready dict with ``rows`` and ``text`` (the printed table).
"""

from __future__ import annotations

import itertools
import json
import math
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from aostp_bench import peers as P
from aostp_bench import (
    study_as_published,
    study_branches,
    study_families,
    study_jump_curves,
    study_variants,
)

STUDIES = ("table-11-1", "control-effort", "scenario5-cases", "weighting",
           "control-effort-published-gains", "families", "variants", "as-published",
           "jump-curves", "branches")

#: Table 11.1 as printed: (run time s, energy, objective).
TABLE_11_1 = {1: (1.349, 8.691, 2.084), 2: (1.349, 8.691, 2.084), 3: (1.350, 8.720, 2.088),
              4: (1.350, 8.720, 2.088), 5: (1.334, 8.784, 2.080), 6: (1.334, 8.821, 2.083),
              7: (1.35, 8.72, 2.088)}
SIGMA_1 = 0.04  # kg, the estimator's standard error used for stage 1 (DB 5 spans 0.02..0.06)


def _solver(config=None):
    from aostp_planner.solve import AostpSolver

    return AostpSolver(config)


def _stage0_energy(traj: Any, t_1: float, mean: float, sigma: float, config: Any) -> float:
    """Energy E[sum u^2] over [0, t_1] of a stage-0 trajectory (incl. the sigma^2 term)."""
    from aostp_planner.model.dynamics import motor_voltage, torque_split

    t = np.linspace(traj.t_start, t_1, 800)
    th, qd, qdd = traj.kinematic_state(t)
    tau0, tau1 = torque_split(config.robot, th, qd, qdd)
    u0 = np.asarray(motor_voltage(config.robot, tau0))
    u1 = np.asarray(motor_voltage(config.robot, tau1))
    integrand = np.sum((u0 + mean * u1) ** 2 + sigma**2 * u1**2, axis=0)
    return float(np.trapezoid(integrand, t))


def _db(scenario: int, solver: Any):
    from aostp_planner.database.lookup import TrajectoryDatabase
    from aostp_planner.database.storage import default_path

    if not Path(default_path(scenario)).exists():
        return None
    return TrajectoryDatabase.load(scenario, solver=solver)


# -- Table 11.1 -------------------------------------------------------------------------------
def study_table_11_1(quick: bool = False) -> dict[str, Any]:
    solver = _solver()
    cfg = solver.config
    k_t, k_e = cfg.problem.k_t, cfg.problem.k_e
    nominal = cfg.problem.nominal      # the category prior and t_1 (cell_constants.yaml)
    m0, s0, t_1 = nominal.prior_mean, nominal.prior_sigma, nominal.t_1
    started = time.perf_counter()
    det = solver.solve(solver.stage0_input(cfg.mass_model(m0)))
    rob = solver.solve(solver.stage0_input(cfg.mass_model(m0, s0)))
    rows = []

    def add(sc: int, how: str, t_f: float, energy: float, verified: bool) -> None:
        d = TABLE_11_1[sc]
        obj = k_t * t_f + k_e * energy
        rows.append({"scenario": sc, "method": how, "run_time_s": t_f, "energy": energy,
                     "objective": obj, "verified": verified,
                     "dissertation": {"run_time_s": d[0], "energy": d[1], "objective": d[2]}})

    add(1, f"solve {m0:g} kg", det.t_f, det.energy, det.verified)
    db2 = _db(2, solver)
    if db2 is not None:
        r = db2.lookup({"mass": m0}) if "mass" in [a.name for a in db2.spec.axes] else None
        if r is not None and r.solution is not None:
            s = r.solution
            add(2, f"database 2 ({r.method})", s.t_f, s.energy, s.verified)
    if len(rows) == 1:
        add(2, "solve (no database 2)", det.t_f, det.energy, det.verified)
    add(3, f"solve {m0:g}/{s0:g} kg", rob.t_f, rob.energy, rob.verified)
    add(4, f"solve {m0:g}/{s0:g} kg (database 4 lookup if built)", rob.t_f, rob.energy,
        rob.verified)
    db4 = _db(4, solver)
    if db4 is not None:
        values = {a.name: (m0 if "mean" in a.name else s0) for a in db4.spec.axes}
        r = db4.lookup(values)
        if r.solution is not None:
            rows[-1] = {**rows[-1], "method": f"database 4 ({r.method})",
                        "run_time_s": r.solution.t_f, "energy": r.solution.energy,
                        "objective": k_t * r.solution.t_f + k_e * r.solution.energy}
    e0 = _stage0_energy(rob.trajectory, t_1, m0, s0, cfg)
    s5 = solver.solve(solver.stage1_input(rob.trajectory, t_1, cfg.mass_model(m0, SIGMA_1)),
                      x0=rob.x)
    add(5, f"theta_0R, stage 1 at t_1 = {t_1:g} s, {m0:g}/{SIGMA_1} kg", s5.t_f,
        e0 + s5.energy, s5.verified)
    s6 = solver.solve(solver.stage1_input(rob.trajectory, t_1, cfg.mass_model(m0, s0)),
                      x0=rob.x)
    add(6, f"theta_0R, stage 1 at t_1 = {t_1:g} s, {m0:g}/{s0:g} kg, nominal end", s6.t_f,
        e0 + s6.energy, s6.verified)
    add(7, f"stage 0, {m0:g}/{s0:g} kg, nominal end", rob.t_f, rob.energy, rob.verified)
    lines = [f"{'sc':>2} {'run time [s]':>14} {'energy [V^2 s]':>16} {'objective':>14}  "
             f"method (ours / dissertation)"]
    for r in rows:
        d = r["dissertation"]
        lines.append(f"{r['scenario']:>2} {r['run_time_s']:6.3f}/{d['run_time_s']:<7.3f} "
                     f"{r['energy']:7.3f}/{d['energy']:<8.3f} {r['objective']:6.3f}/"
                     f"{d['objective']:<7.3f}  {r['method']}{'' if r['verified'] else ' (!)'}")
    lines.append("energies: integral E[sum u^2] dt, u = tau/(rho V), whole motion t_0..t_f "
                 "(stage 1: stage-0 part of theta_0R sampled + stage-1 NLP integral); "
                 f"objective = {k_t} t_f + {k_e} E")
    return {"study": "table-11-1", "rows": rows, "text": "\n".join(lines),
            "wall_s": time.perf_counter() - started}


# -- Fig. 10.19 -------------------------------------------------------------------------------
def study_control_effort(quick: bool = False, gains: str = "cell") -> dict[str, Any]:
    """Figs. 10.19/10.20; ``gains``: the controller gain set (control_effort_gains.GAIN_SETS:
    the cell's or the published (5.25)/(5.26)), recorded under "gains"."""
    from aostp_bench.control_effort_gains import gain_cell, load_control_effort_config

    solver = _solver()
    cfg = solver.config
    started = time.perf_counter()
    means = (7.5,) if quick else (5.0, 7.5, 10.0)
    sigmas = (5.0, 20.0) if quick else (5.0, 10.0, 15.0, 20.0)
    masses = P.QUICK_SWEEP if quick else P.FULL_SWEEP
    cell, gain_record = gain_cell(gains, P.motion_only_cell())
    rows = []
    step = load_control_effort_config().plans.sigma_step_kg
    for mean in means:
        prev = solver.solve(solver.stage0_input(cfg.mass_model(mean)))
        plans = [(0.0, prev)]
        for sigma in sigmas:   # continuation in sigma_0 (a jump of 5 kg left the fast branch)
            n = max(1, math.ceil((sigma - plans[-1][0]) / step - 1e-9))
            for k in range(1, n + 1):
                s_k = plans[-1][0] + (sigma - plans[-1][0]) * k / n
                sol = solver.solve(solver.stage0_input(cfg.mass_model(mean, s_k)), warm=prev)
                if not sol.verified:
                    sol = solver.solve(solver.stage0_input(cfg.mass_model(mean, s_k)),
                                       multistart=True)
                prev = sol
            plans.append((sigma, prev))
        for sigma, sol in plans:
            runs = [P.execute(sol.trajectory, m, cfg, mean, cell) for m in masses]
            rows.append({"mean": mean, "sigma": sigma, "t_f": sol.t_f, "verified": sol.verified,
                         "status": sol.status, "masses": list(masses),
                         "effort": [r["control_effort"] for r in runs],
                         "final_error_theta3_rad": [r["final_error_theta3_rad"] for r in runs],
                         "protective_stop": [r["protective_stop"] for r in runs],
                         "saturated": [r["saturated"] for r in runs]})
    lines = [f"{'plan':<22} {'t_f [s]':>8}  {'control effort [V^2 s] at realised masses':<41}"
             + " ".join(f"{m:>6g}" for m in masses) + "   saving vs det. at the extremes"]
    for r in rows:
        det = next(x for x in rows if x["mean"] == r["mean"] and x["sigma"] == 0.0)
        ext = [0, len(masses) - 1]
        saving = [100.0 * (1 - r["effort"][i] / det["effort"][i]) if det["effort"][i] > 0
                  else 0.0 for i in ext]
        r["saving_percent_at_extremes"] = saving
        label = (f"det. m_0 = {r['mean']:g}" if r["sigma"] == 0 else
                 f"robust {r['mean']:g}/{r['sigma']:g}")
        lines.append(f"{label:<22} {r['t_f']:8.3f}  {'':<41}"
                     + " ".join(f"{e:6.3f}" for e in r["effort"])
                     + f"   {saving[0]:+5.1f}% / {saving[1]:+5.1f}%"
                     + ("" if r["verified"] else f"  (not verified: {r['status']})"))
    lines.append("Fig. 10.20: end error theta_3(t_f) - theta_3f [mrad] at the realised masses")
    for r in rows:
        label = (f"det. m_0 = {r['mean']:g}" if r["sigma"] == 0 else
                 f"robust {r['mean']:g}/{r['sigma']:g}")
        lines.append(f"{label:<22} {r['t_f']:8.3f}  {'':<41}"
                     + " ".join(f"{1e3 * e:6.3f}" for e in r["final_error_theta3_rad"]))
    best = max((max(r["saving_percent_at_extremes"]) for r in rows if r["sigma"] > 0),
               default=float("nan"))
    lines.append(f"largest saving of a robust plan against the deterministic one with the same "
                 f"mean under mismatch: {best:.1f}% (dissertation: up to 14% at sigma = 20 kg);"
                 " dissertation: effort parabolic in the realised mass, ~0 at the nominal "
                 "mass, decreasing with sigma")
    lines.append(f"controller gains ({gain_record['set']}, {gain_record['source']}): K_p "
                 f"{gain_record['kp']} 1/s^2, K_d {gain_record['kd']} 1/s, watchdog "
                 f"{'on' if gain_record['protective_stop'] else 'off'}")
    return {"study": "control-effort", "gains": gain_record, "rows": rows,
            "text": "\n".join(lines), "wall_s": time.perf_counter() - started}


# -- scenario 5 cases -----------------------------------------------------------------------------
def _effort_after(result: Any, t_from: float) -> float:
    ts = result.time_series
    sel = (ts["phase"] == "motion") & (ts["t"] >= t_from - 1e-9)
    t = ts["t"][sel]
    du = ts["du"][:, sel]
    if t.size < 2:
        return 0.0
    dt = np.diff(t, append=t[-1])
    return float(np.sum(du**2 * dt[None, :]))


def study_scenario5_cases(quick: bool = False) -> dict[str, Any]:
    from baggage_cell_sim.cycle import run_cycle

    solver = _solver()
    cfg = solver.config
    started = time.perf_counter()
    nominal = cfg.problem.nominal      # the category prior and t_1 (cell_constants.yaml)
    rob = solver.solve(solver.stage0_input(cfg.mass_model(nominal.prior_mean,
                                                          nominal.prior_sigma)))
    t_1 = nominal.t_1
    masses = P.QUICK_SWEEP if quick else P.FULL_SWEEP
    cell = P.motion_only_cell()
    three = 3.0 * SIGMA_1
    cases = {1: None, 2: 0.0, 3: +three, 4: -three}  # planned mean = m + offset
    rows = []
    warm = None
    for m in masses:
        for case, offset in cases.items():
            on_t1 = None
            if offset is not None:
                mean = max(0.0, m + offset)
                inp = solver.stage1_input(rob.trajectory, t_1, cfg.mass_model(mean, SIGMA_1))
                s1 = solver.solve(inp, warm=warm) if warm is not None else solver.solve(
                    inp, x0=rob.x)
                warm = s1 if s1.verified else warm
                on_t1 = (lambda traj, mm: (lambda state, t: (traj, mm)))(s1.trajectory, mean)
            r = run_cycle(rob.trajectory, nominal.prior_mean, m, None, on_t1=on_t1, cell=cell,
                          config=cfg, record=True)
            rows.append({"case": case, "true_mass": m, "effort_total": r.control_effort_total,
                         "effort_after_t1": _effort_after(r, t_1), "switched": r.switched,
                         "motion_time": r.motion_time, "anomalies": r.anomalies})
    lines = [f"{'case':<44} " + " ".join(f"{m:>7g}" for m in masses) + "  (true mass, kg)"]
    names = {1: "1 keep theta_0R", 2: "2 switch at t_1, mean = m",
             3: "3 switch, m = mean - 3 sigma", 4: "4 switch, m = mean + 3 sigma"}
    for case in cases:
        sel = [r for r in rows if r["case"] == case]
        lines.append(f"{names[case] + ' effort [V^2 s]':<44} "
                     + " ".join(f"{r['effort_total']:7.4f}" for r in sel))
        lines.append(f"{'   of which after t_1':<44} "
                     + " ".join(f"{r['effort_after_t1']:7.4f}" for r in sel))
    lines.append(f"sigma_1 = {SIGMA_1} kg (3 sigma = {three:.2f} kg); stage 1 planned from the "
                 "reference state of theta_0R at t_1. Dissertation (Fig. 10.37/10.38): after "
                 "t_1 the effort of cases 2-4 stays flat (increase below integrator accuracy); "
                 "case 1 shows the full parabola in the realised mass.")
    return {"study": "scenario5-cases", "rows": rows, "text": "\n".join(lines),
            "wall_s": time.perf_counter() - started}


# -- weighting ------------------------------------------------------------------------------------
def study_weighting(quick: bool = False) -> dict[str, Any]:
    from aostp_planner.config import default_config
    from aostp_planner.database.spec import default_grids

    started = time.perf_counter()
    base = default_config()
    nominal = base.problem.nominal     # the category prior and t_1 (cell_constants.yaml)
    rows = []
    for k_t, k_e in ((0.9, 0.1), (0.99, 0.01)):
        solver = _solver(base.with_problem(k_t=k_t, k_e=k_e))
        cfg = solver.config
        t = time.perf_counter()
        rob = solver.solve(solver.stage0_input(cfg.mass_model(nominal.prior_mean,
                                                              nominal.prior_sigma)))
        for t_1 in (nominal.t_1, 0.05):
            s1 = solver.solve(solver.stage1_input(rob.trajectory, t_1,
                                                  cfg.mass_model(nominal.prior_mean, SIGMA_1)),
                              x0=rob.x)
            rows.append({"k_t": k_t, "k_e": k_e, "t_1": t_1, "stage0_t_f": rob.t_f,
                         "scenario5_t_f": s1.t_f, "verified": rob.verified and s1.verified,
                         "solve_wall_s": time.perf_counter() - t})
    counts = {}
    printed = {2: "29 of 1495 (1.94%)", 4: "96 (3.31%)", 5: "223 (11.26%)", 6: "64 (6.4%)",
               7: "0"}
    solver = _solver()
    for sc in sorted(default_grids()):
        db = _db(sc, solver)
        counts[sc] = (db.singularity_counts() if db is not None
                      else {"note": "database not built: no count"})
    lines = [f"{'k_t':>5} {'k_e':>5} {'t_1 [s]':>8} {'stage-0 t_f [s]':>16} "
             f"{'scenario-5 t_f [s]':>19}"]
    for r in rows:
        lines.append(f"{r['k_t']:5.2f} {r['k_e']:5.2f} {r['t_1']:8.2f} {r['stage0_t_f']:16.4f} "
                     f"{r['scenario5_t_f']:19.4f}" + ("" if r["verified"] else " (!)"))
    lines.append("dissertation: run time 1.35 s (k_t = 0.9) vs 1.25 s (k_t = 0.99, t_1 = 0.05 s)")
    lines.append("singularity intervals (k_t = 0.9, t_1 = 0.2 s; only databases built here; "
                 "k_t = 0.99 or t_1 = 0.05 s would need their own database builds, not done):")
    for sc, c in counts.items():
        ours = (f"{c['total']} of {c['intervals']} ({c['percent']:.2f}%)" if "total" in c
                else c["note"])
        lines.append(f"  DB {sc}: ours {ours}; dissertation {printed.get(sc, '-')}")
    front = _weighting_front(base, quick)
    lines += _front_lines(front)
    return {"study": "weighting", "rows": rows, "singularities": counts, "front": front,
            "text": "\n".join(lines), "wall_s": time.perf_counter() - started}


#: k_t of the time/energy front (k_e = 1 - k_t); quick: the two ends and one between.
FRONT_K_T = (0.9, 0.92, 0.94, 0.95, 0.96, 0.97, 0.98, 0.99)
FRONT_K_T_QUICK = (0.9, 0.95, 0.99)
PUBLISHED_T_F_099 = 1.25  # s, scenario 5 at k_t = 0.99, t_1 = 0.05 s (section 8, Fig. 8.18)


def _distinct(solutions: list[Any], t_offset: float) -> list[dict[str, float]]:
    """The verified local optima of a multistart, one per distinct objective (1e-6)."""
    seen: dict[float, dict[str, float]] = {}
    for sol in solutions:
        if sol.verified:
            seen.setdefault(round(sol.objective, 6), {
                "objective": sol.objective, "t_f": t_offset + sol.duration,
                "energy": sol.energy})
    return sorted(seen.values(), key=lambda o: o["objective"])


def k_t_at(front: list[tuple[float, float]], t_f: float) -> float | None:
    """The k_t at which a front [(k_t, t_f [s]), ...] (ascending k_t) takes ``t_f``, by linear
    interpolation between the first pair that brackets it; None if no pair does."""
    for (k_a, t_a), (k_b, t_b) in itertools.pairwise(front):
        if (t_a - t_f) * (t_b - t_f) <= 0.0 and t_a != t_b:
            return k_a + (t_f - t_a) * (k_b - k_a) / (t_b - t_a)
    return None


def _weighting_front(base: Any, quick: bool) -> dict[str, Any]:
    """The time/energy front of scenario 5 over k_t (t_1 = 0.05 s, stage 1 at the prior
    mean with sigma_1): for each k_t every verified local optimum of stage 0 (theta_0R) and
    of stage 1 that the multistart meets, and the k_t at which the best stage-1 optimum
    takes the published 1.25 s (linear interpolation along the front)."""
    nominal = base.problem.nominal
    points = []
    for k_t in FRONT_K_T_QUICK if quick else FRONT_K_T:
        solver = _solver(base.with_problem(k_t=k_t, k_e=1.0 - k_t))
        cfg = solver.config
        inp0 = solver.stage0_input(cfg.mass_model(nominal.prior_mean, nominal.prior_sigma))
        stage0 = solver.local_optima(inp0)
        verified0 = [sol for sol in stage0 if sol.verified]
        if not verified0:
            points.append({"k_t": k_t, "stage0_optima": [], "stage1_optima": []})
            continue
        robust = min(verified0, key=lambda sol: sol.objective)
        inp1 = solver.stage1_input(robust.trajectory, 0.05,
                                   cfg.mass_model(nominal.prior_mean, SIGMA_1))
        points.append({"k_t": k_t, "stage0_optima": _distinct(stage0, 0.0),
                       "stage1_optima": _distinct(solver.local_optima(inp1), 0.05)})
    best = [(p["k_t"], p["stage1_optima"][0]["t_f"]) for p in points if p["stage1_optima"]]
    k_at = k_t_at(best, PUBLISHED_T_F_099)
    near = [o["t_f"] for p in points if p["k_t"] == 0.99 for o in p["stage1_optima"]]
    return {"t_1": 0.05, "points": points, "k_t_at_published_t_f": k_at,
            "published_t_f_k_t_099": PUBLISHED_T_F_099,
            "k_t_099_stage1_t_f_range": [min(near), max(near)] if near else None}


def _front_lines(front: dict[str, Any]) -> list[str]:
    lines = ["time/energy front, scenario 5 (t_1 = 0.05 s): verified local optima of the "
             "multistart, t_f [s] / energy [V^2 s]",
             f"{'k_t':>5}  {'stage 0 (theta_0R)':<40} stage 1"]
    for p in front["points"]:
        s0 = ", ".join(f"{o['t_f']:.3f}/{o['energy']:.2f}" for o in p["stage0_optima"])
        s1 = ", ".join(f"{o['t_f']:.3f}/{o['energy']:.2f}" for o in p["stage1_optima"])
        lines.append(f"{p['k_t']:5.2f}  {s0:<40} {s1}")
    k_at, span = front["k_t_at_published_t_f"], front["k_t_099_stage1_t_f_range"]
    if span is not None:
        lines.append(f"k_t = 0.99: every local optimum met takes {span[0]:.3f}-{span[1]:.3f} s "
                     f"(published {front['published_t_f_k_t_099']} s)")
    if k_at is not None:
        lines.append(f"our front takes {front['published_t_f_k_t_099']} s at k_t = {k_at:.3f}")
    return lines


RUNNERS = {"table-11-1": study_table_11_1, "control-effort": study_control_effort,
           "scenario5-cases": study_scenario5_cases, "weighting": study_weighting}
RUNNERS["control-effort-published-gains"] = lambda quick: study_control_effort(quick, "published")
RUNNERS["families"] = study_families.run
RUNNERS["variants"] = study_variants.run
RUNNERS["as-published"] = study_as_published.run
RUNNERS["jump-curves"] = study_jump_curves.run
RUNNERS["branches"] = study_branches.run


#: Studies that draw their own figures: name -> draw(result, out_dir) -> the PNGs written.
DRAWERS: dict[str, Callable[[dict[str, Any], Path], list[Path]]] = {}
DRAWERS["families"] = study_families.draw
DRAWERS["variants"] = study_variants.draw
DRAWERS["as-published"] = study_as_published.draw
DRAWERS["jump-curves"] = study_jump_curves.draw
DRAWERS["branches"] = study_branches.draw


def run_study(name: str, quick: bool = False) -> dict[str, Any]:
    return RUNNERS[name](quick)


def register(subparsers: Any) -> None:
    p = subparsers.add_parser(
        "study", help="reproduce a study of the dissertation: " + ", ".join(STUDIES),
        description="Run one of the dissertation's studies and print our figures next to "
        "the printed ones.")
    p.add_argument("name", choices=STUDIES)
    p.add_argument("--quick", action="store_true", help="fewer masses / plans")
    p.add_argument("--json", dest="json_out", type=Path, metavar="OUT", help="write JSON here")
    p.add_argument("--figures", type=Path, metavar="DIR",
                   help="write the study's PNGs here (studies that draw figures)")
    p.add_argument("--redraw", type=Path, metavar="JSON",
                   help="no run: draw the figures (--figures) from this study's JSON")
    p.set_defaults(func=main)


def main(args: Any) -> int:
    if args.redraw is not None:
        from aostp_planner.cli.main import UsageError

        if args.figures is None or args.name not in DRAWERS:
            raise UsageError(f"--redraw needs --figures DIR and a study that draws figures "
                             f"({', '.join(DRAWERS) or 'none registered'})")
        try:
            result = json.loads(args.redraw.read_text())
        except (OSError, ValueError) as exc:
            raise UsageError(f"--redraw: cannot read {args.redraw}: {exc}") from exc
        args.figures.mkdir(parents=True, exist_ok=True)
        for png in DRAWERS[args.name](result, args.figures):
            print(f"study: figure {png}", file=sys.stderr)
        return 0
    result = run_study(args.name, args.quick)
    print(f"study {args.name} ({result['wall_s']:.0f} s)")
    print(result["text"])
    if args.json_out:
        args.json_out.parent.mkdir(parents=True, exist_ok=True)
        args.json_out.write_text(json.dumps(result, indent=2, default=str))
        print(f"study: JSON written to {args.json_out}", file=sys.stderr)
    if args.figures is not None:
        draw = DRAWERS.get(args.name)
        if draw is None:
            print(f"study {args.name} draws no figures of its own", file=sys.stderr)
        else:
            args.figures.mkdir(parents=True, exist_ok=True)
            for png in draw(result, args.figures):
                print(f"study: figure {png}", file=sys.stderr)
    return 0
