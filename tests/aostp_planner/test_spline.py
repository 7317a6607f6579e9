"""B-spline basis (section 7.1) and the singular-end quadrature."""

from __future__ import annotations

import numpy as np
import pytest

from aostp_planner.spline import BSplineBasis, TimeQuadrature


@pytest.fixture()
def basis() -> BSplineBasis:
    return BSplineBasis(4, 5)


def test_partition_of_unity_and_nonnegativity(basis: BSplineBasis) -> None:
    s = np.linspace(0.0, 1.0, 1001)
    B = basis.evaluate(s)
    assert B.shape == (1001, 8)
    np.testing.assert_allclose(B.sum(axis=1), 1.0, atol=1e-14)
    assert B.min() >= -1e-15
    np.testing.assert_allclose(basis.evaluate(s, 1).sum(axis=1), 0.0, atol=1e-12)


def test_end_values_and_derivatives_of_section_7_1(basis: BSplineBasis) -> None:
    B0, B1, B2 = basis.matrices(np.array([0.0, 1.0]))
    np.testing.assert_allclose(B0[0], [1, 0, 0, 0, 0, 0, 0, 0], atol=1e-14)
    np.testing.assert_allclose(B0[1], [0, 0, 0, 0, 0, 0, 0, 1], atol=1e-14)
    np.testing.assert_allclose(B1[0], [-16, 16, 0, 0, 0, 0, 0, 0], atol=1e-12)
    # The source prints B'_7(1) = 16, B'_8(1) = -16; the exact values have the other sign.
    np.testing.assert_allclose(B1[1], [0, 0, 0, 0, 0, 0, -16, 16], atol=1e-12)
    np.testing.assert_allclose(B2[0], [192, -288, 96, 0, 0, 0, 0, 0], atol=1e-10)
    np.testing.assert_allclose(B2[1], [0, 0, 0, 0, 0, 96, -288, 192], atol=1e-10)


@pytest.mark.parametrize("derivative", [1, 2, 3])
def test_derivatives_match_finite_differences(basis: BSplineBasis, derivative: int) -> None:
    s = np.linspace(0.03, 0.97, 37)
    h = 1e-6
    fd = (basis.evaluate(s + h, derivative - 1) - basis.evaluate(s - h, derivative - 1)) / (2 * h)
    np.testing.assert_allclose(basis.evaluate(s, derivative), fd, atol=2e-5 * 10**derivative)


def test_polynomials_up_to_degree_4_are_reproduced(basis: BSplineBasis) -> None:
    """A quartic in s has exact B-spline coefficients: fit at 8 points, check elsewhere."""
    fit = np.linspace(0.0, 1.0, 8)
    coeffs = np.linalg.solve(basis.evaluate(fit), 1 - 2 * fit + 3 * fit**4)
    s = np.linspace(0.0, 1.0, 50)
    np.testing.assert_allclose(basis.evaluate(s) @ coeffs, 1 - 2 * s + 3 * s**4, atol=1e-12)


def test_quadrature_is_exact_for_the_integrable_end_singularity() -> None:
    quad = TimeQuadrature(4, 16)
    s = quad.nodes
    assert np.all((s > 0.0) & (s < 1.0))
    # int_0^1 ds / sqrt(1 - s) = 2 and int_0^1 s^2 / sqrt(1 - s) ds = 16/15.
    assert quad.integrate(np.ones_like(s), 1.0 - s) == pytest.approx(2.0, rel=1e-13)
    assert quad.integrate(s**2, 1.0 - s) == pytest.approx(16.0 / 15.0, rel=1e-13)
    # A beta with a linear zero at 1 times a positive factor, against a fine reference.
    beta = (1.0 - s) * (0.2 + s**2)
    fine = TimeQuadrature(4, 64)
    sf = fine.nodes
    ref = fine.integrate(np.ones_like(sf), (1.0 - sf) * (0.2 + sf**2))
    assert quad.integrate(np.ones_like(s), beta) == pytest.approx(ref, rel=1e-10)


def test_naive_midpoint_rule_underestimates_the_time_integral() -> None:
    """Why the singular end matters: dropping it loses a visible part of the time."""
    s = (np.arange(200) + 0.5) / 200
    naive = np.sum(1.0 / np.sqrt(1.0 - s)) / 200
    assert 2.0 - naive > 0.03
