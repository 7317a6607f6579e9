"""Equal-guarantee rows of ``aostp bench``: which plan moves fastest at the same guarantee?

Every plan here keeps the joint-velocity limits and the torque limits for every payload mass
of the chance interval [m_lo, m_hi] of the category prior (mean and sigma of
``cell_constants.yaml``, alpha and distribution of the planner's config,
:func:`~aostp_planner.mass_model.chance_interval`, (6.36)-(6.41)). tau = tau0 + m tau1 is
affine in m ((4.30)-(4.64)), so "within the limits at m_lo and at m_hi" is "within them for
every m in between", the guarantee of AOSTP's robust rows (6.12)/(6.13). Each plan is made and
verified for two limit sets: the planning limits of the NLP (``aostp_planner/config/
limits.yaml``) and the motor limits the simulated plant enforces (``baggage_cell_sim/config/
cell.yaml`` ``plant.torque_limit``).

Rows (per limit set):

- AOSTP pure time: the NLP with k_t = 1, k_e = 0 on the chance interval (``aostp plan --kt 1``)
  and, when :data:`PURE_TIME_RETIMING` is set, retimed time-optimally along its path;
- TOPP-RA on the straight joint line and on AOSTP's pure-time path, with one torque
  constraint per interval end (inverse dynamics of model/dynamics.py at m_lo and m_hi); the
  grid is doubled until the motion time changes by less than ``toppra.grid_tolerance``;
  where the plan exceeds a limit between grid points, the limits are lowered by 1.2 x the
  excess and TOPP-RA run again, so the row's plan verifies;
- Ruckig (jerk-limited, time-optimal in joint space): a_max = lambda A, j_max = jerk_factor J
  with A, J the per-joint peaks of |thetaddot| and |jerk| of AOSTP's k_t = 1 NLP plan for the
  same limits (Ruckig may jerk as hard as AOSTP does) and lambda the largest scale
  (bisection) whose plan verifies at both interval ends, then each joint's a_max raised alone
  as far as the plan still verifies (``ruckig.per_joint_rounds`` rounds).

Every plan is verified as AOSTP's are (:meth:`Trajectory.verify
<aostp_planner.trajectory.Trajectory.verify>`: angles, velocities and torques at both interval
ends on ``problem.check_points`` equal time steps, relative excess <= 1e-6; here
:func:`verify_reference`, the same test on any sampled plan) and executed in the simulated
controller over the bench's mass sweep (:func:`aostp_bench.peers.execute_sweep`, feed-forward
at the nominal mass; the plant enforces the motor limits whatever limit set the plan was made
for).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from aostp_bench import peers as P
from aostp_common.config_schema import POSITIVE, Range, load, setting
from aostp_planner import time_optimal
from aostp_planner.config import AostpConfig, default_config
from aostp_planner.trajectory import Trajectory, Verification, check_limits

CONFIG_FILE = Path(__file__).resolve().parent / "config" / "equal_guarantee.yaml"
VERIFY_TOLERANCE = 1e-6
"""Relative excess a verified plan may have: :attr:`Verification.ok`'s bound."""

Retiming = Callable[[Trajectory, AostpConfig, tuple[float, float]], Trajectory]
PURE_TIME_RETIMING: Retiming | None = time_optimal.retime
"""The one switch of the AOSTP pure-time row: ``time_optimal.retime`` = the k_t = 1 NLP plan
retimed time-optimally along its path (``aostp plan --kt 1``); None = the NLP plan as solved."""


# -- configuration ------------------------------------------------------------------------------
@dataclass(frozen=True)
class AostpSettings:
    """How the AOSTP pure-time NLP is solved."""

    multistart: bool = setting(doc="best verified of the multistart guesses")


