"""A planned trajectory: B-spline path and velocity profile, time law, sampling, verification.

The time law is ds/dt = sqrt(beta(s)) (6.44) on the stage's own path parameter; at stage j
the second transformation (6.52)-(6.61) maps [s_j, 1] to s~ in [0, 1] with c = 1/(1 - s_j):
thetadot = c theta~'_e sqrt(beta~), thetaddot = c^2 (theta~''_e beta~ + theta~'_e beta~'/2).

Time as a function of s~ is t(s~) = t_j + (1/c) integral_0^s~ du / sqrt(beta~(u)). With the
substitution s~ = v (2 - v) (so 1 - s~ = (1 - v)^2) the integrand in v is
2 / (c sqrt(beta~(s~) / (1 - s~))), smooth on [0, 1] because beta~ vanishes linearly at s~ = 1.
It is tabulated with Gauss-Legendre on fine cells and inverted by cubic Hermite
interpolation with exact slopes, so any time maps to its path parameter to about 1e-12.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property, lru_cache
from typing import Any

import numpy as np

from aostp_planner.config import AostpConfig, default_config
from aostp_planner.model.dynamics import motor_voltage, torque_split
from aostp_planner.model.kinematics import tcp_position, tcp_velocity
from aostp_planner.spline import BSplineBasis, gauss_legendre

_TABLE_CELLS = 1024
_CELL_NODES = 6


@lru_cache(maxsize=8)
def shared_basis(intervals: int, order: int) -> BSplineBasis:
    """One :class:`BSplineBasis` per (intervals, order), shared by every trajectory.

    Its polynomial table and end values are computed once (about 3.5 ms per new basis),
    not once per trajectory; they are only read, so sharing changes no number.
    """
    return BSplineBasis(intervals, order)


@dataclass(frozen=True)
class _TimeGrid:
    """Points v in [0, 1] of the time table with s~ = v (2 - v) and the B-spline basis at
    s~, evaluated once: every trajectory's beta~ there is ``basis @ gamma_beta``, the same
    numbers as ``BSplineBasis.evaluate(s, 0) @ gamma_beta`` at a fraction of the cost."""

    v: np.ndarray
    inner: np.ndarray              # 1 - s~ > 1e-12 (else the limit at s~ = 1 applies)
    one_minus: np.ndarray          # max(1 - s~, 1e-300)
    basis: np.ndarray              # (N, K)

    @classmethod
    def at(cls, v: np.ndarray, basis: BSplineBasis) -> _TimeGrid:
        s = v * (2.0 - v)
        one_minus = 1.0 - s
        grid = cls(v, one_minus > 1e-12, np.maximum(one_minus, 1e-300), basis.evaluate(s, 0))
        for arr in (grid.v, grid.inner, grid.one_minus, grid.basis):
            arr.flags.writeable = False
        return grid


@lru_cache(maxsize=8)
def _time_grid(intervals: int, order: int
               ) -> tuple[_TimeGrid, _TimeGrid, np.ndarray, np.ndarray]:
    """The time table's cell edges and Gauss-Legendre nodes in v (``_TABLE_CELLS`` cells,
    ``_CELL_NODES`` nodes each), the nodes' weights times the cell width h, and the row
    B'(1) (1, K) of the basis derivatives at s~ = 1."""
    basis = shared_basis(intervals, order)
    edges = np.linspace(0.0, 1.0, _TABLE_CELLS + 1)
    x, w = gauss_legendre(_CELL_NODES, 0.0, 1.0)
    h = edges[1] - edges[0]
    nodes = edges[:-1, None] + h * x[None, :]
    hw = h * w
    hw.flags.writeable = False
    end_row = basis.evaluate(1.0, 1)
    end_row.flags.writeable = False
    return _TimeGrid.at(edges, basis), _TimeGrid.at(nodes.ravel(), basis), hw, end_row


@dataclass(frozen=True)
class Verification:
    """Limits checked on a fine time grid. Violations are relative (0 = on the limit)."""

    max_violation: float
    by_kind: dict[str, float]
    by_joint: dict[tuple[str, int], float]
    peak_torque_ratio: float
    check_points: int
    min_beta: float

    @property
    def ok(self) -> bool:
        return self.max_violation <= 1e-6 and self.min_beta >= 0.0


