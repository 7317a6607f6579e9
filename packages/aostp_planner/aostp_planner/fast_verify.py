"""Sub-millisecond verification of candidate coefficients: limits, duration, objective.

Used on every approximated trajectory before it leaves the planner. The basis matrices of a
fixed fine grid in the stage's path parameter are precomputed, so a check is a few small
matrix products and one vectorised evaluation of the closed-form dynamics.

The grid is s~ = v (2 - v) with v uniform on [0, 1]: it is densest near the end point,
where the arm slows down (uniform in time there as well). Every limit is a pointwise
condition along the path, so a fine path grid checks the same set as a fine time grid.
Duration and objective use the NLP's own quadrature (exact treatment of the singular end).

:meth:`FastVerifier.check` runs the compiled kernel of :mod:`aostp_planner.codegen.verify_kernel`
(C generated from the same CasADi expressions, built once and cached on disk; 0.07 ms for
the 2000 grid points and 64 quadrature nodes, about 14 times faster) and gives the results of
:meth:`FastVerifier.check_reference`, the NumPy implementation, to rounding (its sine and
cosine are its own, within 0.78 ulp). The NumPy path is used instead when there is no
compiled kernel (no C compiler, ``AOSTP_SOLVER_BUILD=expand``) and for any input or
intermediate value that is not finite, so the handling of NaN and infinity is the NumPy
path's.

:meth:`FastVerifier.check_free` is the lookup's path: it takes the 21 free coefficients and the
kernel input vector :meth:`FastVerifier.prepare` builds once per query (the fixed coefficients
(7.3)-(7.13) of the start state and end angles, the chance interval, the limits), and one
kernel call writes the free ones into its input buffer and checks: the same coefficients as
:func:`~aostp_planner.problem.coefficients` (the same floating-point operations) without
building the coefficient matrices, and the same QuickCheck as :meth:`FastVerifier.check`.

The check is on the fine grid itself (``check_points`` points of the path parameter, every
limit at every point), not on a coarser grid with a margin: fewer points would change the
verdict on trajectories that touch a limit between them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from aostp_planner.codegen.verify_kernel import Grids, compiled_kernel
from aostp_planner.config import AostpConfig, default_config
from aostp_planner.model.dynamics import torque_split
from aostp_planner.problem import PlanningInput, coefficients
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
        """Every limit kept (to 1e-6 relative), beta >= 0, every figure finite (NaN: False)."""
        return (math.isfinite(self.max_violation) and self.max_violation <= 1e-6
                and math.isfinite(self.peak_torque_ratio) and self.min_beta >= 0.0
                and math.isfinite(self.objective))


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
        K = self.basis.size
        # where the free coefficients x (7.14) lie in the kernel input vector: gamma_2..K-1 beta,
        # then gamma_3..K-1 theta of each joint
        self._free_index = np.concatenate(
            [np.arange(1, K - 1)] + [np.arange(K * (i + 1) + 2, K * (i + 2) - 1) for i in range(3)])
        self._template = np.zeros(4 * K + 5 + len(self._limit_vector))
        # prepare(): gamma_1beta, gamma_1theta (3), gamma_2theta (3), gamma_Ktheta (3), then c,
        # mass_lo, mass_hi, mass_mean, mass_sigma
        self._fixed_index = np.array([0, K, 2 * K, 3 * K, K + 1, 2 * K + 1, 3 * K + 1,
                                      2 * K - 1, 3 * K - 1, 4 * K - 1, *range(4 * K, 4 * K + 5)])
        self._template[4 * K + 5:] = self._limit_vector
        self._start_slope = float(self.basis.evaluate(0.0, 1)[0, 1])  # B'_2(0), as coefficients()
        prob = self.config.problem
        self._k = (prob.k_t, prob.k_e)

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
        return self._result(out)

    def _result(self, out: list[float]) -> QuickCheck:
        """The QuickCheck of the kernel's finite :data:`~.verify_kernel.OUTPUTS`."""
        th_ratio, thd_ratio, peak, min_beta, duration, energy, _ = out
        violation = max(th_ratio - 1.0, thd_ratio - 1.0, peak - 1.0, 0.0)
        k_t, k_e = self._k
        return QuickCheck(violation, peak, min_beta, duration, energy,
                          k_t * duration + k_e * energy, len(self.s))

    def prepare(self, inp: PlanningInput) -> np.ndarray:
        """The kernel input vector of ``inp`` with the free coefficients left zero (see
        :meth:`check_free`): gamma_1beta = beta_j and gamma_Kbeta = 0, gamma_1theta = theta_j,
        gamma_2theta = theta_j + thetadot_j / (B'_2(0) c sqrt(beta_j)) and gamma_Ktheta =
        theta_f (7.3)-(7.13), c = 1/(1 - s_j), the chance interval, mean and sigma [kg], the
        limits. The floating-point operations of :func:`~aostp_planner.problem.coefficients`
        in the same order, on Python floats (the same IEEE doubles); beta_j <= 0, s_j = 1 or
        anything that would divide by zero: in NumPy, as there (inf / NaN, a RuntimeWarning).
        """
        st, m = inp.start, inp.mass
        lo, hi = m.interval
        beta_j, s_j = float(st.beta), float(st.s)
        if beta_j > 0.0 and s_j != 1.0:
            c = 1.0 / (1.0 - s_j)
            scale = self._start_slope * c * math.sqrt(beta_j)
            if scale != 0.0:
                th, thd = st.theta, st.thetadot
                p = self._template.copy()
                p[self._fixed_index] = (
                    beta_j, th[0], th[1], th[2], th[0] + thd[0] / scale,
                    th[1] + thd[1] / scale, th[2] + thd[2] / scale, *inp.theta_f,
                    c, lo, hi, m.mean, m.sigma)
                return p
        return self._prepare_numpy(inp, lo, hi)

    def _prepare_numpy(self, inp: PlanningInput, lo: float, hi: float) -> np.ndarray:
        """:meth:`prepare` in NumPy float64 for any start state (the edge cases)."""
        K = self.basis.size
        st, m = inp.start, inp.mass
        p = self._template.copy()
        beta_j = np.float64(st.beta)
        c = 1.0 / (1.0 - np.float64(st.s))
        th = np.asarray(st.theta, dtype=float)
        rows = p[K:4 * K].reshape(3, K)
        rows[:, 0] = th
        rows[:, 1] = th + np.asarray(st.thetadot, dtype=float) / (self._start_slope * c
                                                                   * np.sqrt(beta_j))
        rows[:, K - 1] = inp.theta_f
        p[0] = beta_j
        p[4 * K:4 * K + 5] = (c, lo, hi, m.mean, m.sigma)
        return p

    def check_free(self, x: np.ndarray, prepared: np.ndarray, inp: PlanningInput) -> QuickCheck:
        """:meth:`check` of the free coefficients ``x`` (21) of ``inp``, ``prepared`` =
        :meth:`prepare` (inp) (not modified): one kernel call. Without a kernel, for another
        shape of x and for anything not finite: :meth:`check` of the coefficients
        :func:`~aostp_planner.problem.coefficients` assembles (the NumPy path)."""
        if self.kernel is not None and np.shape(x) == self._free_index.shape:
            out = self.kernel(prepared, self._free_index, x)
            if math.isfinite(sum(out)):
                return self._result(out)
        gb, gt = coefficients(self.basis, x, inp.parameter_vector(*self._k))
        m = inp.mass
        return self.check(gb, gt, inp.start.s, m.interval, m.mean, m.sigma)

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