@dataclass(frozen=True)
class ToppraSettings:
    """TOPP-RA's grid study and verification tightening."""

    gridpoints: int = setting("1", Range(10, None), doc="first grid (equal steps in s)")
    max_gridpoints: int = setting("1", Range(10, None), doc="largest grid of the doubling")
    grid_tolerance: float = setting("1", POSITIVE, doc="relative change of the motion time "
                                    "on doubling the grid that counts as converged")
    tightening_rounds: int = setting("1", Range(0, 20), doc="reruns with lowered limits")


@dataclass(frozen=True)
class RuckigSettings:
    """Ruckig's acceleration/jerk scale search."""

    jerk_factor: float = setting("1", POSITIVE, doc="j_max / J")
    scale_start: float = setting("1", POSITIVE, doc="first lambda tried")
    scale_max: float = setting("1", POSITIVE, doc="largest lambda (and per-joint factor "
                               "times lambda) tried")
    scale_tolerance: float = setting("1", Range(1e-9, 0.5), doc="relative bracket width")
    per_joint_rounds: int = setting("1", Range(0, 10), doc="rounds raising one joint's a_max")


@dataclass(frozen=True)
class EqualGuaranteeConfig:
    """``config/equal_guarantee.yaml``."""

    aostp: AostpSettings = setting()
    toppra: ToppraSettings = setting()
    ruckig: RuckigSettings = setting()


def load_equal_guarantee_config(path: Path | str | None = None) -> EqualGuaranteeConfig:
    """Load ``config/equal_guarantee.yaml`` (or ``path``); ConfigError names a bad key."""
    return load(EqualGuaranteeConfig, path if path is not None else CONFIG_FILE,
                root="equal_guarantee")


# -- what is guaranteed -------------------------------------------------------------------------
@dataclass(frozen=True)
class LimitSet:
    """A named set of torque limits [N m] (velocity limits: always the config's)."""

    name: str            # "planning" | "motor"
    tau_max: tuple[float, float, float]
    source: str          # where the numbers come from


def limit_sets(config: AostpConfig) -> tuple[LimitSet, LimitSet]:
    """The NLP's planning limits and the motor limits of the simulated plant."""
    from baggage_cell_sim.cycle import load_cell_config
    from baggage_cell_sim.plant import resolve_torque_limit

    cell = load_cell_config()
    motor = resolve_torque_limit(cell.plant.torque_limit, config)
    return (LimitSet("planning", tuple(float(v) for v in config.limits.tau_max),
                     "aostp_planner/config/limits.yaml tau_max"),
            LimitSet("motor", tuple(float(v) for v in motor),
                     f"baggage_cell_sim/config/cell.yaml plant.torque_limit "
                     f"({cell.plant.torque_limit})"))


def guarantee(limits: LimitSet, interval: tuple[float, float], alpha: float) -> dict[str, Any]:
    """The typed guarantee a row carries: these limits for every mass of the interval."""
    return {"limits": limits.name, "tau_max_nm": list(limits.tau_max),
            "mass_interval_kg": [float(interval[0]), float(interval[1])], "alpha": float(alpha)}


def guarantee_text(g: dict[str, Any]) -> str:
    lo, hi = g["mass_interval_kg"]
    return (f"{g['limits']} limits ({'/'.join(f'{v:g}' for v in g['tau_max_nm'])} N m) "
            f"for all m in [{lo:.2f}, {hi:.2f}] kg (alpha {g['alpha']:g})")


# -- verification -------------------------------------------------------------------------------
def verify_reference(reference: Any, config: AostpConfig, interval: tuple[float, float],
                     tau_max: Sequence[float] | None = None,
                     points: int | None = None) -> Verification:
    """:meth:`Trajectory.verify` for any plan with ``kinematic_state``: angle, velocity and
    torque limits (``tau_max`` [N m], default the config's) at both interval ends [kg] on
    ``points`` (default ``problem.check_points``) equal time steps. min_beta: 0 (a sampled
    plan has no beta; its time runs forward by construction)."""
    return check_limits(reference, config, interval, tau_max=tau_max, points=points)


