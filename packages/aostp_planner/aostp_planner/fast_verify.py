"""Sub-millisecond verification of candidate coefficients: limits, duration, objective.

Used on every approximated trajectory before it leaves the planner. The basis matrices of a
fixed fine grid in the stage's path parameter are precomputed, so a check is a few small
matrix products and one vectorised evaluation of the closed-form dynamics.

The grid is s~ = v (2 - v) with v uniform on [0, 1]: it is densest near the end point,
where the arm slows down (uniform in time there as well). Every limit is a pointwise
condition along the path, so a fine path grid checks the same set as a fine time grid.
Duration and objective use the NLP's own quadrature (exact treatment of the singular end).

:meth:`FastVerifier.check` runs the compiled kernel of :mod:`aostp_planner.codegen.verify_kernel`
(C generated from the same CasADi expressions, built once and cached on disk; about 6 times
faster) and gives the results of :meth:`FastVerifier.check_reference`, the NumPy
implementation, to rounding. The NumPy path is used instead when there is no compiled kernel
(no C compiler, ``AOSTP_SOLVER_BUILD=expand``) and for any input or intermediate value that
is not finite, so the handling of NaN and infinity is the NumPy path's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from aostp_planner.codegen.verify_kernel import Grids, compiled_kernel
from aostp_planner.config import AostpConfig, default_config
from aostp_planner.model.dynamics import torque_split
from aostp_planner.spline import BSplineBasis, TimeQuadrature


@dataclass(frozen=True)
class QuickCheck:
    """Result of a quick verification (violations relative: 0 = on the limit)."""

    max_violation: float
    peak_torque_ratio: float
    min_beta: float
    duration: float
    energy: float
    objective: float
    points: int = 0

    @property
    def ok(self) -> bool:
        return (bool(np.isfinite(self.max_violation)) and self.max_violation <= 1e-6
                and bool(np.isfinite(self.peak_torque_ratio)) and self.min_beta >= 0.0
                and bool(np.isfinite(self.objective)))


class FastVerifier:
    """Precomputed bases on a check grid and on the quadrature nodes."""

    def __init__(self, config: AostpConfig | None = None, points: int | None = None) -> None:
        self.config = config or default_config()
        prob = self.config.problem
        self.basis = BSplineBasis(prob.intervals, prob.order)
        n = points or prob.check_points
        v = np.linspace(0.0, 1.0, n)
        self.s = v * (2.0 - v)
        self._B = self.basis.matrices(self.s)
        self.quadrature = TimeQuadrature(prob.intervals, prob.quadrature_points)
        self._Q = self.basis.matrices(self.quadrature.nodes)
        lim = self.config.limits
        self._theta_max = np.asarray(lim.theta_max)[:, None]
        self._thetadot_max = np.asarray(lim.thetadot_max)[:, None]
        self._tau_max = np.asarray(lim.tau_max)[:, None]
        self._volt2 = (np.asarray(self.config.robot.tau_per_volt) ** 2)[:, None]
        self._limit_vector = np.concatenate([lim.theta_max, lim.thetadot_max, lim.tau_max])
        self._shapes = ((self.basis.size,), (3, self.basis.size))
        self.kernel = compiled_kernel(
            self.config, Grids(self.basis, self.s, self._B, self.quadrature, self._Q))

    def _state(self, mats, gamma_beta, gamma_theta, c):
        B, B1, B2 = mats
        th, d1, d2 = gamma_theta @ B.T, gamma_theta @ B1.T, gamma_theta @ B2.T
        beta, dbeta = B @ gamma_beta, B1 @ gamma_beta
        qd = c * d1 * np.sqrt(np.maximum(beta, 0.0))
        qdd = c * c * (d2 * beta + 0.5 * d1 * dbeta)
        return th, qd, qdd, beta

    def check(self, gamma_beta: np.ndarray, gamma_theta: np.ndarray, s_start: float,
              mass_interval: tuple[float, float], mass_mean: float, mass_sigma: float
              ) -> QuickCheck:
        """Limits at both chance masses on the check grid; duration, energy, objective.

        By the compiled kernel if there is one, else (and for anything not finite) by
        :meth:`check_reference`; both give the same results to rounding.
        """
        if self.kernel is None or (np.shape(gamma_beta), np.shape(gamma_theta)) != self._shapes:
            return self.check_reference(gamma_beta, gamma_theta, s_start, mass_interval,
                                        mass_mean, mass_sigma)
        out = self.kernel(self.kernel_input(gamma_beta, gamma_theta, s_start, mass_interval,
                                            mass_mean, mass_sigma))
        if not math.isfinite(sum(out)):  # NaN / inf somewhere: exactly the NumPy semantics
            return self.check_reference(gamma_beta, gamma_theta, s_start, mass_interval,
                                        mass_mean, mass_sigma)
        th_ratio, thd_ratio, peak, min_beta, duration, energy, _ = out
        violation = max(th_ratio - 1.0, thd_ratio - 1.0, peak - 1.0, 0.0)
        prob = self.config.problem
        objective = prob.k_t * duration + prob.k_e * energy
        return QuickCheck(violation, peak, min_beta, duration, energy, objective, len(self.s))

    def kernel_input(self, gamma_beta: np.ndarray, gamma_theta: np.ndarray, s_start: float,
                     mass_interval: tuple[float, float], mass_mean: float, mass_sigma: float
                     ) -> np.ndarray:
        """The compiled kernel's input vector (order: ``codegen.verify_kernel.PARAMETERS``)."""
        lo, hi = mass_interval
        return np.concatenate((np.ravel(gamma_beta), np.ravel(gamma_theta),
                               (1.0 / (1.0 - s_start), lo, hi, mass_mean, mass_sigma),
                               self._limit_vector), dtype=float)

    def check_reference(self, gamma_beta: np.ndarray, gamma_theta: np.ndarray,
                        s_start: float, mass_interval: tuple[float, float], mass_mean: float,
                        mass_sigma: float) -> QuickCheck:
        """:meth:`check` in NumPy (the reference of the compiled kernel)."""
        c = 1.0 / (1.0 - s_start)
        robot = self.config.robot
        th, qd, qdd, beta = self._state(self._B, gamma_beta, gamma_theta, c)
        tau0, tau1 = torque_split(robot, th, qd, qdd)
        lo, hi = mass_interval
        ratio = np.maximum(np.abs(tau0 + lo * tau1), np.abs(tau0 + hi * tau1)) / self._tau_max
        peak = float(ratio.max())
        violation = max(
            float((np.abs(th) / self._theta_max).max()) - 1.0,
            float((np.abs(qd) / self._thetadot_max).max()) - 1.0,
            peak - 1.0,
            0.0,
        )
        min_beta = float(beta[:-1].min())
        q = self.quadrature
        thq, qdq, qddq, betaq = self._state(self._Q, gamma_beta, gamma_theta, c)
        t0, t1 = torque_split(robot, thq, qdq, qddq)
        expected_u2 = (((t0 + mass_mean * t1) ** 2 + mass_sigma**2 * t1**2) / self._volt2).sum(0)
        with np.errstate(invalid="ignore", divide="ignore"):
            dt = q.weights / (c * np.sqrt(betaq / q.jac2))
        duration = float(dt.sum())
        energy = float((dt * expected_u2).sum())
        prob = self.config.problem
        objective = prob.k_t * duration + prob.k_e * energy
        if not np.isfinite(violation):
            violation = float("inf")
        return QuickCheck(violation, peak, min_beta, duration, energy, objective, len(self.s))
