"""Flight statistics of BSM weights: Welford, invalid weights, prior, publish threshold."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from aostp_estimator.config import default_estimator_config
from aostp_estimator.flight_statistics import FlightStatistics

CFG = default_estimator_config().flight_statistics


def test_welford_matches_numpy_on_random_data():
    rng = np.random.default_rng(42)
    weights = rng.normal(7.5, 2.5, 500).clip(0.5, 15.0)
    stats = FlightStatistics()
    for w in weights:
        stats.update(float(w))
    mean, std, n = stats.distribution()
    assert n == 500
    assert mean == pytest.approx(float(np.mean(weights)), rel=1e-12)
    assert std == pytest.approx(float(np.std(weights, ddof=1)), rel=1e-10)


def test_welford_is_stable_with_a_large_offset():
    cfg = dataclasses.replace(CFG, max_weight=1e9)
    rng = np.random.default_rng(1)
    weights = 1e6 + rng.normal(0.0, 0.01, 1000)
    stats = FlightStatistics(cfg)
    for w in weights:
        stats.update(float(w))
    _, std, _ = stats.distribution()
    assert std == pytest.approx(float(np.std(weights, ddof=1)), rel=1e-6)


@pytest.mark.parametrize("bad", [None, math.nan, math.inf, -1.0, 0.0, 1e3, "heavy", True])
def test_invalid_weights_are_ignored_and_counted(bad):
    stats = FlightStatistics()
    for w in (5.0, 6.0, 7.0):
        stats.update(w)
    before = stats.running()
    assert stats.update(bad) is False
    assert stats.invalid == 1
    assert stats.running() == before
    assert stats.count == 3


def test_numeric_strings_count_as_weights():
    stats = FlightStatistics()
    stats.update("12.5")
    assert stats.count == 1 and stats.invalid == 0


def test_prior_is_used_until_min_samples():
    stats = FlightStatistics()
    for k in range(CFG.min_samples - 1):
        stats.update(12.0 + k)
        assert stats.distribution() == (CFG.prior_mean, CFG.prior_sigma, k + 1)
    stats.update(20.0)
    mean, std, n = stats.distribution()
    assert n == CFG.min_samples
    data = [12.0 + k for k in range(CFG.min_samples - 1)] + [20.0]
    assert mean == pytest.approx(np.mean(data))
    assert std == pytest.approx(np.std(data, ddof=1))


def test_threshold_logic():
    cfg = dataclasses.replace(CFG, min_samples=2, change_threshold=0.5, prior_mean=7.5,
                              prior_sigma=2.5)
    stats = FlightStatistics(cfg)
    # one sample: still the prior, nothing changes
    assert stats.update(7.5) is False
    # two samples 7.5, 10.0: mean 8.75 (+1.25), std 1.77 (-0.73) -> publish
    assert stats.update(10.0) is True
    assert stats.published == pytest.approx(stats.distribution()[:2])
    # a value at the mean: mean unchanged, std shrinks by 0.52 > 0.5 -> publish
    assert stats.update(8.75) is True
    published = stats.published
    # small moves accumulate relative to the last publication, not to the previous sample
    moved = []
    for w in (8.9, 8.9, 8.9, 8.9, 8.9, 8.9, 8.9, 8.9):
        moved.append(stats.update(w))
        mean, std, _ = stats.distribution()
        change = max(abs(mean - published[0]), abs(std - published[1]))
        assert moved[-1] == (change > 0.5)
        if moved[-1]:
            published = stats.published
    assert any(moved)
    assert not all(moved)


def test_threshold_zero_publishes_every_change_and_reset_restores_prior():
    cfg = dataclasses.replace(CFG, min_samples=2, change_threshold=0.0)
    stats = FlightStatistics(cfg)
    stats.update(3.0)
    assert stats.update(4.0) is True
    stats.reset()
    assert stats.count == 0 and stats.invalid == 0
    assert stats.distribution() == (cfg.prior_mean, cfg.prior_sigma, 0)
    assert stats.running()[2] == 0 and math.isnan(stats.running()[0])
