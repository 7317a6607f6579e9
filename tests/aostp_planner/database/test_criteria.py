"""Criteria (8.7), (8.27)/(8.28) and the active-set change on synthetic lines."""

from __future__ import annotations

import numpy as np

from aostp_planner.database.criteria import (
    active_set_change,
    first_order_flags,
    singular_coefficients,
    singular_intervals,
)


def test_smooth_line_has_no_singularity() -> None:
    p = np.linspace(1.0, 2.0, 101)
    x = np.column_stack([np.sin(p), 2.0 + p**2, np.exp(p)])
    assert not singular_intervals(x, p).any()


def test_jump_is_found_in_exactly_its_interval() -> None:
    p = np.linspace(0.0, 1.0, 51)
    x = np.column_stack([1.0 + 0.1 * p, np.where(p < 0.41, 1.0, 1.2)])
    sing = singular_intervals(x, p)
    assert np.flatnonzero(sing).tolist() == [20]   # between p = 0.40 and 0.42
    assert singular_coefficients(x, p)[20].tolist() == [False, True]


def test_absolute_slope_bound_of_ten() -> None:
    p = np.array([0.0, 0.01])
    steep = np.array([[100.0], [100.11]])   # slope 11 > 10 although only 0.11 % relative
    gentle = np.array([[100.0], [100.09]])
    assert singular_intervals(steep, p).all()
    assert not singular_intervals(gentle, p).any()


def test_decision_criterion_picks_the_better_order() -> None:
    """Against the true value at the other node, the flagged order is never worse."""
    p = np.linspace(0.0, 1.0, 21)
    rng = np.random.default_rng(1)
    a, b, c = rng.normal(size=(3, 6))
    x = a + b * p[:, None] + c * p[:, None] ** 2 + 0.3 * np.sin(7 * p[:, None] * a)
    d = b + 2 * c * p[:, None] + 2.1 * a * np.cos(7 * p[:, None] * a)
    left, right = first_order_flags(x, d, p)
    dp = np.diff(p)[:, None]
    e0 = np.abs(x[1:] - x[:-1])
    e1_left = np.abs(x[1:] - (x[:-1] + d[:-1] * dp))
    e1_right = np.abs(x[:-1] - (x[1:] - d[1:] * dp))
    assert np.all(np.where(left, e1_left, e0) <= np.minimum(e0, e1_left) + 1e-15)
    assert np.all(np.where(right, e1_right, e0) <= np.minimum(e0, e1_right) + 1e-15)
    assert left.any() and (~left).any()


def test_zero_derivative_means_zeroth_order() -> None:
    p = np.array([0.0, 1.0])
    left, _ = first_order_flags(np.array([[1.0], [2.0]]), np.zeros((2, 1)), p)
    assert not left.any()


def test_active_set_change_fraction() -> None:
    active = np.zeros((3, 1000), dtype=bool)
    active[1, :8] = True
    np.testing.assert_allclose(active_set_change(active), [0.008, 0.008])