@dataclass(frozen=True)
class Trajectory:
    """theta(t) of one stage, from its full coefficient vectors.

    gamma_beta: (K,) [1/s^2]; gamma_theta: (3, K) [rad]; t_start [s]; s_start = s_j.
    K = L + order - 1 on L equal intervals (the NLP's L = spline.intervals, or a refined L).
    """

    gamma_beta: np.ndarray
    gamma_theta: np.ndarray
    t_start: float = 0.0
    s_start: float = 0.0
    config: AostpConfig = field(default_factory=default_config, repr=False)

    @cached_property
    def basis(self) -> BSplineBasis:
        """The basis of the coefficients: the configured order on K - order + 1 equal
        intervals (K = len(gamma_beta); the NLP's own K gives spline.intervals, a retimed
        trajectory of :mod:`aostp_planner.time_optimal` its refined knot vector)."""
        order = self.config.problem.order
        return shared_basis(len(self.gamma_beta) - order + 1, order)

    @property
    def c(self) -> float:
        return 1.0 / (1.0 - self.s_start)

    # -- path ------------------------------------------------------------------------------
    def path(self, s: np.ndarray) -> tuple[np.ndarray, ...]:
        """(theta~, theta~', theta~'', beta~, beta~') at s~: shapes (3,N) x3, (N,) x2."""
        B, B1, B2 = self.basis.matrices(s)
        g = self.gamma_theta
        return (g @ B.T, g @ B1.T, g @ B2.T, B @ self.gamma_beta, B1 @ self.gamma_beta)

    @cached_property
    def _end_slope(self) -> float:
        """-d beta~/d s~ at s~ = 1 [1/s^2], > 0 where beta~ vanishes linearly there."""
        b = self.basis
        return float(-(_time_grid(b.intervals, b.order)[3] @ self.gamma_beta)[0])

    def _dt_dv(self, grid: _TimeGrid) -> np.ndarray:
        """dt/dv = 2 / (c sqrt(beta~(s~) / (1 - s~))) at the grid's v (module docstring);
        at s~ = 1 the limit 2 / (c sqrt(-beta~'(1)))."""
        beta = grid.basis @ self.gamma_beta
        ratio = np.where(grid.inner, beta / grid.one_minus, self._end_slope)
        with np.errstate(invalid="ignore", divide="ignore"):
            return 2.0 / (self.c * np.sqrt(ratio))

    @cached_property
    def _time_table(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(v_k, t_k - t_start, dt/dv at v_k) on the cell edges."""
        b = self.basis
        edges, nodes, hw, _ = _time_grid(b.intervals, b.order)
        weighted = self._dt_dv(nodes).reshape(-1, len(hw)) * hw[None, :]
        # each cell's sum left to right: the numbers of weighted.sum(axis=1), 5x faster
        cell = weighted[:, 0].copy()
        for k in range(1, len(hw)):
            cell += weighted[:, k]
        times = np.concatenate([[0.0], np.cumsum(cell)])
        return edges.v, times, self._dt_dv(edges)

    @property
    def duration(self) -> float:
        """t_f - t_j [s]."""
        return float(self._time_table[1][-1])

    @property
    def t_end(self) -> float:
        return self.t_start + self.duration

    def path_parameter(self, t: np.ndarray | float) -> np.ndarray:
        """s~ at the times t [s] (clipped to the stage)."""
        v_k, t_k, slope = self._time_table
        tau = np.clip(np.atleast_1d(np.asarray(t, dtype=float)) - self.t_start, 0.0, t_k[-1])
        idx = np.clip(np.searchsorted(t_k, tau, side="right") - 1, 0, len(t_k) - 2)
        t0, t1 = t_k[idx], t_k[idx + 1]
        dt = t1 - t0
        u = (tau - t0) / dt
        dv0, dv1 = dt / slope[idx], dt / slope[idx + 1]  # dv/du at both cell ends
        v0, v1 = v_k[idx], v_k[idx + 1]
        h00 = 2 * u**3 - 3 * u**2 + 1
        h10 = u**3 - 2 * u**2 + u
        h01 = -2 * u**3 + 3 * u**2
        h11 = u**3 - u**2
        v = h00 * v0 + h10 * dv0 + h01 * v1 + h11 * dv1
        v = np.clip(v, 0.0, 1.0)
        return v * (2.0 - v)

    # -- sampling --------------------------------------------------------------------------
    def kinematic_state(self, t: np.ndarray | float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """theta [rad], thetadot [rad/s], thetaddot [rad/s^2] at times t, each (3, N)."""
        s = self.path_parameter(t)
        th, d1, d2, beta, dbeta = self.path(s)
        beta = np.maximum(beta, 0.0)
        c = self.c
        qd = c * d1 * np.sqrt(beta)
        qdd = c * c * (d2 * beta + 0.5 * d1 * dbeta)
        return th, qd, qdd

    def joint_samples(self, t: np.ndarray | float, mass: float
                      ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """theta [rad], thetadot [rad/s], thetaddot [rad/s^2] and the inverse-dynamics torque
        tau = tau0 + m tau1 [N m] of (4.30)-(4.64) for payload ``mass`` [kg] at t, each (3, N):
        the part of :meth:`sample` a joint trajectory needs."""
        th, qd, qdd = self.kinematic_state(t)
        tau0, tau1 = torque_split(self.config.robot, th, qd, qdd)
        return th, qd, qdd, tau0 + mass * tau1

    def sample(self, t: np.ndarray | float, mass: float) -> dict[str, np.ndarray]:
        """State, torque [N m], voltage [V] and TCP position [m] / velocity [m/s] at t."""
        robot = self.config.robot
        th, qd, qdd, tau = self.joint_samples(t, mass)
        return {
            "t": np.atleast_1d(np.asarray(t, dtype=float)),
            "theta": th,
            "thetadot": qd,
            "thetaddot": qdd,
            "tau": tau,
            "u": motor_voltage(robot, tau),
            "tcp": tcp_position(robot, th),
            "tcp_velocity": tcp_velocity(robot, th, qd),
        }

    def beta_at_time(self, t: float) -> float:
        """beta~(s~(t)) [1/s^2], e.g. gamma_1beta for the next stage (7.12)."""
        return float(self.path(self.path_parameter(t))[3][0])

    def global_path_parameter(self, t: float) -> float:
        """s(t) on the original [0, 1] path parameter: s = s_j + s~ (1 - s_j)."""
        return float(self.s_start + self.path_parameter(t)[0] * (1.0 - self.s_start))

    def verify(self, mass_interval: tuple[float, float], points: int | None = None) -> Verification:
        """Check angle, velocity and torque limits (at both chance masses) on a fine time grid."""
        n = points or self.config.problem.check_points
        s_fine = np.linspace(0.0, 1.0, n)
        min_beta = float(np.min(self.basis.evaluate(s_fine, 0)[:-1] @ self.gamma_beta))
        return check_limits(self, self.config, mass_interval, points=n, min_beta=min_beta)

    @property
    def gamma(self) -> np.ndarray:
        """All 4 K coefficients (32 for the NLP's basis): gamma_beta then gamma_theta1..3
        (7.2)."""
        return np.concatenate([self.gamma_beta, self.gamma_theta.ravel()])


def check_limits(reference: Any, config: AostpConfig, mass_interval: tuple[float, float],
                 tau_max: Any = None, points: int | None = None,
                 min_beta: float = 0.0) -> Verification:
    """The verification of any plan with ``t_start``, ``t_end`` and ``kinematic_state``
    (a :class:`Trajectory`, or a sampled peer plan): angle, velocity and torque limits
    (``tau_max`` [N m], default limits.tau_max) at both ends of ``mass_interval`` [kg] on
    ``points`` (default problem.check_points) equal time steps. ``min_beta``: the caller's
    smallest beta on the path (a sampled plan has none: 0). A non-finite value or duration
    is an infinite violation."""
    lim = config.limits
    n = points or config.problem.check_points
    times = np.linspace(reference.t_start, reference.t_end, n)
    th, qd, qdd = reference.kinematic_state(times)
    tau0, tau1 = torque_split(config.robot, th, qd, qdd)
    tau = np.asarray(lim.tau_max if tau_max is None else tau_max, dtype=float)[:, None]
    ratios = np.maximum(
        np.abs(tau0 + mass_interval[0] * tau1), np.abs(tau0 + mass_interval[1] * tau1)
    ) / tau
    per_joint = {
        "theta": np.max(np.abs(th), axis=1) / np.asarray(lim.theta_max) - 1.0,
        "thetadot": np.max(np.abs(qd), axis=1) / np.asarray(lim.thetadot_max) - 1.0,
        "tau": np.max(ratios, axis=1) - 1.0,
    }
    by_kind = {kind: float(np.max(v)) for kind, v in per_joint.items()}
    by_joint = {(kind, i): float(v[i]) for kind, v in per_joint.items() for i in range(3)}
    finite = (all(np.isfinite(v) for v in by_kind.values())
              and bool(np.isfinite(reference.t_end - reference.t_start)))
    return Verification(
        max_violation=max(0.0, *by_kind.values()) if finite else float("inf"),
        by_kind=by_kind,
        by_joint=by_joint,
        peak_torque_ratio=float(np.max(ratios)),
        check_points=n,
        min_beta=min_beta,
    )
