"""Pure-time retiming: the time-optimal velocity profile along a fixed path (k_e = 0).

For a fixed path theta~(s~) of a stage (its own parameter s~ in [0, 1], c = 1/(1 - s_j),
(6.52)-(6.61)) and beta~ = (ds~/dt)^2, the joint velocity is c theta~' sqrt(beta~) and the
acceleration c^2 (theta~'' beta~ + theta~' beta~'/2), so the torque of (4.14)-(4.16),

    tau(m) = M(theta; m) c^2 (theta~'' beta~ + theta~' beta~'/2) + beta~ C(theta, c theta~'; m)
             + g(theta; m),

is affine in (beta~, beta~') for every mass m, and affine in m (tau = tau0 + m tau1,
(4.30)-(4.64)): "within the limits for every m of the chance interval [m_lo, m_hi]" is
exactly "within them at m_lo and m_hi", as in the NLP's rows (7.15)-(7.19). The velocity rows
(c theta~'_i)^2 beta~ <= thetadot_max_i^2 are linear in beta~, and the motion time
T = (1/c) integral_0^1 ds~ / sqrt(beta~) is convex in beta~. With beta~ a B-spline, the time-
optimal profile along the path is a convex program in its coefficients.

The path is represented exactly on a refined knot vector (``time_optimal.intervals`` equal
intervals rounded up to a multiple of the NLP's, ProblemSettings.refined_intervals; knot
insertion: the coarse spline lies in the fine spline space), and beta~ is optimised on the
same knots with beta~(0) = the stage's start value (gamma_1beta, (7.11)/(7.12): it keeps the
start velocity) and beta~(1) = 0 (the end at rest, as in the NLP). The limits are imposed at
``collocation_points`` points in s~ and beta~ >= 0 also at the time quadrature's nodes; a
primal-dual interior-point method (Mehrotra predictor-corrector on an n x n normal system, n
= intervals + 2) solves it. The result is verified on the check grid
(:meth:`Trajectory.verify`); where it exceeds a limit between collocation points, that limit
is tightened by 1.2 times the excess and the problem solved again (as solve.py's tightening
loop). An unverified result is never returned.

Pure computation (no ROS). Units: s, rad, rad/s, N m, kg, 1/s^2.
"""

from __future__ import annotations

import numpy as np

from aostp_planner.config import AostpConfig
from aostp_planner.model.dynamics import (
    mass_coefficient_terms,
    mass_free_terms,
    motor_torque_limits,
    torque_split,
)
from aostp_planner.spline import BSplineBasis, TimeQuadrature
from aostp_planner.trajectory import Trajectory, shared_basis

__all__ = ["ENERGY_WEIGHTED", "PURE_TIME", "TIME_MODES", "RetimeError", "cell_torque_limits",
           "expected_energy", "refine_coefficients", "remainder", "retime"]

ENERGY_WEIGHTED = "energy_weighted"
"""Time mode: the NLP's weights of problem.yaml (k_t 0.9) as they are."""
PURE_TIME = "pure_time"
"""Time mode: every answer retimed time-optimally along its path (:func:`retime`)."""
TIME_MODES = (ENERGY_WEIGHTED, PURE_TIME)

_VIOLATION_TARGET = 1e-7    # relative excess the verification may show (Verification.ok: 1e-6)
_FLOOR_RATIO = 1e-3         # beta~ (or beta~/(1 - s~)) below which 1/sqrt is extended, 1/s^2
_STEP_TO_BOUNDARY = 0.995


class RetimeError(RuntimeError):
    """No verified retiming was found (the interior-point method did not converge, or the
    tightened problem still violated a limit on the check grid)."""


