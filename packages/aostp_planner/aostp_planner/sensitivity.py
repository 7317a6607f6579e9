"""Parametric sensitivities d x*/d p_E of an optimal solution from its KKT system (8.29)-(8.36).

At a regular optimum with strictly active rows g_A (multipliers chi_A != 0),

    [ L_xx   g_A,x^T ] [ dx/dp      ]     [ L_xp  ]
    [ g_A,x  0       ] [ dchi_A/dp  ] = - [ g_A,p ]                      (8.36)

with L = f + chi^T g. Box constraints of x that are active enter as unit rows. Weakly active
rows (on their bound with a zero multiplier) make the derivative one-sided; they are counted
and reported, not hidden.

The derivative with respect to the named input components follows by the chain rule
through the parameter vector: the chance-interval ends depend on mean and sigma
(m_lo = mean - z sigma, m_hi = mean + z sigma).
"""

from __future__ import annotations

from dataclasses import dataclass
from statistics import NormalDist

import numpy as np

from aostp_planner.problem import P_INDEX, PARAMETERS
from aostp_planner.solve import AostpSolver, Solution

#: Input components a database may vary, and how each moves the parameter vector.
COMPONENTS: tuple[str, ...] = (
    "mass", "mass_mean", "mass_sigma",
    "theta_f1", "theta_f2", "theta_f3",
    "theta_j1", "theta_j2", "theta_j3",
    "thetadot_j1", "thetadot_j2", "thetadot_j3",
    "beta_j",
)


@dataclass(frozen=True)
class Sensitivity:
    """d x*/d component for each requested component (arrays of shape (21,))."""

    derivatives: dict[str, np.ndarray]
    active_rows: int
    weakly_active_rows: int
    condition: float

    def matrix(self, components: tuple[str, ...]) -> np.ndarray:
        """(21, len(components)) Jacobian in the given order."""
        return np.column_stack([self.derivatives[c] for c in components])


def _half_width_factor(solution: Solution) -> float:
    """z with m_hi - mean = z sigma for the solution's distribution."""
    m = solution.input.mass
    if m.distribution == "normal":
        return NormalDist().inv_cdf(0.5 * (1.0 + m.alpha))
    return float(np.sqrt(3.0) * m.alpha)


def parameter_direction(solution: Solution, component: str) -> np.ndarray:
    """d p / d component (length of the parameter vector)."""
    d = np.zeros(len(PARAMETERS))
    if component in ("mass", "mass_mean"):
        for name in ("mass_mean", "mass_lo", "mass_hi"):
            d[P_INDEX[name]] = 1.0
    elif component == "mass_sigma":
        z = _half_width_factor(solution)
        d[P_INDEX["mass_sigma"]] = 1.0
        d[P_INDEX["mass_lo"]] = -z
        d[P_INDEX["mass_hi"]] = z
    elif component in P_INDEX:
        d[P_INDEX[component]] = 1.0
    else:
        raise ValueError(f"unknown input component {component!r}; known: {COMPONENTS}")
    return d


def sensitivities(
    solver: AostpSolver,
    solution: Solution,
    components: tuple[str, ...] = ("mass",),
    active_tol: float = 1e-7,
) -> Sensitivity:
    """d x*/d component by (8.36) at a converged solution."""
    p = solution.input.parameter_vector(solver.config.problem.k_t, solver.config.problem.k_e)
    out = solver._sens(solution.x, p, solution.lam_g)
    L_xx, L_xp, g_x, g_p = (np.asarray(o.full() if hasattr(o, "full") else o) for o in out)
    strict, weak_rows = solver.classify_rows(solution.x, p, solution.lam_g, solution.margins)
    active = strict
    weak = int(weak_rows.sum())
    scale = max(1.0, float(np.max(np.abs(solution.lam_g))))

    box = np.abs(solution.lam_x) > active_tol * scale
    A = np.vstack([g_x[active], np.eye(len(solution.x))[box]])
    A_p = np.vstack([g_p[active], np.zeros((int(box.sum()), len(p)))])
    n, k = L_xx.shape[0], A.shape[0]
    kkt = np.block([[L_xx, A.T], [A, np.zeros((k, k))]])
    rhs = -np.vstack([L_xp, A_p])
    try:
        cond = float(np.linalg.cond(kkt))
        sol = np.linalg.solve(kkt, rhs)
    except np.linalg.LinAlgError:
        cond = float("inf")
        sol = np.linalg.lstsq(kkt, rhs, rcond=None)[0]
    dx_dp = sol[:n]
    derivs = {c: dx_dp @ parameter_direction(solution, c) for c in components}
    return Sensitivity(derivs, int(active.sum() + box.sum()), weak, cond)
