"""A small primal-dual interior-point method on the condensed (n x n) Newton system.

The AOSTP NLP has 21 variables and about 2600 inequality rows l <= g(x) <= u. IPOPT solves
an augmented system of 2617 rows per iteration; here the rows with finite bounds become
h(x) = (u - g, g - l, box rows) > 0 and the barrier problem

    min  f(x) - mu sum_i log h_i(x)

is solved by primal-dual Newton steps (Wachter & Biegler 2006, section 2, without slacks: the
iterates stay strictly feasible). Eliminating the multipliers z leaves the 21 x 21 system

    (W + A^T Sigma A) dx = -grad f + A^T (mu / h),   Sigma = diag(z / h),   A = dh/dx,
    dz = mu / h - z - Sigma A dx,

with W the Hessian of the Lagrangian f - z^T h (``nlp_hess_l`` of the compiled library). The
matrix is regularised (W + delta I) until its Cholesky factorisation exists, so dx is a
descent direction of the barrier function, and an Armijo backtracking line search on it
keeps h > 0. The barrier parameter follows IPOPT's monotone rule (mu <- max(mu_min,
min(kappa mu, mu^theta)) once the barrier problem is solved to kappa_eps mu); the objective
and rows are scaled by IPOPT's gradient-based rule at the start point. The path differs from
IPOPT's (no slacks, no filter), so on a problem with several local optima it may end in
another one than IPOPT from the same start.

Edge cases: an infeasible start point (some h_i <= 0), a line search that cannot decrease the
barrier function, or no convergence in ``max_iter`` iterations return success=False with a
reason; the caller then runs IPOPT.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import casadi as ca
import numpy as np

#: IPOPT's defaults (Wachter & Biegler 2006): barrier decrease, fraction to the boundary,
#: Armijo constant, multiplier safeguard and the scaling of the optimality error.
_KAPPA_MU, _THETA_MU, _KAPPA_EPS = 0.2, 1.5, 10.0
_TAU_MIN, _ARMIJO, _KAPPA_SIGMA, _S_MAX = 0.99, 1e-8, 1e10, 100.0
_SCALE_GRAD = 100.0
_MAX_BACKTRACK = 40
_DELTA_FIRST, _DELTA_MIN, _DELTA_MAX = 1e-4, 1e-20, 1e20
_CHUNK = 256  # rows per block of A^T Sigma A (keeps BLAS single-threaded on small blocks)


@dataclass
class IpmResult:
    """Outcome of :meth:`CondensedIpm.solve`: IPOPT's sign convention for the multipliers
    (lam_g > 0 at an active upper bound, < 0 at an active lower bound)."""

    x: np.ndarray
    lam_g: np.ndarray
    lam_x: np.ndarray
    f: float
    iterations: int
    success: bool
    reason: str


class CondensedIpm:
    """Primal-dual barrier method with the compiled NLP functions of an IPOPT solver."""

    def __init__(self, nlp_solver: ca.Function, tol: float, compl_inf_tol: float,
                 mu_init: float, max_iter: int, max_wall_s: float = math.inf) -> None:
        self._f = nlp_solver.get_function("nlp_f")
        self._g = nlp_solver.get_function("nlp_g")
        self._grad_f = nlp_solver.get_function("nlp_grad_f")
        self._jac_g = nlp_solver.get_function("nlp_jac_g")
        self._hess = nlp_solver.get_function("nlp_hess_l")
        self.tol, self.compl_inf_tol = tol, compl_inf_tol
        self.mu_init, self.max_iter, self.max_wall_s = mu_init, max_iter, max_wall_s
        self._pattern: tuple[np.ndarray, np.ndarray, tuple[int, int]] | None = None

    # -- compiled functions as dense numpy --------------------------------------------------
    def _jacobian(self, x: np.ndarray, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        g, jac = self._jac_g(x, p)
        if self._pattern is None:
            rows, cols = jac.sparsity().get_triplet()
            self._pattern = (np.asarray(rows), np.asarray(cols), jac.shape)
        rows, cols, shape = self._pattern
        dense = np.zeros(shape)
        dense[rows, cols] = np.asarray(jac.nonzeros())
        return np.asarray(g).ravel(), dense

    def _hessian(self, x: np.ndarray, p: np.ndarray, obj: float, lam: np.ndarray) -> np.ndarray:
        upper = np.triu(self._hess(x, p, obj, lam).full())
        return upper + np.triu(upper, 1).T

    @staticmethod
    def _normal(A: np.ndarray, sigma: np.ndarray) -> np.ndarray:
        """A^T diag(sigma) A, block by block."""
        out = np.zeros((A.shape[1], A.shape[1]))
        for i in range(0, A.shape[0], _CHUNK):
            block = A[i:i + _CHUNK]
            out += block.T @ (block * sigma[i:i + _CHUNK, None])
        return out

    # -- the method -------------------------------------------------------------------------
    def solve(self, x0: np.ndarray, p: np.ndarray, lbg: np.ndarray, ubg: np.ndarray,
              lbx: np.ndarray, ubx: np.ndarray) -> IpmResult:
        """Solve min f s.t. lbg <= g <= ubg, lbx <= x <= ubx from the strictly feasible x0.

        Stops (success=False) after ``max_iter`` iterations or ``max_wall_s`` seconds.
        """
        started = time.perf_counter()
        x = np.array(x0, dtype=float)
        n = len(x)
        iu, il = np.where(np.isfinite(ubg))[0], np.where(np.isfinite(lbg))[0]
        xu, xl = np.where(np.isfinite(ubx))[0], np.where(np.isfinite(lbx))[0]
        eye = np.eye(n)

        def rows(g: np.ndarray, xv: np.ndarray) -> np.ndarray:
            return np.concatenate([ubg[iu] - g[iu], g[il] - lbg[il], ubx[xu] - xv[xu],
                                   xv[xl] - lbx[xl]])

        def row_jac(J: np.ndarray) -> np.ndarray:
            return np.vstack([-J[iu], J[il], -eye[xu], eye[xl]])

        f, grad = (np.asarray(v).ravel() for v in self._grad_f(x, p))
        f = float(f[0])
        g, J = self._jacobian(x, p)
        A = row_jac(J)
        h = rows(g, x)
        if not np.all(h > 0.0):
            return self._fail(x, lbg, n, 0, "start point not strictly feasible")
        # IPOPT's gradient-based scaling at the start point
        obj_scale = min(1.0, _SCALE_GRAD / max(np.max(np.abs(grad)), 1e-300))
        row_scale = np.minimum(1.0, _SCALE_GRAD / np.maximum(np.max(np.abs(A), axis=1), 1e-300))
        mu = self.mu_init
        mu_min = min(self.tol, self.compl_inf_tol) / (_KAPPA_EPS + 1.0)
        z = np.ones(len(h))  # IPOPT's bound_mult_init_val
        delta_last = 0.0
        m = len(h)
        for it in range(self.max_iter + 1):
            hs, As, gs = row_scale * h, row_scale[:, None] * A, obj_scale * grad
            r_dual = gs - As.T @ z
            s_d = max(_S_MAX, np.sum(np.abs(z)) / max(m, 1)) / _S_MAX
            compl = hs * z
            err0 = max(np.max(np.abs(r_dual)) / s_d, np.max(compl) / s_d)
            if err0 <= self.tol and np.max(compl / row_scale) <= self.compl_inf_tol * 10.0:
                return self._result(x, z, row_scale, obj_scale, iu, il, xu, xl, lbg, n, f, it)
            if it == self.max_iter:
                break
            if time.perf_counter() - started > self.max_wall_s:
                return self._fail(x, lbg, n, it, "wall time exceeded")
            while mu > mu_min and max(np.max(np.abs(r_dual)) / s_d,
                                      np.max(np.abs(compl - mu)) / s_d) <= _KAPPA_EPS * mu:
                mu = max(mu_min, min(_KAPPA_MU * mu, mu**_THETA_MU))
            tau = max(_TAU_MIN, 1.0 - mu)
            lam = self._multipliers(z, row_scale, iu, il, len(lbg))
            W = self._hessian(x, p, obj_scale, lam)
            sigma = z / hs
            M = W + self._normal(As, sigma)
            rhs = -gs + As.T @ (mu / hs)
            dx, delta_last = self._regularised_solve(M, rhs, delta_last)
            if dx is None:
                return self._fail(x, lbg, n, it, "no positive definite regularisation")
            Adx = As @ dx
            dz = mu / hs - z - sigma * Adx
            # fraction to the boundary: linearised rows for the first trial, exact rows after
            shrink = Adx < 0.0
            alpha = min(1.0, float(np.min(-tau * hs[shrink] / Adx[shrink], initial=1.0)))
            neg = dz < 0.0
            alpha_z = min(1.0, float(np.min(-tau * z[neg] / dz[neg], initial=1.0)))
            phi = obj_scale * f - mu * np.sum(np.log(hs))
            slope = float(gs @ dx - mu * np.sum(Adx / hs))
            accepted = False
            for _ in range(_MAX_BACKTRACK):
                x_t = x + alpha * dx
                g_t = np.asarray(self._g(x_t, p)).ravel()
                h_t = rows(g_t, x_t)
                if np.all(h_t >= (1.0 - tau) * h):
                    f_t = float(self._f(x_t, p))
                    phi_t = obj_scale * f_t - mu * np.sum(np.log(row_scale * h_t))
                    if phi_t <= phi + _ARMIJO * alpha * slope or abs(alpha * slope) < 1e-15 * (
                            1.0 + abs(phi)):
                        accepted = True
                        break
                alpha *= 0.5
            if not accepted:
                return self._fail(x, lbg, n, it, "line search failed")
            x = x_t
            z = z + alpha_z * dz
            f, grad = (np.asarray(v).ravel() for v in self._grad_f(x, p))
            g, J = self._jacobian(x, p)
            A = row_jac(J)
            h = rows(g, x)
            hs = row_scale * h
            z = np.clip(z, mu / (_KAPPA_SIGMA * hs), _KAPPA_SIGMA * mu / hs)
            f = float(f[0])
        return self._fail(x, lbg, n, self.max_iter, "maximum iterations")

    @staticmethod
    def _regularised_solve(M: np.ndarray, rhs: np.ndarray, delta_last: float):
        """Cholesky of M + delta I with IPOPT's inertia-correction schedule for delta."""
        delta = 0.0
        for _ in range(60):
            try:
                L = np.linalg.cholesky(M + delta * np.eye(len(M)))
            except np.linalg.LinAlgError:
                if delta == 0.0:
                    delta = _DELTA_FIRST if delta_last == 0.0 else max(_DELTA_MIN,
                                                                         delta_last / 3.0)
                else:
                    delta *= 8.0 if delta_last == 0.0 else 3.0
                if delta > _DELTA_MAX:
                    return None, delta_last
                continue
            y = np.linalg.solve(L, rhs)
            return np.linalg.solve(L.T, y), delta
        return None, delta_last

    @staticmethod
    def _multipliers(z, row_scale, iu, il, n_rows) -> np.ndarray:
        """Lagrange multipliers of g in the scaled problem (argument of nlp_hess_l)."""
        lam = np.zeros(n_rows)
        w = z * row_scale
        nu, nl = len(iu), len(il)
        lam[iu] += w[:nu]
        lam[il] -= w[nu:nu + nl]
        return lam

    def _result(self, x, z, row_scale, obj_scale, iu, il, xu, xl, lbg, n, f, it) -> IpmResult:
        w = z * row_scale / obj_scale
        nu, nl, nxu = len(iu), len(il), len(xu)
        lam_g = np.zeros(len(lbg))
        lam_g[iu] += w[:nu]
        lam_g[il] -= w[nu:nu + nl]
        lam_x = np.zeros(n)
        lam_x[xu] += w[nu + nl:nu + nl + nxu]
        lam_x[xl] -= w[nu + nl + nxu:]
        return IpmResult(x, lam_g, lam_x, float(np.ravel(f)[0]), it, True, "converged")

    @staticmethod
    def _fail(x, lbg, n, it, reason) -> IpmResult:
        return IpmResult(x, np.zeros(len(lbg)), np.zeros(n), float("nan"), it, False, reason)