def peak_ratio_at(reference: Any, config: AostpConfig, mass: float,
                  tau_max: Sequence[float], points: int) -> float:
    """max |tau(m)| / tau_max of the plan at payload ``mass`` [kg]."""
    t = np.linspace(reference.t_start, reference.t_end, points)
    tau = reference.sample(t, mass)["tau"]
    return float(np.max(np.abs(tau) / np.asarray(tau_max, dtype=float)[:, None]))


# -- the plans ----------------------------------------------------------------------------------
def aostp_pure_time(config: AostpConfig, limits: LimitSet, interval_model: Any,
                    x0: np.ndarray | None = None, multistart: bool = True
                    ) -> tuple[Trajectory, dict[str, Any]]:
    """AOSTP's pure-time plan (k_t = 1, k_e = 0) for ``limits`` on the mass model's chance
    interval, retimed by :data:`PURE_TIME_RETIMING` when set. ``multistart``: the best
    verified of the NLP's multistart guesses and ``x0`` (e.g. the other limit set's
    solution); else cold from ``x0`` or the default guess, multistart if that does not
    verify. info["nlp_trajectory"]: the NLP plan before retiming. Raises RuntimeError if no
    verified plan is found."""
    from aostp_planner.solve import AostpSolver

    cfg = config.with_problem(k_t=1.0, k_e=0.0).with_limits(tau_max=limits.tau_max)
    solver = AostpSolver(cfg)
    inp = solver.stage0_input(interval_model)
    started = time.perf_counter()
    sol = solver.solve(inp, x0=x0, multistart=multistart)
    if not sol.verified and not multistart:
        sol = solver.solve(inp, x0=x0, multistart=True)
    if not sol.verified:
        raise RuntimeError(f"no verified k_t = 1 AOSTP plan for the {limits.name} limits "
                           f"({sol.status})")
    info = {"nlp_t_motion_s": sol.trajectory.duration, "nlp_status": sol.status,
            "nlp_solve_s": time.perf_counter() - started, "nlp_starts": sol.starts,
            "x": sol.x, "nlp_trajectory": sol.trajectory, "retimed": False}
    traj = sol.trajectory
    if PURE_TIME_RETIMING is not None:
        started = time.perf_counter()
        traj = PURE_TIME_RETIMING(traj, cfg, interval_model.interval)
        info.update(retimed=True, retime_s=time.perf_counter() - started)
    return traj, info


def toppra_equal_guarantee(name: str, path: Any, config: AostpConfig, limits: LimitSet,
                           interval: tuple[float, float], settings: ToppraSettings
                           ) -> tuple[P.SampledReference, dict[str, Any]]:
    """TOPP-RA on ``path`` with the torque limits at both interval ends, on the first grid of
    the doubling whose motion time changes by < grid_tolerance when doubled, then verified
    (limits lowered by 1.2 x the excess until it verifies). Raises RuntimeError if the grid
    does not converge by max_gridpoints or the plan does not verify."""
    tau = np.asarray(limits.tau_max, dtype=float)
    vel = np.asarray(config.limits.thetadot_max, dtype=float)

    def plan(n: int, scale: float = 1.0) -> P.SampledReference:
        return P.toppra_reference(name, path, config, mass=interval, gridpoints=n,
                                  tau_max=scale * tau, thetadot_max=scale * vel)

    n = settings.gridpoints
    started = time.perf_counter()
    ref = plan(n)
    study = [(n, ref.duration)]
    while True:
        if 2 * n > settings.max_gridpoints:
            raise RuntimeError(f"TOPP-RA grid for {name} not converged to "
                               f"{settings.grid_tolerance:g} by {n} points: {study}")
        finer = plan(2 * n)
        study.append((2 * n, finer.duration))
        change = abs(finer.duration - ref.duration) / finer.duration
        if change < settings.grid_tolerance:
            break
        n, ref = 2 * n, finer
    raw = verify_reference(ref, config, interval, tau)
    check, scale = raw, 1.0
    for _ in range(settings.tightening_rounds):
        if check.ok:
            break
        scale *= 1.0 - 1.2 * check.max_violation - 1e-9
        ref = plan(n, scale)
        check = verify_reference(ref, config, interval, tau)
    if not check.ok:
        raise RuntimeError(f"TOPP-RA plan {name} exceeds a limit by "
                           f"{check.max_violation:.3g} after {settings.tightening_rounds} "
                           "tightening rounds")
    return ref, {"gridpoints": n, "grid_study": study, "grid_change_on_doubling": change,
                 "raw_t_motion_s": study[-2][1], "raw_max_violation": raw.max_violation,
                 "limit_scale": scale, "plan_wall_s": time.perf_counter() - started}