def refine_coefficients(gamma: np.ndarray, coarse: BSplineBasis,
                        fine: BSplineBasis) -> np.ndarray:
    """Coefficients on ``fine`` of the splines with coefficients ``gamma`` (..., K) on
    ``coarse``: knot insertion, exact to rounding (same curve).

    The fine knot vector contains the coarse one (same order, fine.intervals a multiple of
    coarse.intervals), so the coarse spline lies in the fine space; interpolation at the
    fine Greville abscissae (nonsingular by Schoenberg-Whitney) reproduces it.
    Raises ValueError for another order or a fine count that is not a multiple.
    """
    if fine.order != coarse.order or fine.intervals % coarse.intervals:
        raise ValueError(f"cannot refine {coarse.intervals} intervals of order {coarse.order} "
                         f"onto {fine.intervals} of order {fine.order}")
    gamma = np.asarray(gamma, dtype=float)
    if fine.intervals == coarse.intervals:
        return gamma.copy()
    t = fine.knots
    greville = np.array([np.mean(t[j + 1:j + fine.order]) for j in range(fine.size)])
    values = coarse.evaluate(greville, 0) @ np.moveaxis(gamma, -1, 0).reshape(coarse.size, -1)
    refined = np.linalg.solve(fine.evaluate(greville, 0), values)
    return np.moveaxis(refined.reshape((fine.size, *gamma.shape[:-1])), 0, -1)


def _dot(a: np.ndarray, b: np.ndarray) -> float:
    """a . b without BLAS (a threaded BLAS dot stalls on a loaded machine)."""
    return float(np.einsum("i,i->", a, b))


class _LocalRows:
    """A matrix whose rows each have their nonzeros in ``width`` consecutive columns (B-spline
    rows: local support), stored as (values, columns) per row: products and the weighted Gram
    matrix A^T diag(d) A cost O(rows width^2), not O(rows n^2)."""

    def __init__(self, dense: np.ndarray, width: int) -> None:
        rows, n = dense.shape
        # the basis' polynomial table leaves rounding residues (~1e-60) outside the support
        scale = np.max(np.abs(dense), axis=1, keepdims=True)
        dense = np.where(np.abs(dense) > 1e-13 * scale, dense, 0.0)
        nonzero = dense != 0.0
        first = np.where(nonzero.any(axis=1), np.argmax(nonzero, axis=1), 0)
        first = np.minimum(first, max(n - width, 0))
        self.cols = first[:, None] + np.arange(min(width, n))[None, :]
        self.vals = np.take_along_axis(dense, self.cols, axis=1)
        if np.count_nonzero(self.vals) != np.count_nonzero(dense):
            raise ValueError(f"a row has nonzeros beyond {width} consecutive columns")
        self.n = n
        # rows grouped by their first column: the Gram matrix sums each group's outer
        # products (rows x width^2 products) and scatters one width x width block per group
        self._order = np.argsort(first, kind="stable")
        firsts = first[self._order]
        self._starts = np.flatnonzero(np.r_[True, firsts[1:] != firsts[:-1]])
        block = firsts[self._starts]
        w = self.cols.shape[1]
        offs = np.arange(w)
        self._pairs = ((block[:, None, None] + offs[None, :, None]) * n
                       + block[:, None, None] + offs[None, None, :]).ravel()
        vals = self.vals[self._order]
        self._outer = (vals[:, :, None] * vals[:, None, :]).reshape(rows, -1)

    def __matmul__(self, x: np.ndarray) -> np.ndarray:
        return np.einsum("rw,rw->r", self.vals, x[self.cols])

    def rmatvec(self, y: np.ndarray) -> np.ndarray:
        """A^T y."""
        return np.bincount(self.cols.ravel(), (self.vals * y[:, None]).ravel(), self.n)

    def gram(self, d: np.ndarray) -> np.ndarray:
        """A^T diag(d) A, (n, n)."""
        blocks = np.add.reduceat(self._outer * d[self._order, None], self._starts, axis=0)
        flat = np.bincount(self._pairs, blocks.ravel(), self.n * self.n)
        return flat.reshape(self.n, self.n)


