"""Solving the AOSTP NLP with IPOPT: cold, warm and multistart, with verification.

Every returned :class:`Solution` has been checked on the fine time grid of the config
(``check_points``): where the limits are exceeded between collocation points, the affected
bounds are tightened by the observed excess and the problem is re-solved warm (at most
``_MAX_TIGHTENING`` rounds), so a successful solution satisfies every limit on the check
grid to 1e-6 relative.
"""

from __future__ import annotations

import copy
import math
import time
from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from aostp_planner.active_set_newton import ActiveSetNewton
from aostp_planner.codegen.solver import library_folder
from aostp_planner.condensed_ipm import CondensedIpm
from aostp_planner.config import AostpConfig, default_config
from aostp_planner.errors import InputError
from aostp_planner.problem import (
    N_FREE,
    AostpProblem,
    MassModel,
    PlanningInput,
    StartState,
    coefficients,
)
from aostp_planner.trajectory import Trajectory, Verification

_MAX_TIGHTENING = 4
_VIOLATION_TARGET = 1e-7
_KIND_ROWS = {"theta": ("theta",), "thetadot": ("thetadot_sq",), "tau": ("tau_lo", "tau_hi")}


@dataclass
class Solution:
    """One solved planning problem."""

    input: PlanningInput
    status: str
    success: bool
    iterations: int
    solve_time_s: float
    x: np.ndarray
    lam_g: np.ndarray
    lam_x: np.ndarray
    objective: float
    duration: float
    energy: float
    trajectory: Trajectory
    verification: Verification
    active: list[tuple[str, int, int, float]] = field(default_factory=list)
    margins: dict[tuple[str, int], float] = field(default_factory=dict)
    starts: int = 1

    @property
    def t_f(self) -> float:
        """Absolute end time [s]."""
        return self.input.start.t + self.duration

    @property
    def gamma(self) -> np.ndarray:
        return self.trajectory.gamma

    @property
    def verified(self) -> bool:
        return self.success and self.verification.ok

    def summary(self) -> dict[str, Any]:
        """JSON-ready figures of the solution."""
        return {
            "status": self.status,
            "success": self.success,
            "verified": self.verified,
            "t_f": self.t_f,
            "duration": self.duration,
            "energy": self.energy,
            "objective": self.objective,
            "max_violation": self.verification.max_violation,
            "peak_torque_ratio": self.verification.peak_torque_ratio,
            "solve_time_s": self.solve_time_s,
            "iterations": self.iterations,
            "starts": self.starts,
            "gamma": self.gamma.tolist(),
            "active_constraints": [
                {"kind": k, "joint": j + 1, "point": J, "multiplier": lam}
                for k, j, J, lam in self.active
            ],
        }


def validate_input(inp: PlanningInput, config: AostpConfig) -> None:
    """Refuse inputs the NLP cannot stand for, with a one-line reason (InputError)."""
    lim = config.limits
    m = inp.mass
    if not (math.isfinite(m.mean) and m.mean >= 0.0):
        raise InputError(f"mass mean must be a finite number >= 0 kg, got {m.mean}")
    if not (math.isfinite(m.sigma) and m.sigma >= 0.0):
        raise InputError(f"mass standard deviation must be finite and >= 0 kg, got {m.sigma}")
    if m.distribution not in ("normal", "uniform"):
        raise InputError(f"distribution must be normal or uniform, got {m.distribution!r}")
    if not (0.0 < m.alpha < 1.0):
        raise InputError(f"alpha must lie in (0, 1), got {m.alpha}")
    st = inp.start
    checks = (("target", inp.theta_f, lim.theta_max), ("start", st.theta, lim.theta_max),
              ("start velocity", st.thetadot, lim.thetadot_max))
    for label, values, limits in checks:
        for i, (v, bound) in enumerate(zip(values, limits, strict=True)):
            if not math.isfinite(v):
                raise InputError(f"{label} joint {i + 1} is not finite: {v}")
            if abs(v) > bound:
                raise InputError(
                    f"{label} joint {i + 1} = {v:.4f} lies outside the limit +-{bound}"
                )
    if not (0.0 <= st.s < 1.0) or not math.isfinite(st.s):
        raise InputError(f"start path parameter must lie in [0, 1), got {st.s}")
    if not (math.isfinite(st.beta) and st.beta > 0.0):
        raise InputError(f"start beta must be finite and > 0 1/s^2, got {st.beta}")