def largest_verified(ok: Callable[[float], bool], start: float, tolerance: float,
                     ceiling: float, floor: float = 1e-6) -> tuple[float, float, int]:
    """The largest x <= ceiling with ok(x), assuming ok holds below some threshold and fails
    above it: from ``start`` the bracket is widened by factors of 2 (at most to ``ceiling``,
    returned with failing x = inf if still ok), then bisected until its relative width is <=
    tolerance. Returns (verified x, failing x, evaluations); raises RuntimeError if nothing
    down to ``floor`` is ok."""
    lo = hi = min(start, ceiling)
    evaluations = 1
    if ok(lo):
        while True:
            if lo >= ceiling:
                return lo, math.inf, evaluations
            hi = min(2.0 * lo, ceiling)
            evaluations += 1
            if not ok(hi):
                break
            lo = hi
    else:
        while not ok(lo := 0.5 * hi):
            hi = lo
            evaluations += 1
            if lo < floor:
                raise RuntimeError(f"nothing down to {floor:g} verifies")
    while (hi - lo) / lo > tolerance:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ok(mid) else (lo, mid)
        evaluations += 1
    return lo, hi, evaluations


def ruckig_equal_guarantee(name: str, config: AostpConfig, limits: LimitSet,
                           interval: tuple[float, float], shape: Any,
                           settings: RuckigSettings) -> tuple[P.SampledReference, dict[str, Any]]:
    """Ruckig with a_max = lambda A, j_max = jerk_factor J (A, J: per-joint peaks of
    |thetaddot|, |jerk| of ``shape``) and the config's velocity limits, at the largest lambda
    whose plan verifies at both interval ends (:func:`largest_verified`), then
    ``per_joint_rounds`` rounds raising each joint's a_max alone as far as the plan still
    verifies (a larger limit never lengthens Ruckig's time-optimal motion); every scale at
    most ``scale_max`` (beyond it the jerk limits alone shape the motion). Raises
    RuntimeError if no lambda down to 1e-6 verifies."""
    a_ref, j_ref = P.kinematic_peaks(shape)
    j_max = settings.jerk_factor * j_ref
    tau = np.asarray(limits.tau_max, dtype=float)

    def plan(a_max: np.ndarray) -> P.SampledReference:
        return P.ruckig_reference(name, config, a_max, j_max)

    def ok(a_max: np.ndarray) -> bool:
        return verify_reference(plan(a_max), config, interval, tau).ok

    started = time.perf_counter()
    try:
        lam, failing, evaluations = largest_verified(
            lambda x: ok(x * a_ref), settings.scale_start, settings.scale_tolerance,
            settings.scale_max)
    except RuntimeError as exc:
        raise RuntimeError(f"no Ruckig plan for {name} verifies: {exc}") from exc
    a_max = lam * a_ref
    common = plan(a_max).duration
    binding = [math.isfinite(failing)] * 3
    for _ in range(settings.per_joint_rounds):
        for i in range(3):
            def ok_i(f: float, i: int = i) -> bool:
                trial = a_max.copy()
                trial[i] *= f
                return ok(trial)

            f, failing, n = largest_verified(ok_i, 1.0, settings.scale_tolerance,
                                             settings.scale_max / lam)
            a_max[i] *= f
            binding[i] = math.isfinite(failing)
            evaluations += n
    return plan(a_max), {"scale": lam, "common_scale_t_motion_s": common,
                         "a_max": a_max.tolist(), "a_max_binding": binding,
                         "j_max": j_max.tolist(),
                         "jerk_factor": settings.jerk_factor,
                         "per_joint_rounds": settings.per_joint_rounds,
                         "evaluations": evaluations,
                         "plan_wall_s": time.perf_counter() - started}