def _collocation(traj: Trajectory, points: int) -> np.ndarray:
    """``points`` collocation points in s~ (both ends included): half equidistant in s~, half
    at equidistant times of ``traj`` (dense where the motion is slow, as the check grid of
    :meth:`Trajectory.verify` is: near the start and the end)."""
    in_time = traj.path_parameter(np.linspace(traj.t_start, traj.t_end, points - points // 2))
    return np.unique(np.concatenate([np.linspace(0.0, 1.0, points // 2), in_time, [0.0, 1.0]]))


class _Problem:
    """min f(x) s.t. A x <= b - margin_rows, for the free beta~ coefficients x (n)."""

    def __init__(self, traj: Trajectory, fine: BSplineBasis, theta: np.ndarray,
                 config: AostpConfig, mass_interval: tuple[float, float],
                 s: np.ndarray) -> None:
        robot, lim = config.robot, config.limits
        self.c = c = traj.c
        self.beta0 = float(traj.gamma_beta[0])
        B0, B1, B2 = fine.matrices(s)
        th, d1, d2 = theta @ B0.T, theta @ B1.T, theta @ B2.T
        free = slice(1, fine.size - 1)        # gamma_1beta fixed (start), gamma_Kbeta = 0
        blocks: list[np.ndarray] = []
        rhs: list[np.ndarray] = []
        self.kinds: list[tuple[str, int]] = []  # (kind, joint) of each block of rows
        tau_max = np.asarray(lim.tau_max)
        terms = (mass_free_terms(robot, th), mass_coefficient_terms(robot, th))
        vel = [c * d1[i] for i in range(3)]
        acc_beta = [c * c * d2[i] for i in range(3)]
        acc_dbeta = [0.5 * c * c * d1[i] for i in range(3)]
        parts = []
        for term in terms:  # coefficients of beta, beta' and the constant, per joint
            a = np.add(term.inertial(acc_beta), term.velocity(vel))
            b = np.asarray(term.inertial(acc_dbeta))
            g = np.stack([np.zeros_like(s), -term.chi2, -term.chi3])
            parts.append((a, b, g))
        (a0, b0, g0), (a1, b1, g1) = parts
        for m in mass_interval:
            for i in range(3):
                row = ((a0[i] + m * a1[i])[:, None] * B0 + (b0[i] + m * b1[i])[:, None] * B1)
                row = row / tau_max[i]
                const = (g0[i] + m * g1[i]) / tau_max[i] + row[:, 0] * self.beta0
                blocks += [row[:, free], -row[:, free]]
                rhs += [1.0 - const, 1.0 + const]
                self.kinds += [("tau", i), ("tau", i)]
        qd_max = np.asarray(lim.thetadot_max)
        inner = slice(1, len(s) - 1)          # beta~ fixed at both ends
        for i in range(3):
            w = (vel[i][inner] / qd_max[i]) ** 2
            row = w[:, None] * B0[inner]
            blocks.append(row[:, free])
            rhs.append(1.0 - row[:, 0] * self.beta0)
            self.kinds.append(("thetadot", i))
        self.quadrature = quad = TimeQuadrature(fine.intervals, config.problem.quadrature_points)
        Q = fine.evaluate(quad.nodes, 0) / quad.jac2[:, None]   # beta~ / jac2 at the nodes
        for M in (B0[inner], Q):                                # beta~ >= 0
            blocks.append(-M[:, free])
            rhs.append(M[:, 0] * self.beta0)
            self.kinds.append(("beta", -1))
        n = fine.size - 2
        blocks.append(np.eye(n))                                # box (problem.yaml)
        rhs.append(np.full(n, config.problem.beta_upper_bound))
        self.kinds.append(("box", -1))
        self.sizes = [len(r) for r in rhs]
        self.A = _LocalRows(np.vstack(blocks), fine.order)
        self.b = np.concatenate(rhs)
        self.Q = _LocalRows(Q[:, free], fine.order)
        self.q0 = Q[:, 0] * self.beta0
        self.w = quad.weights / c
        self.free = free
        self.n = n

    def bounds(self, margins: dict[tuple[str, int], float]) -> np.ndarray:
        """b with relative margins: torque rows 1 - m, velocity rows (1 - m)^2."""
        b = self.b.copy()
        start = 0
        for size, kind in zip(self.sizes, self.kinds, strict=True):
            m = margins.get(kind, 0.0)
            if m and kind[0] == "tau":
                b[start:start + size] -= m
            elif m and kind[0] == "thetadot":
                b[start:start + size] -= 1.0 - (1.0 - m) ** 2
            start += size
        return b

    def objective(self, x: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
        """(T, grad, Hessian) of T = sum w phi(y), y = beta~/jac2 at the quadrature nodes;
        phi = y^(-1/2), continued below the floor by its second-order Taylor polynomial
        (convex, C^2, defined everywhere; it binds only at iterates, not at an optimum)."""
        y = self.Q @ x + self.q0
        floor = _FLOOR_RATIO
        low = y < floor
        z = np.where(low, floor, y)
        phi, d1, d2 = z ** -0.5, -0.5 * z ** -1.5, 0.75 * z ** -2.5
        dy = np.where(low, y - floor, 0.0)
        val = phi + d1 * dy + 0.5 * d2 * dy * dy
        grad_y = d1 + d2 * dy
        w = self.w
        return _dot(w, val), self.Q.rmatvec(w * grad_y), self.Q.gram(w * d2)


def _step(v: np.ndarray, dv: np.ndarray) -> float:
    """The largest step in [0, 1] that keeps v + step dv >= 0."""
    neg = dv < 0.0
    return min(1.0, float(np.min(-v[neg] / dv[neg]))) if neg.any() else 1.0


class _Newton:
    """The primal-dual Newton system of one iterate, reduced to (H + A^T S^-1 Lambda A) dx =
    -r_d - A^T S^-1 (Lambda r_p - r_c) (K = H + A^T S^-1 Lambda A, positive definite: H is);
    r_c is the complementarity right-hand side (s lam - sigma mu, plus Mehrotra's
    second-order term)."""

    def __init__(self, A: _LocalRows, K: np.ndarray, r_d: np.ndarray, r_p: np.ndarray,
                 s: np.ndarray, lam: np.ndarray) -> None:
        self.A, self.K, self.r_d, self.r_p, self.s, self.lam = A, K, r_d, r_p, s, lam

    def direction(self, r_c: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(dx, ds, dlam)."""
        A, s, lam = self.A, self.s, self.lam
        rhs = -self.r_d - A.rmatvec(lam / s * self.r_p - r_c / s)
        dx = np.linalg.solve(self.K, rhs)
        ds = -self.r_p - A @ dx
        return dx, ds, -(r_c + lam * ds) / s


def _interior_point(prob: _Problem, b: np.ndarray, x: np.ndarray, tol: float,
                    max_iter: int) -> tuple[np.ndarray, bool, int]:
    """Primal-dual interior point (Mehrotra predictor-corrector) for min f s.t. A x <= b,
    infeasible start from x. Returns (x, converged, iterations)."""
    A = prob.A
    m = len(b)
    s = np.maximum(b - A @ x, 1e-2)
    lam = np.full(m, 1.0)
    for it in range(1, max_iter + 1):
        f, g, H = prob.objective(x)
        r_d = g + A.rmatvec(lam)
        r_p = A @ x + s - b
        mu = _dot(s, lam) / m
        if (np.max(np.abs(r_d)) <= tol * (1.0 + np.max(np.abs(g)))
                and np.max(np.abs(r_p)) <= 1e-9 and m * mu <= tol * abs(f)):
            return x, True, it - 1
        newton = _Newton(A, H + A.gram(lam / s), r_d, r_p, s, lam)
        try:
            dx, ds, dlam = newton.direction(s * lam)
        except np.linalg.LinAlgError:
            return x, False, it
        alpha = min(_step(s, ds), _step(lam, dlam))
        mu_aff = _dot(s + alpha * ds, lam + alpha * dlam) / m
        sigma = (mu_aff / mu) ** 3
        dx, ds, dlam = newton.direction(s * lam + ds * dlam - sigma * mu)
        alpha = _STEP_TO_BOUNDARY * min(_step(s, ds), _step(lam, dlam))
        x, s, lam = x + alpha * dx, s + alpha * ds, lam + alpha * dlam
    return x, False, max_iter


def _exceeding(traj: Trajectory, config: AostpConfig, mass_interval: tuple[float, float]
               ) -> np.ndarray:
    """s~ of the check-grid points (:meth:`Trajectory.verify`'s times) where a velocity or
    torque limit is exceeded by more than the target, with their grid neighbours."""
    lim = config.limits
    times = np.linspace(traj.t_start, traj.t_end, config.problem.check_points)
    th, qd, qdd = traj.kinematic_state(times)
    tau0, tau1 = torque_split(config.robot, th, qd, qdd)
    tau_max = np.asarray(lim.tau_max)[:, None]
    ratio = np.maximum(np.abs(tau0 + mass_interval[0] * tau1),
                       np.abs(tau0 + mass_interval[1] * tau1)) / tau_max
    ratio = np.maximum(ratio, np.abs(qd) / np.asarray(lim.thetadot_max)[:, None])
    hit = np.flatnonzero(np.max(ratio, axis=0) > 1.0 + _VIOLATION_TARGET)
    near = np.unique(np.clip(np.concatenate([hit - 1, hit, hit + 1]), 0, len(times) - 1))
    return traj.path_parameter(times[near])


def retime(trajectory: Trajectory, config: AostpConfig, mass_interval: tuple[float, float],
           torque_limits: tuple[float, float, float] | None = None) -> Trajectory:
    """The time-optimal trajectory along ``trajectory``'s path (same t_j, s_j, theta~(s~),
    beta~(0); beta~(1) = 0) keeping angle, velocity and torque limits for every mass of
    ``mass_interval`` = [m_lo, m_hi] kg, verified on the check grid.

    The path comes back on ``config.problem.refined_intervals`` equal intervals (the
    same curve). Where the check grid finds a limit exceeded between collocation points,
    those points join the collocation set and the problem is solved again; from the second
    half of the ``tightening_rounds`` on, the exceeded limits are also tightened by 1.2 times
    their excess. If the optimum is not faster than ``trajectory`` (it is at least as fast up
    to the collocation), ``trajectory`` itself is returned. Raises ValueError for a mass
    interval outside 0 <= m_lo <= m_hi or a path basis the refined one cannot hold, and
    :class:`RetimeError` if no verified retiming is found.

    torque_limits: |tau_i| bounds [N m] to plan and verify against instead of limits.tau_max
    (e.g. :func:`cell_torque_limits`: headroom for the joint controller); the result is
    verified against them, so also against limits.tau_max when they are not larger.
    """
    lo, hi = (float(v) for v in mass_interval)
    if not (np.isfinite(lo) and np.isfinite(hi) and 0.0 <= lo <= hi):
        raise ValueError(f"mass interval must satisfy 0 <= m_lo <= m_hi kg, got [{lo}, {hi}]")
    caller = config
    if torque_limits is not None:
        config = config.with_limits(tau_max=tuple(float(v) for v in torque_limits))
    settings = config.problem.time_optimal
    coarse = trajectory.basis
    fine = shared_basis(config.problem.refined_intervals, coarse.order)
    theta = refine_coefficients(trajectory.gamma_theta, coarse, fine)
    x = np.clip(refine_coefficients(trajectory.gamma_beta, coarse, fine)[1:-1], 0.0,
                config.problem.beta_upper_bound)
    points = _collocation(trajectory, settings.collocation_points)
    margins: dict[tuple[str, int], float] = {}
    rounds = settings.tightening_rounds
    for round_ in range(rounds + 1):
        prob = _Problem(trajectory, fine, theta, config, (lo, hi), points)
        x, converged, _its = _interior_point(prob, prob.bounds(margins), x, settings.tol,
                                             settings.max_iter)
        if not converged:
            raise RetimeError("the interior-point method did not converge in "
                              f"{settings.max_iter} iterations")
        gamma_beta = np.concatenate([[prob.beta0], x, [0.0]])
        out = Trajectory(gamma_beta, theta, trajectory.t_start, trajectory.s_start, config)
        check = out.verify((lo, hi))
        excess = {k: v for k, v in check.by_joint.items() if v > _VIOLATION_TARGET}
        if not excess and check.min_beta >= 0.0:
            break
        if check.min_beta < 0.0 or "theta" in {kind for kind, _ in excess}:
            raise RetimeError(f"retimed profile fails the check grid (min beta "
                              f"{check.min_beta:.3g}, excess {excess})")
        points = np.unique(np.concatenate([points, _exceeding(out, config, (lo, hi))]))
        if 2 * (round_ + 1) > rounds:
            for key, value in excess.items():
                margins[key] = margins.get(key, 0.0) + 1.2 * value + 1e-8
    else:
        raise RetimeError(f"still {100 * check.max_violation:.3g} % over a limit after "
                          f"{rounds} rounds")
    if out.duration > trajectory.duration:
        return trajectory
    return Trajectory(out.gamma_beta, out.gamma_theta, out.t_start, out.s_start, caller)


def cell_torque_limits(config: AostpConfig) -> tuple[float, float, float]:
    """|tau_i| bounds [N m] of the planner node's pure-time references: the share
    ``time_optimal.planner_torque_share`` of what each joint can give, min(limits.tau_max,
    |rho_i V_i| u_max) (5.6) (joint 1: 945 of the planning 1134 N m); the rest is the joint
    controller's headroom (a time-optimal reference uses the limits up)."""
    share = config.problem.time_optimal.planner_torque_share
    limits = share * np.minimum(np.asarray(config.limits.tau_max, dtype=float),
                                motor_torque_limits(config.robot))
    return float(limits[0]), float(limits[1]), float(limits[2])


def remainder(trajectory: Trajectory, t: float, config: AostpConfig) -> Trajectory:
    """The rest of ``trajectory`` from time ``t`` [s] as a stage trajectory (6.52)-(6.61):
    t_j = t, s_j = its global path parameter s(t), the same path theta(s) and velocity
    profile beta on [s_j, 1] in s~ = (s - s_j)/(1 - s_j) (beta~(s~) = beta(s), since
    theta~' = (1 - s_j) theta' and c = 1/(1 - s_j)), on ``time_optimal.intervals`` equal
    intervals: interpolated at their Greville abscissae, exact at both ends (so theta, the
    velocity and beta at t_j are those of ``trajectory``), elsewhere to about 1e-9 rad.
    Raises ValueError for t outside [t_start, t_end)."""
    if not (trajectory.t_start <= t < trajectory.t_end):
        raise ValueError(f"t = {t} s lies outside the trajectory's [{trajectory.t_start}, "
                         f"{trajectory.t_end}) s")
    fine = shared_basis(config.problem.refined_intervals, trajectory.basis.order)
    t_knots = fine.knots
    greville = np.array([np.mean(t_knots[j + 1:j + fine.order]) for j in range(fine.size)])
    s_tilde0 = float(trajectory.path_parameter(t)[0])      # on the trajectory's own s~
    s_own = s_tilde0 + greville * (1.0 - s_tilde0)
    th, _, _, beta, _ = trajectory.path(s_own)
    beta[-1] = 0.0
    collocation = fine.evaluate(greville, 0)
    gamma_theta = np.linalg.solve(collocation, th.T).T
    gamma_beta = np.linalg.solve(collocation, beta)
    gamma_beta[-1] = 0.0
    s_j = trajectory.global_path_parameter(t)
    return Trajectory(gamma_beta, gamma_theta, float(t), s_j, config)


def expected_energy(trajectory: Trajectory, config: AostpConfig, mean: float,
                    sigma: float) -> float:
    """E[sum_i integral u_i^2 dt] [V^2 s] of ``trajectory`` for a mass of mean / sigma [kg],
    u = tau / (rho V) (5.6), with the sigma^2 term of (6.18): the NLP's energy integral on
    the trajectory's own basis (:class:`TimeQuadrature`, exact at the end singularity)."""
    basis = trajectory.basis
    quad = TimeQuadrature(basis.intervals, config.problem.quadrature_points)
    th, d1, d2, beta, dbeta = trajectory.path(quad.nodes)
    c = trajectory.c
    beta = np.maximum(beta, 0.0)
    qd = c * d1 * np.sqrt(beta)
    qdd = c * c * (d2 * beta + 0.5 * d1 * dbeta)
    tau0, tau1 = torque_split(config.robot, th, qd, qdd)
    volt = np.asarray(config.robot.tau_per_volt)[:, None]
    u2 = np.sum(((tau0 + mean * tau1) ** 2 + sigma ** 2 * tau1 ** 2) / volt ** 2, axis=0)
    dt = quad.weights / (c * np.sqrt(beta / quad.jac2))
    return _dot(dt, u2)
