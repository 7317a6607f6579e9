"""The pure helpers of the weighting study's time/energy front (aostp_bench/studies.py)."""

from types import SimpleNamespace

import pytest

from aostp_bench.studies import _distinct, k_t_at


def test_k_t_at_interpolates_the_bracketing_pair() -> None:
    front = [(0.9, 1.345), (0.95, 1.18), (0.99, 0.98)]
    assert k_t_at(front, 1.25) == pytest.approx(0.9 + 0.095 / 0.165 * 0.05)
    assert k_t_at(front, 1.345) == pytest.approx(0.9)


def test_k_t_at_outside_the_front_is_none() -> None:
    assert k_t_at([(0.9, 1.345), (0.99, 0.98)], 1.5) is None
    assert k_t_at([(0.9, 1.345)], 1.3) is None


def test_distinct_keeps_verified_optima_once_in_objective_order() -> None:
    def sol(objective: float, verified: bool = True) -> SimpleNamespace:
        return SimpleNamespace(objective=objective, duration=1.0, energy=8.0,
                               verified=verified)

    optima = _distinct([sol(2.0), sol(1.5), sol(2.0 + 1e-9), sol(0.5, verified=False)], 0.05)
    assert [o["objective"] for o in optima] == [1.5, 2.0]
    assert optima[0]["t_f"] == pytest.approx(1.05)