# -- rows ---------------------------------------------------------------------------------------
def equal_guarantee_row(name: str, kind: str, reference: Any, config: AostpConfig,
                        limits: LimitSet, interval: tuple[float, float], alpha: float,
                        masses: Sequence[float], details: dict[str, Any] | None = None,
                        execute: bool = True) -> dict[str, Any]:
    """One row: motion time, plan peak torque ratios at both interval ends, the verification,
    the guarantee it carries, and (``execute``) the sweep in the simulated controller."""
    points = config.problem.check_points
    check = verify_reference(reference, config, interval, limits.tau_max)
    fig = P.plan_figures(reference, config)
    row: dict[str, Any] = {
        "name": name, "kind": kind, "limits": limits.name,
        "guarantee": guarantee(limits, interval, alpha),
        "t_motion_s": float(reference.t_end - reference.t_start),
        "energy": fig["energy"],
        "peak_torque_ratio_lo": peak_ratio_at(reference, config, interval[0], limits.tau_max,
                                              points),
        "peak_torque_ratio_hi": peak_ratio_at(reference, config, interval[1], limits.tau_max,
                                              points),
        "verified": bool(check.ok), "max_violation": check.max_violation,
        "details": details or {},
    }
    if execute:
        started = time.perf_counter()
        sweep = P.execute_sweep(reference, masses, config)
        row.update(
            torque_violations=sweep["torque_violations"],
            control_effort=sweep["control_effort"],
            sweep_peak_command_ratio=max(r["peak_command_ratio"] for r in sweep["rows"]),
            sweep=sweep, sweep_wall_s=time.perf_counter() - started)
    return row


def _error_row(name: str, kind: str, limits: LimitSet, exc: Exception) -> dict[str, Any]:
    return {"name": name, "kind": kind, "limits": limits.name,
            "error": f"{type(exc).__name__}: {exc}"}


