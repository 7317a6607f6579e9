"""Newton steps on a known active set: the fast path for neighbouring problems.

When a solution of a nearby input is at hand (a database neighbour, the previous bag), its
strictly active rows usually stay active. The optimum of the new input then solves the
equality-constrained KKT system on that set,

    grad f(x) + g_A,x(x)^T chi_A = 0,   g_A(x) = b_A                      (13.92)-(13.95)

which Newton's method solves in two or three steps with the exact Hessian of the Lagrangian.
Afterwards the result must pass the full optimality test: every multiplier keeps its sign
and no other row violates its bound. Otherwise the active set has changed and the caller
falls back to IPOPT, so this path only ever makes good answers faster, never different.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

_MAX_STEPS = 6
_RESIDUAL_TOL = 1e-10
_FEAS_TOL = 1e-9


_CHORD_RATE = 0.1
"""A step on the kept Hessian (chord step) must shrink the KKT residual at least this much,
else the Hessian is evaluated anew (the exact-Newton step)."""


@dataclass
class NewtonResult:
    """x, the multipliers, the steps, success and why; ``g``: the constraint values at x
    (None when not evaluated there)."""

    x: np.ndarray
    lam_g: np.ndarray
    iterations: int
    success: bool
    reason: str
    g: np.ndarray | None = None


class ActiveSetNewton:
    """Newton on the KKT system of a fixed active set, with the NLP functions of IPOPT."""

    def __init__(self, nlp_solver: ca.Function) -> None:
        self._grad_f = nlp_solver.get_function("nlp_grad_f")
        self._jac_g = nlp_solver.get_function("nlp_jac_g")
        self._hess = nlp_solver.get_function("nlp_hess_l")

    def _hessian(self, x: np.ndarray, p: np.ndarray, lam_g: np.ndarray) -> np.ndarray:
        upper = np.triu(self._hess(x, p, 1.0, lam_g).full())
        return upper + np.triu(upper, 1).T

    def solve(self, x0: np.ndarray, lam_g0: np.ndarray, active: np.ndarray, p: np.ndarray,
              lbg: np.ndarray, ubg: np.ndarray) -> NewtonResult:
        """Newton from (x0, lam_g0) on the rows ``active`` (bool mask, strictly active).

        The Hessian of the Lagrangian (the costly evaluation: every constraint row's second
        derivatives) is kept between steps while a step on it shrinks the KKT residual by
        ``_CHORD_RATE`` (a chord step); otherwise it is evaluated anew. Either way a step
        only ends on the residual test ``_RESIDUAL_TOL``, so the converged point is the
        same KKT point as with exact Newton steps.
        """
        x = np.array(x0, dtype=float)
        lam = np.where(active, lam_g0, 0.0)
        idx = np.where(active)[0]
        upper = lam[idx] > 0.0
        target = np.where(upper, ubg[idx], lbg[idx])
        if not np.all(np.isfinite(target)):
            return NewtonResult(x, lam, 0, False, "active row without a finite bound")
        n, k = len(x), len(idx)
        rows = idx.tolist()
        H: np.ndarray | None = None
        previous = np.inf
        for step in range(1, 2 * _MAX_STEPS + 1):
            _, grad = self._grad_f(x, p)
            g_dm, jac = self._jac_g(x, p)
            g = g_dm.full().ravel()
            A = jac[rows, :].full() if k else np.zeros((0, n))
            r_dual = grad.full().ravel() + A.T @ lam[idx]
            r_prim = g[idx] - target
            residual = max(np.max(np.abs(r_dual)), np.max(np.abs(r_prim), initial=0.0))
            if residual < _RESIDUAL_TOL:
                return self._check(x, lam, g, idx, upper, lbg, ubg, step - 1)
            if not np.isfinite(residual):
                return NewtonResult(x, lam, step, False, "residual not finite", g)
            if H is None or residual > _CHORD_RATE * previous:
                if step > _MAX_STEPS:
                    break
                H = self._hessian(x, p, lam)
            previous = residual
            kkt = np.block([[H, A.T], [A, np.zeros((k, k))]])
            try:
                delta = np.linalg.solve(kkt, -np.concatenate([r_dual, r_prim]))
            except np.linalg.LinAlgError:
                return NewtonResult(x, lam, step, False, "singular KKT matrix")
            x = x + delta[:n]
            lam[idx] = lam[idx] + delta[n:]
        g = self._jac_g(x, p)[0].full().ravel()
        return self._check(x, lam, g, idx, upper, lbg, ubg, step, converged=False)

    @staticmethod
    def classify(g: np.ndarray, lam_g: np.ndarray, lbg: np.ndarray, ubg: np.ndarray
                 ) -> tuple[np.ndarray, np.ndarray]:
        """(strictly active mask, weakly active mask) of constraint values ``g`` with
        multipliers ``lam_g`` and bounds ``lbg``/``ubg`` (``AostpSolver.classify_rows`` on
        precomputed values: a row is strictly active when its multiplier exceeds its slack,
        both scaled by the bound)."""
        bound = np.where(lam_g >= 0.0, ubg, lbg)
        finite = np.isfinite(bound)
        span = np.maximum(1.0, np.abs(np.where(finite, bound, 0.0)))
        with np.errstate(invalid="ignore"):
            slack = np.where(finite, np.abs(g - np.where(finite, bound, 0.0)) / span, np.inf)
        lam = np.abs(lam_g) / span
        strict = finite & (lam > np.maximum(slack, 1e-12))
        weak = finite & ~strict & (slack < 1e-7) & (lam < 1e-7)
        return strict, weak

    @staticmethod
    def _check(x, lam, g, idx, upper, lbg, ubg, steps, converged: bool = True) -> NewtonResult:
        if not converged:
            return NewtonResult(x, lam, steps, False, "no convergence", g)
        if np.any(lam[idx][upper] <= 0.0) or np.any(lam[idx][~upper] >= 0.0):
            return NewtonResult(x, lam, steps, False, "a multiplier changed sign", g)
        span = np.maximum(1.0, np.maximum(np.abs(np.where(np.isfinite(ubg), ubg, 0.0)),
                                          np.abs(np.where(np.isfinite(lbg), lbg, 0.0))))
        violation = np.maximum(g - ubg, lbg - g) / span
        violation[idx] = 0.0
        if np.max(violation) > _FEAS_TOL:
            return NewtonResult(x, lam, steps, False, "a row outside the active set is violated",
                                g)
        return NewtonResult(x, lam, steps, True, "converged", g)
