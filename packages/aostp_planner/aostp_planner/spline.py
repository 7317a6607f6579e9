"""Clamped B-spline basis on [0, 1] with equal subintervals (dissertation section 7.1).

With L = 4 subintervals and order M = 5 (degree 4) there are K = L + M - 1 = 8 basis
functions B_1..B_8 on the knot vector (0,0,0,0,0, 0.25, 0.5, 0.75, 1,1,1,1,1). The path
theta_e,i(s) and the velocity profile beta(s) are each sum_k gamma_k B_k(s), (7.1).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property, lru_cache

import numpy as np


@dataclass(frozen=True)
class BSplineBasis:
    """Clamped B-spline basis of a given order on ``intervals`` equal subintervals of [0, 1]."""

    intervals: int = 4
    order: int = 5

    @property
    def degree(self) -> int:
        return self.order - 1

    @property
    def size(self) -> int:
        """K, the number of basis functions (= coefficients per spline function)."""
        return self.intervals + self.order - 1

    @cached_property
    def knots(self) -> np.ndarray:
        inner = np.linspace(0.0, 1.0, self.intervals + 1)
        return np.concatenate(
            [np.zeros(self.degree), inner, np.ones(self.degree)]
        )

    def _interval_index(self, s: np.ndarray) -> np.ndarray:
        """Index mu with knots[mu] <= s < knots[mu+1]; s = 1 belongs to the last interval."""
        t = self.knots
        mu = np.searchsorted(t, s, side="right") - 1
        return np.clip(mu, self.degree, len(t) - self.order - 1)

    @cached_property
    def _power_table(self) -> np.ndarray:
        """Per subinterval, the polynomial coefficients of every basis function in the local
        coordinate u = (s - left edge) / h: shape (L, K, M), lowest power first."""
        h = 1.0 / self.intervals
        nodes = np.linspace(0.0, 1.0, self.order)
        vander = np.vander(nodes, self.order, increasing=True)
        table = np.zeros((self.intervals, self.size, self.order))
        for j in range(self.intervals):
            values = self.evaluate_recursive(j * h + h * nodes)  # (M, K), exact at the nodes
            table[j] = np.linalg.solve(vander, values).T
        return table

    def evaluate(self, s: np.ndarray | float, derivative: int = 0) -> np.ndarray:
        """B_k^(derivative)(s) for all k: array of shape (len(s), K). s is clipped to [0, 1].

        Vectorised: each basis function is a polynomial of degree M-1 on each subinterval
        (coefficients from :meth:`evaluate_recursive`, exact to rounding).
        """
        if derivative < 0 or derivative > self.degree:
            raise ValueError(f"derivative must lie in [0, {self.degree}], got {derivative}")
        s = np.clip(np.atleast_1d(np.asarray(s, dtype=float)), 0.0, 1.0)
        L = self.intervals
        j = np.minimum((s * L).astype(int), L - 1)
        u = s * L - j
        powers = np.arange(self.order)
        table = self._power_table
        if derivative:
            falling = np.ones(self.order)
            for k in range(derivative):
                falling = falling * (powers - k)
            shifted = np.clip(powers - derivative, 0, None)
            basis_u = falling * u[:, None] ** shifted * (powers >= derivative)
            scale = float(L) ** derivative
        else:
            basis_u = u[:, None] ** powers
            scale = 1.0
        out = np.empty((len(s), self.size))
        for interval in range(L):
            mask = j == interval
            out[mask] = basis_u[mask] @ table[interval].T
        if scale != 1.0:
            out *= scale
        # the clamped ends exactly (beta(1) = 0 must stay 0, not a rounding residue)
        for end in (0.0, 1.0):
            at = s == end
            if at.any():
                out[at] = self._end_values(end, derivative)
        return out

    def _end_values(self, end: float, derivative: int) -> np.ndarray:
        key = (end, derivative)
        cache = self.__dict__.setdefault("_end_cache", {})
        if key not in cache:
            cache[key] = self.evaluate_recursive(end, derivative)[0]
        return cache[key]

    def evaluate_recursive(self, s: np.ndarray | float, derivative: int = 0) -> np.ndarray:
        """The same by the Cox-de Boor recursion (the reference for :meth:`evaluate`)."""
        if derivative < 0 or derivative > self.degree:
            raise ValueError(f"derivative must lie in [0, {self.degree}], got {derivative}")
        s = np.clip(np.atleast_1d(np.asarray(s, dtype=float)), 0.0, 1.0)
        t = self.knots
        p = self.degree
        mu = self._interval_index(s)
        n = len(s)
        # Degree-0 basis: one nonzero per point; then Cox-de Boor up to degree p - derivative.
        values = np.zeros((n, len(t) - 1))
        values[np.arange(n), mu] = 1.0
        top = p - derivative
        for d in range(1, top + 1):
            new = np.zeros((n, len(t) - 1 - d))
            for i in range(len(t) - 1 - d):
                left_den = t[i + d] - t[i]
                right_den = t[i + d + 1] - t[i + 1]
                term = np.zeros(n)
                if left_den > 0.0:
                    term += (s - t[i]) / left_den * values[:, i]
                if right_den > 0.0:
                    term += (t[i + d + 1] - s) / right_den * values[:, i + 1]
                new[:, i] = term
            values = new
        # Raise the degree by differentiation: B'_{i,d} = d/(t_{i+d}-t_i) B_{i,d-1} - ...
        for d in range(top + 1, p + 1):
            new = np.zeros((n, len(t) - 1 - d))
            for i in range(len(t) - 1 - d):
                left_den = t[i + d] - t[i]
                right_den = t[i + d + 1] - t[i + 1]
                term = np.zeros(n)
                if left_den > 0.0:
                    term += d / left_den * values[:, i]
                if right_den > 0.0:
                    term -= d / right_den * values[:, i + 1]
                new[:, i] = term
            values = new
        return values

    def matrices(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(B, B', B'') at the points s, each of shape (len(s), K)."""
        return self.evaluate(s, 0), self.evaluate(s, 1), self.evaluate(s, 2)