def equal_guarantee_rows(config: AostpConfig | None = None, masses: Sequence[float] = P.QUICK_SWEEP,
                         settings: EqualGuaranteeConfig | None = None,
                         which: Sequence[str] = ("planning", "motor"),
                         execute: bool = True, log: Callable[[str], None] | None = None,
                         aostp_plan: Callable[..., tuple[Trajectory, dict[str, Any]]] | None = None
                         ) -> list[dict[str, Any]]:
    """The four rows (AOSTP pure time, TOPP-RA straight, TOPP-RA on AOSTP's path, Ruckig) for
    each limit set in ``which``, all at the category prior's chance interval.

    ``aostp_plan(config, limits, mass_model, x0, multistart)``: AOSTP's plan and its info
    (default :func:`aostp_pure_time`; info must hold ``x``, ``nlp_trajectory``, ``retimed``
    and ``nlp_t_motion_s``)."""
    config = config or default_config()
    settings = settings or load_equal_guarantee_config()
    nominal = config.problem.nominal
    model = config.mass_model(nominal.prior_mean, nominal.prior_sigma)
    interval, alpha = model.interval, model.alpha
    rows: list[dict[str, Any]] = []
    x0 = None
    label = "AOSTP pure time" + (" (retimed)" if PURE_TIME_RETIMING else " (k_t = 1 NLP)")
    for limits in (s for s in limit_sets(config) if s.name in which):
        def add(name: str, kind: str, make: Callable[[], tuple[Any, dict[str, Any]]],
                limits: LimitSet = limits) -> bool:
            """Plan (``make``) and add one row; a planner that fails gives a row with
            ``error`` and False."""
            try:
                ref, details = make()
            except RuntimeError as exc:
                rows.append(_error_row(name, kind, limits, exc))
                return False
            rows.append(equal_guarantee_row(name, kind, ref, config, limits, interval, alpha,
                                            masses, details, execute))
            if log:
                log(f"equal guarantee: {name} ({limits.name}) {rows[-1]['t_motion_s']:.4f} s")
            return True

        plan = aostp_plan or aostp_pure_time
        try:
            traj, info = plan(config, limits, model, x0, settings.aostp.multistart)
        except RuntimeError as exc:
            # no AOSTP plan: no path for TOPP-RA and no shape for Ruckig at these limits
            rows.append(_error_row(label, "aostp", limits, exc))
            continue
        x0, nlp = info.pop("x"), info.pop("nlp_trajectory")
        add(label, "aostp", lambda traj=traj, info=info: (traj, info))
        add("TOPP-RA straight joint line", "toppra_straight",
            lambda limits=limits: toppra_equal_guarantee(
                "TOPP-RA straight joint line", P.straight_path(config), config, limits,
                interval, settings.toppra))
        add("TOPP-RA on AOSTP's pure-time path", "toppra_aostp_path",
            lambda limits=limits, traj=traj: toppra_equal_guarantee(
                "TOPP-RA on AOSTP's pure-time path", P.TrajectoryPath(traj), config, limits,
                interval, settings.toppra))
        add("Ruckig (a, j scaled to the limits)", "ruckig",
            lambda limits=limits, nlp=nlp: ruckig_equal_guarantee(
                "Ruckig", config, limits, interval, nlp, settings.ruckig))
    for r in rows:
        same = [o for o in rows if o["limits"] == r["limits"] and o["kind"] == "aostp"
                and "t_motion_s" in o]
        if same and "t_motion_s" in r:
            r["aostp_over_row"] = same[0]["t_motion_s"] / r["t_motion_s"]
    return rows


PAGE_HEADER = ["planner", "limits", "guarantee", "t_motion [s]", "tau/lim at m_lo",
               "tau/lim at m_hi", "verified", "max excess", "executed peak tau/actuator",
               "saturated masses", "effort [V^2 s]", "AOSTP t / row t"]


def page_table(rows: list[dict[str, Any]]) -> tuple[list[str], list[list[Any]]]:
    """The report page's header and rows (rows without figures, e.g. errors, left out)."""
    out = []
    for r in rows:
        if "t_motion_s" not in r:
            continue
        n = len(r["sweep"]["masses"]) if r.get("sweep") else None
        def f4(x: float | None) -> str | None:
            return None if x is None else f"{x:.4f}"

        out.append([r["name"], r["limits"], guarantee_text(r["guarantee"]),
                    f4(r["t_motion_s"]), f4(r["peak_torque_ratio_lo"]),
                    f4(r["peak_torque_ratio_hi"]), r["verified"], r["max_violation"],
                    f4(r.get("sweep_peak_command_ratio")),
                    f"{r['torque_violations']}/{n}" if n else None, r.get("control_effort"),
                    f4(r.get("aostp_over_row"))])
    return PAGE_HEADER, out