def validate_target(theta_f, config: AostpConfig) -> None:
    """Refuse a joint-space target outside the joint limits (InputError)."""
    for i, (v, bound) in enumerate(zip(theta_f, config.limits.theta_max, strict=True)):
        if not math.isfinite(v) or abs(v) > bound:
            raise InputError(f"target joint {i + 1} = {v} lies outside the limit +-{bound} rad")


class AostpSolver:
    """IPOPT on the (compiled) AOSTP NLP. Build once per process and reuse."""

    def __init__(self, config: AostpConfig | None = None) -> None:
        self.config = config or default_config()
        self.problem = AostpProblem(self.config)
        folder = library_folder(self.problem)
        settings = self.config.problem.solver
        base = {
            "ipopt.tol": settings.tol,
            "ipopt.acceptable_tol": settings.acceptable_tol,
            "ipopt.max_iter": settings.max_iter,
            "ipopt.print_level": settings.print_level,
            "ipopt.linear_solver": settings.linear_solver,
            "ipopt.sb": "yes",
            "ipopt.compl_inf_tol": settings.compl_inf_tol,
            "print_time": False,
            "show_eval_warnings": False,
        }
        warm = {
            **base,
            "ipopt.warm_start_init_point": "yes",
            "ipopt.warm_start_bound_push": 1e-9,
            "ipopt.warm_start_slack_bound_push": 1e-9,
            "ipopt.warm_start_mult_bound_push": 1e-9,
            "ipopt.mu_init": 1e-7,
        }
        from_previous = {
            **warm,
            "ipopt.warm_start_bound_push": settings.stage1_bound_push,
            "ipopt.warm_start_slack_bound_push": settings.stage1_bound_push,
            "ipopt.warm_start_mult_bound_push": settings.stage1_bound_push,
            "ipopt.mu_init": settings.stage1_mu_init,
        }
        if folder is not None:
            source: Any = str(folder / "aostp_nlp.so")
            self._sens = ca.external("aostp_sens", str(folder / "aostp_sens.so"))
            self._integrals = ca.external("aostp_integrals", str(folder / "aostp_sens.so"))
            self.constraint_function = ca.external("nlp_g", str(folder / "aostp_nlp.so"))
            self.compiled = True
        else:
            source = self.problem.nlp
            base["expand"] = True
            warm["expand"] = True
            from_previous["expand"] = True
            self._sens = self.problem.sensitivity_function
            self._integrals = self.problem.integrals
            x, p = self.problem.symbols
            self.constraint_function = ca.Function("nlp_g", [x, p], [self.problem.nlp["g"]])
            self.compiled = False
        self._source, self._options = source, (base, warm, from_previous)
        self._cold = ca.nlpsol("aostp_cold", "ipopt", source, base)
        self._warm = ca.nlpsol("aostp_warm", "ipopt", source, warm)
        self._from_previous = ca.nlpsol("aostp_from_previous", "ipopt", source, from_previous)
        self._lbx, self._ubx = self.problem.variable_bounds()
        self._newton = ActiveSetNewton(self._cold)
        self._ipm = CondensedIpm(self._cold, settings.tol, settings.compl_inf_tol,
                                 settings.ipm_mu_init, settings.ipm_max_iter)

    def with_time_limit(self, seconds: float) -> AostpSolver:
        """A solver sharing this one's problem whose IPOPT runs stop after ``seconds`` s wall.

        An interrupted run returns an unverified solution (IPOPT Maximum_WallTime_Exceeded),
        so the caller's fallback applies instead of the planner blocking on an input no
        trajectory satisfies (IPOPT alone took about a minute to give up on one).
        """
        if not (math.isfinite(seconds) and seconds > 0.0):
            raise InputError(f"time limit must be finite and > 0 s, got {seconds!r}")
        other = copy.copy(self)
        base, warm, from_previous = ({**o, "ipopt.max_wall_time": float(seconds)}
                                     for o in self._options)
        other._options = (base, warm, from_previous)
        other._cold = ca.nlpsol("aostp_cold_limited", "ipopt", self._source, base)
        other._warm = ca.nlpsol("aostp_warm_limited", "ipopt", self._source, warm)
        other._from_previous = ca.nlpsol("aostp_from_previous_limited", "ipopt", self._source,
                                         from_previous)
        ipm = self._ipm
        other._ipm = CondensedIpm(other._cold, ipm.tol, ipm.compl_inf_tol, ipm.mu_init,
                                  ipm.max_iter, max_wall_s=float(seconds))
        other._newton = ActiveSetNewton(other._cold)
        return other

    # -- inputs ------------------------------------------------------------------------------
    def stage0_input(self, mass: MassModel, theta_f=None, theta_0=None) -> PlanningInput:
        """Stage 0 from rest at theta_0 (default: section 8.1) to theta_f."""
        nominal = self.config.problem.nominal
        start = StartState(theta=tuple(theta_0 or nominal.theta_0),
                           beta=self.config.problem.beta_start)
        return PlanningInput(start, tuple(theta_f or nominal.theta_f), mass)

    def stage1_input(self, previous: Trajectory, t_1: float, mass: MassModel,
                     theta_f=None, start: StartState | None = None) -> PlanningInput:
        """Stage 1 from the state of ``previous`` at t_1 (scenarios 5 and 6).

        start: the stage-1 start to use instead, e.g. the measured arm state at t_1 with s_1
        and beta_1 of ``previous`` (8.64)-(8.66), :func:`aostp_planner.measured_state.
        stage1_start`; its time must be t_1 [s].
        """
        if start is not None:
            if start.stage != 1 or abs(start.t - t_1) > 1e-9:
                raise InputError(f"a stage-1 start must be at t_1 = {t_1} s with stage 1, got "
                                 f"t = {start.t} s, stage {start.stage}")
            nominal = self.config.problem.nominal
            return PlanningInput(start, tuple(theta_f or nominal.theta_f), mass)
        theta, thetadot, _ = previous.kinematic_state(t_1)
        start = StartState(
            theta=tuple(float(v) for v in theta[:, 0]),
            thetadot=tuple(float(v) for v in thetadot[:, 0]),
            s=previous.global_path_parameter(t_1),
            beta=previous.beta_at_time(t_1),
            t=t_1,
            stage=1,
        )
        nominal = self.config.problem.nominal
        return PlanningInput(start, tuple(theta_f or nominal.theta_f), mass)

    # -- solving -------------------------------------------------------------------------------
    def trajectory(self, inp: PlanningInput, x: np.ndarray) -> Trajectory:
        p = inp.parameter_vector(self.config.problem.k_t, self.config.problem.k_e)
        gb, gt = coefficients(self.problem.basis, x, p)
        return Trajectory(gb, gt, inp.start.t, inp.start.s, self.config)

    def _run(self, inp: PlanningInput, x0: np.ndarray, lam_g0, lam_x0,
             lbg: np.ndarray, ubg: np.ndarray, solver: ca.Function | None = None):
        """One NLP run: ``solver`` if given, else IPOPT warm (multipliers given) or cold.

        A cold run uses the condensed interior-point method first when the config's
        ``cold_method`` says so; if it fails, IPOPT runs and its status names the failure.
        """
        p = inp.parameter_vector(self.config.problem.k_t, self.config.problem.k_e)
        warm = lam_g0 is not None
        note = ""
        if solver is None and not warm and self.config.problem.solver.cold_method == (
                "condensed_ipm"):
            fast = self._ipm.solve(np.asarray(x0, dtype=float), p, lbg, ubg, self._lbx,
                                   self._ubx)
            if fast.success:
                result = {"x": fast.x, "lam_g": fast.lam_g, "lam_x": fast.lam_x, "f": fast.f}
                stats = {"success": True, "return_status": "Condensed_IPM_Converged",
                         "iter_count": fast.iterations}
                return result, stats, p
            if fast.reason == "wall time exceeded":  # the time limit holds for the fallback too
                result = {"x": fast.x, "lam_g": fast.lam_g, "lam_x": fast.lam_x, "f": fast.f}
                return result, {"success": False, "iter_count": fast.iterations,
                                "return_status": "Maximum_WallTime_Exceeded (condensed IPM)"}, p
            note = f" (condensed IPM: {fast.reason} after {fast.iterations} iterations; IPOPT)"
        if solver is None:
            solver = self._warm if warm else self._cold
        args = {"x0": x0, "p": p, "lbg": lbg, "ubg": ubg, "lbx": self._lbx, "ubx": self._ubx}
        if warm:
            args["lam_g0"] = lam_g0
            args["lam_x0"] = lam_x0 if lam_x0 is not None else np.zeros(N_FREE)
        result = solver(**args)
        stats = dict(solver.stats())
        stats["return_status"] = str(stats["return_status"]) + note
        return result, stats, p

    def _screened_run(self, inp: PlanningInput, x0: np.ndarray, lam_g0, lam_x0,
                      margins: dict[tuple[str, int], float], solver: ca.Function | None = None):
        """Solve with only a subset of the collocation rows, adding rows until none is violated.

        Rows left out get infinite bounds, which IPOPT drops from its KKT system. The subset
        problem is a relaxation of the full one; its optimum, once it violates no left-out
        row, is a local optimum of the full problem with the left-out rows inactive. The
        subset starts as every ``stride``-th collocation point plus the rows that are close
        to their bounds at the start point (e.g. a warm start's active set).
        """
        lbg, ubg = self.problem.constraint_bounds(margins)
        stride = self.config.problem.screening_stride
        if stride <= 1:
            result, stats, p = self._run(inp, x0, lam_g0, lam_x0, lbg, ubg, solver)
            return result, stats, p, int(stats["iter_count"])
        points = self.problem.row_points
        keep = (points % stride == 0) | (points == points[-1])
        p = inp.parameter_vector(self.config.problem.k_t, self.config.problem.k_e)
        keep |= self._near_rows(np.asarray(self.constraint_function(x0, p)).ravel(), lbg, ubg)
        iterations = 0
        for _ in range(8):
            sub_lbg = np.where(keep, lbg, -np.inf)
            sub_ubg = np.where(keep, ubg, np.inf)
            result, stats, p = self._run(inp, x0, lam_g0, lam_x0, sub_lbg, sub_ubg, solver)
            solver = None
            iterations += int(stats["iter_count"])
            x = np.asarray(result["x"]).ravel()
            g = np.asarray(self.constraint_function(x, p)).ravel()
            add = self._near_rows(g, lbg, ubg) & ~keep
            if not add.any() or not stats["success"]:
                break
            near_points = np.unique(points[add])
            keep |= np.isin(points, np.concatenate([near_points - 1, near_points,
                                                    near_points + 1]))
            x0 = x
            lam_g0 = np.asarray(result["lam_g"]).ravel()
            lam_x0 = np.asarray(result["lam_x"]).ravel()
        return result, stats, p, iterations

    def _near_rows(self, g: np.ndarray, lbg: np.ndarray, ubg: np.ndarray) -> np.ndarray:
        """Rows violated or within the screening band of a bound (relative to the bound)."""
        band = self.config.problem.screening_band
        with np.errstate(invalid="ignore"):
            upper = np.isfinite(ubg) & (g > ubg - band * np.maximum(1.0, np.abs(ubg)))
            lower = np.isfinite(lbg) & (g < lbg + band * np.maximum(1.0, np.abs(lbg)))
        return upper | lower

    def solve(
        self,
        inp: PlanningInput,
        *,
        x0: np.ndarray | None = None,
        lam_g0: np.ndarray | None = None,
        lam_x0: np.ndarray | None = None,
        multistart: bool = False,
        warm: Solution | None = None,
        newton: bool = True,
        previous: Solution | None = None,
    ) -> Solution:
        """Solve one problem: cold, warm (from ``warm`` or given multipliers) or multistart.

        With ``warm`` the active-set Newton fast path is tried first (``newton=True``); it is
        accepted only if it passes the optimality and fine-grid tests, else IPOPT runs warm.
        ``previous``: the solution of the stage this input continues (e.g. theta_0R for a
        stage-1 input from its state at t_1); without ``x0``, ``warm`` and ``multistart`` the
        solve starts from its remainder (see :meth:`_solve_from_previous`).
        """
        validate_input(inp, self.config)
        if (previous is not None and warm is None and x0 is None and not multistart
                and inp.start.s > previous.input.start.s):
            return self._solve_from_previous(inp, previous)
        if warm is not None:
            fast = self._newton_from(inp, warm) if newton else None
            if fast is not None:
                return fast
            return self._solve_verified(inp, warm.x, warm.lam_g, warm.lam_x, dict(warm.margins))
        if multistart:
            started = time.perf_counter()
            guesses = self.problem.multistart_guesses(inp)
            if x0 is not None:
                guesses.insert(0, np.asarray(x0, dtype=float))
            solutions = self.local_optima(inp, guesses)
            verified = [sol for sol in solutions if sol.verified]
            best = min(verified, key=lambda sol: sol.objective) if verified else solutions[-1]
            best.starts = len(guesses)
            best.solve_time_s = time.perf_counter() - started
            return best
        if x0 is None:
            x0 = self.problem.initial_guess(inp)
        return self._solve_verified(inp, np.asarray(x0, dtype=float), lam_g0, lam_x0)

    def local_optima(self, inp: PlanningInput,
                     guesses: list[np.ndarray] | None = None) -> list[Solution]:
        """One verified-or-not IPOPT solve per start (default: the problem's multistart
        guesses, problem.py ``multistart_guesses``), in the order of the starts.

        The local optima a multistart meets: :meth:`solve` with ``multistart=True`` keeps
        the verified one of least objective; the branch studies (``aostp study weighting``)
        list them all. Starts that reach the same optimum give (numerically) equal
        solutions; the caller de-duplicates if it needs distinct optima.
        """
        validate_input(inp, self.config)
        starts = guesses if guesses is not None else self.problem.multistart_guesses(inp)
        return [self._solve_verified(inp, np.asarray(g, dtype=float), None, None)
                for g in starts]

    def _newton_from(self, inp: PlanningInput, warm: Solution) -> Solution | None:
        """Newton on the warm solution's active set; None if it does not pass every test.

        The warm and final active sets are classified on constraint values already at hand
        (the final ones are Newton's last evaluation, at the returned x). The answer is
        verified on the time grid (``Trajectory.verify``) like every IPOPT answer.
        """
        started = time.perf_counter()
        k = (self.config.problem.k_t, self.config.problem.k_e)
        p = inp.parameter_vector(*k)
        p_warm = warm.input.parameter_vector(*k)
        lbg, ubg = self.problem.constraint_bounds(warm.margins)
        g_warm = np.asarray(self.constraint_function(warm.x, p_warm)).ravel()
        strict, _ = ActiveSetNewton.classify(g_warm, warm.lam_g, lbg, ubg)
        result = self._newton.solve(warm.x, warm.lam_g, strict, p, lbg, ubg)
        if not result.success:
            return None
        traj = self.trajectory(inp, result.x)
        verification = traj.verify(inp.mass.interval)
        if not verification.ok:
            return None
        f, duration, energy = (float(v) for v in self._integrals(result.x, p))
        g = result.g if result.g is not None else np.asarray(
            self.constraint_function(result.x, p)).ravel()
        final, _ = ActiveSetNewton.classify(g, result.lam_g, lbg, ubg)
        layout = self.problem.row_layout
        return Solution(
            input=inp, status="Newton_Converged", success=True, iterations=result.iterations,
            solve_time_s=time.perf_counter() - started, x=result.x, lam_g=result.lam_g,
            lam_x=np.zeros(N_FREE), objective=f, duration=duration, energy=energy,
            trajectory=traj, verification=verification,
            active=[(layout[r][0], layout[r][1], layout[r][2], float(result.lam_g[r]))
                    for r in np.where(final)[0]],
            margins=dict(warm.margins),
        )

    def _solve_from_previous(self, inp: PlanningInput, previous: Solution) -> Solution:
        """Stage ``inp`` started from the remainder of ``previous`` from s_j.

        x0 is the least-squares fit of the stage's free coefficients to the previous
        trajectory on [s_j, 1] (:meth:`AostpProblem.remainder_guess`), the multipliers are the
        previous ones moved to the nearest collocation points, and IPOPT runs warm with the
        config's ``stage1_mu_init``. (IPOPT from that x0 but cold pushes the near-active
        point back to the central path of mu = 0.1 and needs more iterations than from the
        straight-line guess.) If the result is not verified, the default cold solve runs and
        its status says so.
        """
        started = time.perf_counter()
        x0 = self.problem.remainder_guess(inp, previous.trajectory)
        if not np.all(np.isfinite(x0)):
            cold = self._solve_verified(inp, self.problem.initial_guess(inp), None, None)
            cold.status = f"{cold.status} (remainder of the previous stage not finite; cold)"
            return cold
        lam0 = self.problem.transfer_multipliers(inp, previous.input.start.s, previous.lam_g)
        sol = self._solve_verified(inp, x0, lam0, np.zeros(N_FREE), first=self._from_previous)
        if sol.verified:
            sol.status = f"{sol.status} (from the previous stage's remainder)"
            return sol
        cold = self._solve_verified(inp, self.problem.initial_guess(inp), None, None)
        cold.status = f"{cold.status} (start from the previous stage: {sol.status}; cold)"
        cold.iterations += sol.iterations
        cold.solve_time_s = time.perf_counter() - started
        return cold

    def _solve_verified(self, inp, x0, lam_g0, lam_x0, margins=None,
                        first: ca.Function | None = None) -> Solution:
        started = time.perf_counter()
        margins = margins if margins is not None else {}
        iterations = 0
        first_status = ""
        strict: np.ndarray | None = None  # active rows of the round before a tightening
        for _ in range(_MAX_TIGHTENING + 1):
            fast = self._tightened_newton(inp, x0, lam_g0, strict, margins)
            if fast is not None:
                result, stats, p, its = fast
            else:
                result, stats, p, its = self._screened_run(inp, x0, lam_g0, lam_x0, margins,
                                                           first)
            first = None
            first_status = first_status or str(stats["return_status"])
            iterations += its
            x = np.asarray(result["x"]).ravel()
            traj = self.trajectory(inp, x)
            verification = traj.verify(inp.mass.interval)
            success = bool(stats["success"])
            excess = {k: v for k, v in verification.by_joint.items() if v > _VIOLATION_TARGET}
            if not success or not excess or verification.max_violation > 0.05:
                break
            strict, _ = self.classify_rows(x, p, np.asarray(result["lam_g"]).ravel(), margins)
            for (kind, joint), value in excess.items():
                for row in _KIND_ROWS[kind]:
                    margins[(row, joint)] = margins.get((row, joint), 0.0) + 1.2 * value + 1e-8
            x0, lam_g0, lam_x0 = x, np.asarray(result["lam_g"]).ravel(), np.asarray(
                result["lam_x"]).ravel()
        lam_g = np.asarray(result["lam_g"]).ravel()
        f, duration, energy = (float(v) for v in self._integrals(x, p))
        status = str(stats["return_status"])
        if first_status != status:  # the tightening re-solves ran warm after another method
            status = f"{status} (first run: {first_status})"
        return Solution(
            input=inp,
            status=status,
            success=success,
            iterations=iterations,
            solve_time_s=time.perf_counter() - started,
            x=x,
            lam_g=lam_g,
            lam_x=np.asarray(result["lam_x"]).ravel(),
            objective=f,
            duration=duration,
            energy=energy,
            trajectory=traj,
            verification=verification,
            active=self.active_set(inp, x, lam_g, margins),
            margins=margins,
        )

    def _tightened_newton(self, inp: PlanningInput, x: np.ndarray, lam_g: np.ndarray | None,
                          strict: np.ndarray | None, margins: dict[tuple[str, int], float]):
        """A tightening round by Newton on the previous round's active set, or None.

        Tightening shrinks a few bounds by about 1e-5 relative; the active set then usually
        stays, and Newton (:class:`ActiveSetNewton`, with its full optimality test) replaces
        the warm IPOPT run (about 11 iterations). None (IPOPT runs) when switched off in the
        config, on the first round, or when Newton fails a test.
        """
        if strict is None or lam_g is None or not self.config.problem.solver.tightening_newton:
            return None
        p = inp.parameter_vector(self.config.problem.k_t, self.config.problem.k_e)
        lbg, ubg = self.problem.constraint_bounds(margins)
        res = self._newton.solve(x, lam_g, strict, p, lbg, ubg)
        if not res.success:
            return None
        result = {"x": res.x, "lam_g": res.lam_g, "lam_x": np.zeros(N_FREE)}
        stats = {"success": True, "return_status": "Newton_Converged",
                 "iter_count": res.iterations}
        return result, stats, p, res.iterations

    def classify_rows(self, sol_x: np.ndarray, p: np.ndarray, lam_g: np.ndarray,
                      margins: dict[tuple[str, int], float]) -> tuple[np.ndarray, np.ndarray]:
        """(strictly active mask, weakly active mask) of the constraint rows.

        A row is strictly active when its multiplier exceeds its slack (both scaled by the
        bound): an interior-point method leaves multipliers of about mu/slack on inactive
        rows, so a threshold on the multiplier alone misclassifies rows close to a bound.
        """
        g = np.asarray(self.constraint_function(sol_x, p)).ravel()
        lbg, ubg = self.problem.constraint_bounds(margins)
        return ActiveSetNewton.classify(g, lam_g, lbg, ubg)

    def active_set(self, inp: PlanningInput, x: np.ndarray, lam_g: np.ndarray,
                   margins: dict[tuple[str, int], float]) -> list[tuple[str, int, int, float]]:
        """Strictly active rows: (kind, joint index, collocation index, multiplier)."""
        p = inp.parameter_vector(self.config.problem.k_t, self.config.problem.k_e)
        strict, _ = self.classify_rows(x, p, lam_g, margins)
        layout = self.problem.row_layout
        return [(layout[r][0], layout[r][1], layout[r][2], float(lam_g[r]))
                for r in np.where(strict)[0]]

    def evaluate(self, inp: PlanningInput, x: np.ndarray) -> tuple[float, float, float]:
        """(objective, duration [s], energy [V^2 s]) of free coefficients x at input inp."""
        p = inp.parameter_vector(self.config.problem.k_t, self.config.problem.k_e)
        return tuple(float(v) for v in self._integrals(x, p))  # type: ignore[return-value]
