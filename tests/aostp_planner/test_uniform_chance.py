"""The uniform chance constraint against the normal one, as the mathematics says.

Dissertation (6.12)/(6.13), (6.34)-(6.41), (6.18); ``AostpProblem``: tau = tau_0 + m tau_1 is
affine in the payload mass, so "every torque within its limit for every m in the chance
interval [m_lo, m_hi]" is exactly "within its limit at m_lo and at m_hi".

* uniform on [LO, HI] at alpha: the chance interval is the central share alpha of [LO, HI]
  (mean -+ alpha (HI - LO)/2); for alpha -> 1 all of [LO, HI]. Its solution keeps the
  limits at every mass inside, and where a torque row is active it is violated just outside.
* a normal with the SAME chance interval: the same constraint rows for every x; the
  objectives differ only by k_e (sigma_u^2 - sigma_n^2) integral sum tau_1^2/(rho V)^2 dt
  (linear in sigma^2), so at the optima f*_n <= f*_u <= f_u(x*_n).
* a normal with the SAME mean and sigma: the same objective function, but its chance interval
  (z sigma, z = 3) is wider than the uniform's (sqrt(3) alpha sigma), so its feasible set is
  inside the uniform's: the normal is more conservative, f*_u <= f*_n, and the normal's
  optimum verifies for the uniform.

The torque limits are scaled to 30 % so that a torque row is active (at the nominal limits
the section-8.1 motion is velocity-bound and no torque row binds).
"""

from __future__ import annotations

import numpy as np
import pytest

from aostp_planner.config import default_config
from aostp_planner.mass_model import (
    MassModel,
    chance_interval,
    equal_interval_normal,
    uniform_bounds,
    uniform_mass,
)
from aostp_planner.solve import AostpSolver, Solution

LO, HI = 6.5, 7.5
TAU_SHARE = 0.3
"""Share of the nominal torque limits used here, so that a torque row is active."""
OPT_TOL = 1e-7
"""Relative slack on comparisons of optimal objectives (IPOPT tol 1e-9 on a scaled NLP)."""


@pytest.fixture(scope="module")
def tight() -> AostpSolver:
    base = default_config()
    return AostpSolver(base.with_limits(tau_max=tuple(TAU_SHARE * t
                                                      for t in base.limits.tau_max)))


@pytest.fixture(scope="module")
def alpha(tight: AostpSolver) -> float:
    return tight.config.problem.alpha_tau


@pytest.fixture(scope="module")
def solved(tight: AostpSolver, alpha: float) -> dict[str, Solution]:
    uniform = uniform_mass(LO, HI, alpha)
    masses = {
        "uniform": uniform,
        "uniform_all": uniform_mass(LO, HI, 1.0 - 1e-9),
        "normal_equal_interval": equal_interval_normal(uniform),
        "normal_same_sigma": MassModel(uniform.mean, uniform.sigma, "normal", alpha),
    }
    out = {name: tight.solve(tight.stage0_input(m)) for name, m in masses.items()}
    assert all(s.verified for s in out.values()), {k: s.status for k, s in out.items()}
    return out


def test_uniform_model_and_its_interval() -> None:
    m = uniform_mass(LO, HI, 0.9973)
    assert m.mean == pytest.approx(7.0) and m.sigma == pytest.approx(1.0 / np.sqrt(12.0))
    assert uniform_bounds(m) == pytest.approx((LO, HI))
    # the central share alpha of [LO, HI]; alpha -> 1: all of it
    assert m.interval == pytest.approx((7.0 - 0.9973 * 0.5, 7.0 + 0.9973 * 0.5))
    assert uniform_mass(LO, HI, 1.0).interval == pytest.approx((LO, HI))
    assert uniform_mass(7.0, 7.0, 0.9973).interval == (7.0, 7.0)
    with pytest.raises(ValueError, match="lo <= hi"):
        uniform_mass(HI, LO, 0.9973)
    with pytest.raises(ValueError, match="finite"):
        uniform_mass(float("nan"), HI, 0.9973)


