"""The empty return motion theta_f -> theta_0 after the drop-off, planned by the planner.

The return is a plan like every other (spec section 1.4), solved for the empty arm (0 kg)
and verified before use, with its own weighting and torque limits (``config/planner.yaml``
``return_motion``, :class:`ReturnMotionSettings`): by default time-optimal (k_t = 1,
k_e = 0: no bag to protect, the arm may go as fast as the empty arm allows) within the joint,
velocity and torque limits, the torque limits being those the cell's motors can apply
(``torque_limit: motor``, |rho_i V_i| u_max (5.6); the printed tau_max of joint 1, 1134 N m,
is more than its motor gives, 945 N m) less ``torque_margin`` (relative) for the joint
controller's feedback on top of the feed-forward. The controller would otherwise clip, and a
joint clipped longer than the protective stop's saturation time stops the arm. With
``retime: true`` the nominal return's NLP path is retimed time-optimally at 0 kg within the
same limits (:func:`aostp_planner.time_optimal.retime`) and kept if it verifies and is faster.

The nominal return starts at the nominal end point (config/problem.yaml ``nominal.theta_f``)
and is solved once per problem definition and return settings; it is cached on disk next to
the compiled solver (``<cache>/<solver key>/return_<return problem hash>.json``: coefficients,
the NLP's solution and multipliers, objective, energy), so a cached plan of other settings
(e.g. the former k_t = 0.9 return) is never read. A cached plan is used only if it passes
verification again, else it is solved anew. A bag whose final target differs from the nominal
one (a vision correction) gets a return from that target (:func:`plan_return` with
``theta_start``): warm from the nominal return's solution (active-set Newton, then warm
IPOPT, then a cold solve from its point), memoised in memory per target (targets are
continuous draws; only the nominal return goes to disk; about 0.5-1 s each). The planner
node publishes the nominal return untagged at start-up and, at the DROPPED of a bag whose
reference went to a corrected target, the return from it with the bag's tag on
/planner/return_reference (SplineTrajectory, stage STAGE_RETURN); the controller checks it
like any reference (baggage_cell_sim/reference_check.py) from where its arm is.

Pure Python (no ROS). Units: s, rad, N m, V^2 s.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
from collections import OrderedDict
from dataclasses import asdict, dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from aostp_common.config_schema import Range, build, read_yaml, setting
from aostp_planner.codegen.cache import cache_dir
from aostp_planner.codegen.solver import cache_key
from aostp_planner.config import AostpConfig
from aostp_planner.model.dynamics import motor_torque_limits
from aostp_planner.problem import AostpProblem
from aostp_planner.trajectory import Trajectory, Verification

PLANNER_FILE = Path(__file__).resolve().parent / "config" / "planner.yaml"
EMPTY = (0.0, 0.0)
"""The mass interval of the empty arm, kg."""
TARGET_DIGITS = 9
"""A target [rad] is memoised rounded to this many decimals (1e-9 rad: the same point)."""
MEMO_TARGETS = 256
"""Per-target returns kept in memory per configuration (oldest dropped first)."""
TORQUE_LIMITS = ("motor", "planning")


class ReturnPlanError(RuntimeError):
    """The return motion could not be planned (the solve failed verification)."""


@dataclass(frozen=True)
class ReturnMotionSettings:
    """``planner.yaml`` ``return_motion``: weighting and torque limits of the empty return.

    k_t: time weight of the return's objective [1]; its energy weight is k_e = 1 - k_t
    (1: time-optimal). torque_limit: ``motor`` = min(tau_max, |rho V| u_max) per joint (what
    the motors can apply, (5.6)), ``planning`` = limits.yaml tau_max as the bag motions use.
    torque_margin: relative share of that limit kept free at the collocation points for the
    controller's feedback (config/problem.yaml ``torque_margin`` of the return problem).
    """

    k_t: float = setting("1", Range(0.0, 1.0), doc="time weight; k_e = 1 - k_t")
    torque_limit: str = setting(choices=TORQUE_LIMITS, doc="motor | planning")
    torque_margin: float = setting("1", Range(0.0, 0.5, hi_open=True),
                                   doc="relative torque headroom for the feedback")
    retime: bool = setting(doc="nominal return: retime the NLP's path time-optimally")

    @property
    def torque_share(self) -> float:
        """Share of the torque limit the return may use [1]."""
        return 1.0 - self.torque_margin


@dataclass(frozen=True)
class ReturnPlan:
    """A verified return motion (t_start = 0, s_start = 0) with its figures.

    theta_start: where it starts [rad] (the nominal end point or a bag's corrected target).
    solution: the NLP solution it came from (None: read from a cache without one).
    """

    trajectory: Trajectory
    verification: Verification
    objective: float
    energy: float      # V^2 s
    cached: bool       # True: read from the disk cache, False: solved now
    theta_start: tuple[float, float, float] = (math.nan, math.nan, math.nan)
    solution: object | None = None
    retimed: bool = False   # True: the NLP path retimed time-optimally (time_optimal.py)

    @property
    def duration(self) -> float:
        """Motion time of the return [s]."""
        return self.trajectory.duration


@lru_cache(maxsize=1)
def default_settings() -> ReturnMotionSettings:
    """The ``return_motion`` section of the packaged ``config/planner.yaml`` (the file as a
    whole is validated by ``uniform_route.load_planner_settings``; ConfigError names the key)."""
    data = read_yaml(PLANNER_FILE)
    section = data.get("return_motion") if isinstance(data, dict) else None
    return build(ReturnMotionSettings, section, root="planner.return_motion",
                 source=PLANNER_FILE)


def return_config(config: AostpConfig, settings: ReturnMotionSettings) -> AostpConfig:
    """``config`` with the return's weights, torque limits and torque margin."""
    tau = np.asarray(config.limits.tau_max, dtype=float)
    if settings.torque_limit == "motor":
        tau = np.minimum(tau, motor_torque_limits(config.robot))
    return (config.with_problem(k_t=settings.k_t, k_e=1.0 - settings.k_t,
                                torque_margin=settings.torque_margin)
            .with_limits(tau_max=tuple(float(v) for v in tau)))


def cache_path(config: AostpConfig, settings: ReturnMotionSettings) -> Path:
    """The disk cache file of the nominal return: keyed by the return problem's hash (its
    weights, limits, margin and end points) and, if retimed, the retiming settings, in the
    compiled solver's folder."""
    rcfg = return_config(config, settings)
    key = rcfg.problem_hash()
    if settings.retime:
        text = json.dumps([key, asdict(rcfg.problem.time_optimal)], sort_keys=True, default=str)
        key = hashlib.sha256(text.encode()).hexdigest()
    return cache_dir() / cache_key(AostpProblem(config)) / f"return_{key[:16]}.json"


_NOMINAL: dict[tuple[int, ReturnMotionSettings], ReturnPlan] = {}
_TARGETS: dict[tuple[int, ReturnMotionSettings], OrderedDict] = {}
_SOLVERS: dict[tuple[int, ReturnMotionSettings], object] = {}


def plan_return(config: AostpConfig, settings: ReturnMotionSettings | None = None,
                theta_start=None) -> ReturnPlan:
    """The return motion of ``config`` to the nominal start theta_0, from ``theta_start``
    [rad] (default: the nominal end point theta_f).

    Memoised per config object and settings (and target); the nominal return is also cached
    on disk. A ``theta_start`` equal to the nominal end point (to 1e-9 rad) is the nominal
    return. Raises :class:`ReturnPlanError` if no verified plan is found, and
    :class:`aostp_planner.errors.InputError` for a start outside the joint limits.
    """
    settings = settings if settings is not None else default_settings()
    key = (id(config), settings)
    nominal = _NOMINAL.get(key)
    if nominal is None:
        path = cache_path(config, settings)
        nominal = _read(path, config, settings)
        if nominal is None:
            nominal = _solve(config, settings, None, None)
            if settings.retime:
                nominal = _retimed(config, settings, nominal)
            _write(path, nominal)
        _NOMINAL[key] = nominal
    if theta_start is None:
        return nominal
    target = tuple(round(float(v), TARGET_DIGITS) for v in np.asarray(theta_start).ravel())
    if len(target) != 3 or not all(math.isfinite(v) for v in target):
        from aostp_planner.errors import InputError

        raise InputError(f"return start must be 3 finite angles [rad], got {theta_start!r}")
    if np.allclose(target, nominal.theta_start, rtol=0.0, atol=10.0 ** -TARGET_DIGITS):
        return nominal
    memo = _TARGETS.setdefault(key, OrderedDict())
    plan = memo.get(target)
    if plan is None:
        plan = _solve(config, settings, target, nominal)
        memo[target] = plan
        while len(memo) > MEMO_TARGETS:
            memo.popitem(last=False)
    return plan


def _solver(config: AostpConfig, settings: ReturnMotionSettings):
    from aostp_planner.solve import AostpSolver

    key = (id(config), settings)
    solver = _SOLVERS.get(key)
    if solver is None:
        solver = _SOLVERS[key] = AostpSolver(return_config(config, settings))
    return solver


def _solve(config: AostpConfig, settings: ReturnMotionSettings, theta_start,
           nominal: ReturnPlan | None) -> ReturnPlan:
    """Solve the return from ``theta_start`` (None: the nominal end point), warm from
    ``nominal``'s solution when given."""
    from aostp_planner.solve import Solution

    solver = _solver(config, settings)
    rcfg = solver.config
    start = tuple(theta_start) if theta_start is not None else tuple(rcfg.problem.nominal.theta_f)
    inp = solver.stage0_input(rcfg.mass_model(0.0), theta_f=rcfg.problem.nominal.theta_0,
                              theta_0=start)
    sol = None
    warm = nominal.solution if nominal is not None else None
    if isinstance(warm, Solution):
        sol = solver.solve(inp, warm=warm)
        if not sol.verified:
            sol = solver.solve(inp, x0=warm.x)
    if sol is None or not sol.verified:
        sol = solver.solve(inp)
    if not sol.verified:
        raise ReturnPlanError(f"return trajectory solve failed: {sol.status}")
    return ReturnPlan(sol.trajectory, sol.verification, float(sol.objective),
                      float(sol.energy), cached=False, theta_start=start, solution=sol)


def _retimed(config: AostpConfig, settings: ReturnMotionSettings,
             plan: ReturnPlan) -> ReturnPlan:
    """``plan``'s path retimed time-optimally at 0 kg within the return's torque limits less
    the margin (:func:`aostp_planner.time_optimal.retime`), if that verifies and is faster;
    else ``plan`` (the retiming is an improvement, never a condition). Its NLP solution stays
    the warm start of the per-target returns."""
    from aostp_planner.time_optimal import retime

    rcfg = return_config(config, settings)
    limits = tuple(float(v) * settings.torque_share for v in rcfg.limits.tau_max)
    try:
        traj = retime(plan.trajectory, config, EMPTY, torque_limits=limits)
    except Exception:  # noqa: BLE001 - any failure of the retiming keeps the verified NLP plan
        return plan
    traj = Trajectory(traj.gamma_beta, traj.gamma_theta, 0.0, 0.0, rcfg)
    check = traj.verify(EMPTY)
    if not check.ok or traj.duration >= plan.duration:
        return plan
    return ReturnPlan(traj, check, *_figures(traj, rcfg), cached=False,
                      theta_start=plan.theta_start, solution=plan.solution, retimed=True)


def _figures(traj: Trajectory, rcfg: AostpConfig) -> tuple[float, float]:
    """(objective k_t T + k_e E, energy E = integral sum u_i^2 dt [V^2 s]) at 0 kg, E by the
    trapezoidal rule on the check grid."""
    t = np.linspace(traj.t_start, traj.t_end, rcfg.problem.check_points)
    u = traj.sample(t, 0.0)["u"]
    energy = float(np.trapezoid(np.sum(u * u, axis=0), t))
    return rcfg.problem.k_t * traj.duration + rcfg.problem.k_e * energy, energy


def _read(path: Path, config: AostpConfig,
          settings: ReturnMotionSettings) -> ReturnPlan | None:
    """The cached nominal plan if it is complete and passes verification again, else None."""
    from aostp_planner.solve import Solution

    rcfg = return_config(config, settings)
    try:
        data = json.loads(path.read_text())
        traj = Trajectory(np.asarray(data["gamma_beta"], dtype=float),
                          np.asarray(data["gamma_theta"], dtype=float), 0.0, 0.0, rcfg)
        objective, energy = float(data["objective"]), float(data["energy"])
        x, lam_g, lam_x = (np.asarray(data[k], dtype=float) for k in ("x", "lam_g", "lam_x"))
        nlp = Trajectory(np.asarray(data["nlp_gamma_beta"], dtype=float),
                         np.asarray(data["nlp_gamma_theta"], dtype=float), 0.0, 0.0, rcfg)
        retimed = bool(data["retimed"])
    except (OSError, ValueError, KeyError, TypeError):
        return None
    start = tuple(float(v) for v in rcfg.problem.nominal.theta_f)
    if not np.allclose(traj.kinematic_state(0.0)[0][:, 0], start, rtol=0.0, atol=1e-9):
        return None
    check = traj.verify(EMPTY)
    if not check.ok or not nlp.verify(EMPTY).ok:
        return None
    solver = _solver(config, settings)
    inp = solver.stage0_input(rcfg.mass_model(0.0), theta_f=rcfg.problem.nominal.theta_0,
                              theta_0=start)
    sol = Solution(input=inp, status="cached", success=True, iterations=0, solve_time_s=0.0,
                   x=x, lam_g=lam_g, lam_x=lam_x, objective=objective,
                   duration=nlp.duration, energy=energy, trajectory=nlp,
                   verification=nlp.verify(EMPTY))
    return ReturnPlan(traj, check, objective, energy, cached=True, theta_start=start,
                      solution=sol, retimed=retimed)


def _write(path: Path, plan: ReturnPlan) -> None:
    """Atomic replace; a read-only cache only costs the next start a solve."""
    traj = plan.trajectory
    sol = plan.solution
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        nlp = sol.trajectory
        tmp.write_text(json.dumps({"gamma_beta": traj.gamma_beta.tolist(),
                                   "gamma_theta": traj.gamma_theta.tolist(),
                                   "nlp_gamma_beta": nlp.gamma_beta.tolist(),
                                   "nlp_gamma_theta": nlp.gamma_theta.tolist(),
                                   "retimed": plan.retimed,
                                   "objective": plan.objective, "energy": plan.energy,
                                   "x": np.asarray(sol.x).tolist(),
                                   "lam_g": np.asarray(sol.lam_g).tolist(),
                                   "lam_x": np.asarray(sol.lam_x).tolist()}))
        tmp.replace(path)
    except (OSError, AttributeError):
        pass