@lru_cache(maxsize=64)
def _leggauss(n: int) -> tuple[np.ndarray, np.ndarray]:
    """NumPy's n-point rule on [-1, 1], computed once per n (read-only arrays)."""
    x, w = np.polynomial.legendre.leggauss(n)
    x.flags.writeable = False
    w.flags.writeable = False
    return x, w


def gauss_legendre(n: int, a: float, b: float) -> tuple[np.ndarray, np.ndarray]:
    """n-point Gauss-Legendre nodes and weights on [a, b]."""
    x, w = _leggauss(n)
    half = 0.5 * (b - a)
    return a + half * (x + 1.0), half * w


@dataclass(frozen=True)
class TimeQuadrature:
    """Quadrature for integrals of f(s) / sqrt(beta(s)) over [0, 1] with beta(1) = 0.

    beta vanishes linearly at s = 1 (gamma_8beta = 0, B'_7(1) != 0), so the integrand has an
    integrable (1 - s)^(-1/2) singularity there. On the last subinterval [1 - h, 1] the
    substitution s = 1 - w^2 (ds = -2w dw) turns it into a smooth integrand in w on
    [0, sqrt(h)], because beta(1 - w^2) = w^2 q(w^2) with q smooth and positive:
    integral f / sqrt(beta) ds = integral f(1 - w^2) 2 / sqrt(beta(1 - w^2) / w^2) dw.
    Gauss-Legendre with ``points`` nodes is used on every subinterval; no end is dropped.
    The integral equals ``sum(weights * f(nodes) / sqrt(beta(nodes) / jac2))``, where
    ``jac2`` is w^2 on the last subinterval (its weights carry the 2 of ds = 2w dw) and 1
    elsewhere.
    """

    intervals: int = 4
    points: int = 16

    @cached_property
    def _rule(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        edges = np.linspace(0.0, 1.0, self.intervals + 1)
        nodes, weights, jac2 = [], [], []
        for a, b in zip(edges[:-2], edges[1:-1], strict=True):
            x, w = gauss_legendre(self.points, a, b)
            nodes.append(x)
            weights.append(w)
            jac2.append(np.ones_like(x))
        h = edges[-1] - edges[-2]
        wv, ww = gauss_legendre(self.points, 0.0, np.sqrt(h))
        nodes.append(1.0 - wv**2)
        weights.append(2.0 * ww)
        jac2.append(wv**2)
        return np.concatenate(nodes), np.concatenate(weights), np.concatenate(jac2)

    @property
    def nodes(self) -> np.ndarray:
        return self._rule[0]

    @property
    def weights(self) -> np.ndarray:
        return self._rule[1]

    @property
    def jac2(self) -> np.ndarray:
        return self._rule[2]

    def integrate(self, f: np.ndarray, beta: np.ndarray) -> float:
        """sum_q weights_q f_q / sqrt(beta_q / jac2_q) for values at ``nodes``."""
        return float(np.sum(self.weights * f / np.sqrt(beta / self.jac2)))