def format_equal_guarantee_table(rows: list[dict[str, Any]]) -> str:
    """The rows as a text table, with the guarantee of each limit set under it."""
    lines = [f"{'equal guarantee (pure time)':<40} {'limits':>8} {'t_motion':>8} "
             f"{'tau/lim':>7} {'tau/lim':>7} {'verif.':>6} {'exec.':>6} {'viol.':>6} "
             f"{'effort':>8} {'AOSTP/':>7}",
             f"{'':<40} {'':>8} {'[s]':>8} {'m_lo':>7} {'m_hi':>7} {'':>6} "
             f"{'peak':>6} {'/sweep':>6} {'[V^2 s]':>8} {'row t':>7}",
             "-" * 112]
    n_sweep = None
    for r in rows:
        if "error" in r:
            lines.append(f"{r['name']}: {r['error']}")
            continue
        sweep = r.get("sweep")
        if sweep:
            n_sweep, masses = len(sweep["masses"]), sweep["masses"]
        viol = f"{r['torque_violations']}/{n_sweep}" if "torque_violations" in r else ""
        effort = f"{r['control_effort']:.4f}" if "control_effort" in r else ""
        peak = f"{r['sweep_peak_command_ratio']:.3f}" if "sweep_peak_command_ratio" in r else ""
        ratio = f"{r['aostp_over_row']:.4f}" if "aostp_over_row" in r else ""
        lines.append(f"{r['name'][:40]:<40} {r['limits']:>8} {r['t_motion_s']:8.4f} "
                     f"{r['peak_torque_ratio_lo']:7.4f} {r['peak_torque_ratio_hi']:7.4f} "
                     f"{'yes' if r['verified'] else 'no':>6} {peak:>6} {viol:>6} {effort:>8} "
                     f"{ratio:>7}")
    seen: set[str] = set()
    for r in rows:
        if "guarantee" in r and r["limits"] not in seen:
            seen.add(r["limits"])
            lines.append(f"guarantee of the {r['limits']} rows: {guarantee_text(r['guarantee'])}")
    for r in rows:
        d = r.get("details", {})
        if "gridpoints" in d:
            lines.append(f"{r['name']} ({r['limits']}): {d['gridpoints']} grid points (doubled: "
                         f"{100 * d['grid_change_on_doubling']:.3f} % change), limit scale "
                         f"{d['limit_scale']:.6f} to verify (excess before "
                         f"{d['raw_max_violation']:.2g})")
        elif "scale" in d:
            lines.append(f"{r['name']} ({r['limits']}): lambda {d['scale']:.4f} "
                         f"({d['common_scale_t_motion_s']:.4f} s), then per joint: a_max "
                         + ", ".join(f"{v:.2f}" if b else "not binding (jerk-limited)"
                                     for v, b in zip(d["a_max"], d.get("a_max_binding", [True] * 3),
                                                     strict=True))
                         + " rad/s^2, j_max "
                         + ", ".join(f"{v:.1f}" for v in d["j_max"]) + " rad/s^3")
        elif r.get("kind") == "aostp" and d:
            lines.append(f"{r['name']} ({r['limits']}): k_t = 1 NLP {d['nlp_t_motion_s']:.4f} s"
                         + (", then retimed along its path" if d.get("retimed") else ""))
    if n_sweep:
        lines.append(f"tau/lim = plan max |tau(m)|/tau_max of the row's limits at the interval "
                     f"ends; verif. = Trajectory.verify's test (both ends, relative excess <= "
                     f"{VERIFY_TOLERANCE:g}); exec. peak = max commanded/actuator torque over the "
                     f"sweep {', '.join(f'{m:g}' for m in masses)} kg in the simulated "
                     "controller (feed-forward at 7.5 kg, motor limits enforced); viol. = "
                     "masses at which it saturated; AOSTP/row t < 1: AOSTP faster.")
    return "\n".join(lines)


__all__ = ["EqualGuaranteeConfig", "LimitSet", "PURE_TIME_RETIMING", "aostp_pure_time",
           "equal_guarantee_row", "equal_guarantee_rows", "format_equal_guarantee_table",
           "guarantee", "limit_sets", "load_equal_guarantee_config", "page_table",
           "ruckig_equal_guarantee", "toppra_equal_guarantee", "verify_reference"]
