"""The as-published study's pure pieces: the (8.7) split into steep and relative-only
intervals, the published count of a sample of lines, the config."""

from __future__ import annotations

import numpy as np
import pytest

from aostp_bench.study_as_published import (
    classify_intervals,
    load_as_published_config,
    published_for,
)


def test_a_jump_is_steep_a_zero_crossing_relative_only_and_failed_nodes_are_apart() -> None:
    p = np.arange(6) * 0.01
    x = np.ones((6, 2))
    x[:, 1] = [-2e-3, -1e-3, 0.0, 1e-3, 1e-3, 1e-3]   # slope 0.1 through zero: 5 % bound
    x[4:, 0] = 2.0                                       # a jump of 1 in 0.01 kg: slope 100
    ok = np.array([True, True, True, True, True, False])
    c = classify_intervals(x, p, ok)
    assert c == {"singular": 4, "steep": 1, "relative_only": 3, "failed": 1, "intervals": 5}


def test_published_count_of_sampled_lines_and_slices() -> None:
    cfg = load_as_published_config()
    lines4 = [{"mass_sigma": 1.6, "intervals": 100}, {"mass_sigma": 3.1, "intervals": 100}]
    assert published_for(cfg.published[4], lines4) == pytest.approx(8.0)
    half = [{"mass_sigma": 0.04, "intervals": 249}]          # half of a 495-interval line
    assert published_for(cfg.published[5], half) == pytest.approx(31 * 249 / 495)
    slice_2354 = [{"theta_f1": 2.354, "theta_f2": 1.042 + 0.001 * k, "intervals": 10}
                  for k in range(11)]
    assert published_for(cfg.published[6], slice_2354) == pytest.approx(13.0)
    assert published_for(cfg.published[2], [{}]) is None


def test_the_tables_rows_are_the_printed_ones() -> None:
    cfg = load_as_published_config()
    sums = {k: sum(t.line_counts) for k, t in cfg.published.items() if t.line_counts}
    assert sums == {4: 97, 5: 143, 6: 62}      # the printed totals say 96, 223, 64
    assert [cfg.published[k].total for k in (2, 4, 5, 6, 7)] == [29, 96, 223, 64, 0]
    assert all(r.scenario in cfg.published for r in cfg.runs.values())