def test_equal_interval_normal_has_the_same_chance_interval() -> None:
    for alpha in (0.5, 0.9, 0.9973):
        u = uniform_mass(2.0, 5.0, alpha)
        n = equal_interval_normal(u)
        assert n.distribution == "normal" and n.mean == u.mean and n.alpha == alpha
        assert n.interval == pytest.approx(u.interval, abs=1e-12)
    # at alpha = 0.9973 (z = 3): sigma_n = sqrt(3) alpha / 3 sigma_u = 0.576 sigma_u
    u = uniform_mass(LO, HI, 0.9973)
    assert equal_interval_normal(u).sigma / u.sigma == pytest.approx(0.5758, abs=1e-4)
    normal = MassModel(7.0, 0.2, "normal", 0.9973)
    assert equal_interval_normal(normal) is normal


def test_same_mean_and_sigma_the_normal_interval_is_wider() -> None:
    for alpha in (0.9, 0.9973):
        lo_u, hi_u = chance_interval(7.0, 0.3, "uniform", alpha)
        lo_n, hi_n = chance_interval(7.0, 0.3, "normal", alpha)
        assert lo_n < lo_u and hi_u < hi_n


def _violation(sol: Solution, m: float) -> float:
    return sol.trajectory.verify((m, m)).max_violation


def test_uniform_solution_keeps_the_limits_on_its_interval(solved) -> None:
    """alpha -> 1: every mass in [LO, HI]; the default alpha: its central share alpha. Just
    outside, on the side of an active torque row, the limit is exceeded."""
    for name in ("uniform_all", "uniform"):
        sol = solved[name]
        lo, hi = sol.input.mass.interval
        for m in np.linspace(lo, hi, 41):
            assert _violation(sol, float(m)) <= 1e-6, (name, m)
    sol = solved["uniform_all"]
    kinds = {kind for kind, _, _, _ in sol.active}
    assert kinds & {"tau_lo", "tau_hi"}, "no torque row active: the test cannot fail"
    if "tau_lo" in kinds:
        assert _violation(sol, LO - 0.01) > 1e-5
    if "tau_hi" in kinds:
        assert _violation(sol, HI + 0.01) > 1e-5


def test_equal_interval_same_constraints_objective_differs_by_the_variance(
        tight: AostpSolver, solved) -> None:
    u_sol, n_sol = solved["uniform"], solved["normal_equal_interval"]
    u_inp, n_inp = u_sol.input, n_sol.input
    k = (tight.config.problem.k_t, tight.config.problem.k_e)
    p_u, p_n = u_inp.parameter_vector(*k), n_inp.parameter_vector(*k)
    for x in (u_sol.x, n_sol.x):
        g_u = np.asarray(tight.constraint_function(x, p_u)).ravel()
        g_n = np.asarray(tight.constraint_function(x, p_n)).ravel()
        assert np.allclose(g_u, g_n, rtol=1e-12, atol=1e-9)
    # the energy is linear in sigma^2 at a fixed x: E(sigma) = E(0) + sigma^2 J
    x = u_sol.x
    e0 = tight.evaluate(u_inp.__class__(u_inp.start, u_inp.theta_f,
                                        MassModel(7.0, 0.0, "normal", u_inp.mass.alpha)), x)[2]
    e_u, e_n = tight.evaluate(u_inp, x)[2], tight.evaluate(n_inp, x)[2]
    j = (e_u - e0) / u_inp.mass.sigma ** 2
    assert j > 0.0
    assert e_n - e0 == pytest.approx(n_inp.mass.sigma ** 2 * j, rel=1e-9)
    # the same feasible set, f_u >= f_n everywhere: f*_n <= f*_u <= f_u(x*_n)
    f_u_at_n = tight.evaluate(u_inp, n_sol.x)[0]
    assert n_sol.objective <= u_sol.objective * (1 + OPT_TOL)
    assert u_sol.objective <= f_u_at_n * (1 + OPT_TOL)
    gap = k[1] * (u_inp.mass.sigma ** 2 - n_inp.mass.sigma ** 2) * j
    assert u_sol.objective - n_sol.objective == pytest.approx(gap, rel=0.05)


def test_same_mean_and_sigma_the_normal_is_more_conservative(solved) -> None:
    u_sol, n_sol = solved["uniform"], solved["normal_same_sigma"]
    assert n_sol.trajectory.verify(u_sol.input.mass.interval).ok   # feasible for the uniform
    assert u_sol.objective < n_sol.objective * (1 - OPT_TOL)       # strictly: a torque binds
    lo_n, _ = n_sol.input.mass.interval
    assert _violation(u_sol, lo_n) > 1e-5   # the uniform's optimum does not keep the normal's
