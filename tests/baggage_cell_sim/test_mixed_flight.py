"""The mixed flight's per-bag cases (scenario 8): deterministic, shares respected, config
errors named."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import pytest

from aostp_common.config_schema import ConfigError
from baggage_cell_sim.flights import CHECKIN_CONFIG, default_checkin_config, load_checkin_config
from baggage_cell_sim.mixed_flight import (
    MixedFlightShares,
    VisionCase,
    VisionShares,
    WeightCase,
    WeightShares,
    bsms_at_start,
    mixed_bag,
    mixed_flight,
)

SHARES = default_checkin_config().mixed_flight


def test_config_shares() -> None:
    assert SHARES.weight.as_dict() == {"early": 0.15, "late": 0.35, "never": 0.5}
    assert SHARES.vision.as_dict() == {"none": 0.6, "before_t0": 0.2, "mid_motion": 0.2}


def test_deterministic_per_seed_and_number_independent_of_flight_length() -> None:
    a = mixed_flight(7, 50, SHARES)
    assert a == mixed_flight(7, 50, SHARES)
    assert a[:10] == mixed_flight(7, 10, SHARES)          # bag n does not depend on N
    assert mixed_bag(7, 23, SHARES) == a[22] and a[22].number == 23
    assert a != mixed_flight(8, 50, SHARES)


def test_shares_respected_over_many_bags() -> None:
    n = 20_000
    bags = mixed_flight(3, n, SHARES)
    weight = Counter(b.weight for b in bags)
    vision = Counter(b.vision for b in bags)
    # binomial standard deviation <= 0.0036 at n = 20000: 4 sigma
    for case, share in ((WeightCase.EARLY, 0.15), (WeightCase.LATE, 0.35),
                        (WeightCase.NEVER, 0.5)):
        assert abs(weight[case] / n - share) < 0.015, case
    for case, share in ((VisionCase.NONE, 0.6), (VisionCase.BEFORE_T0, 0.2),
                        (VisionCase.MID_MOTION, 0.2)):
        assert abs(vision[case] / n - share) < 0.015, case
    # the two cases are drawn independently
    both = sum(b.weight is WeightCase.LATE and b.vision is VisionCase.MID_MOTION for b in bags)
    assert abs(both / n - 0.35 * 0.2) < 0.01


def test_zero_and_full_shares() -> None:
    only_late = MixedFlightShares(WeightShares(0.0, 1.0, 0.0), VisionShares(0.0, 0.0, 1.0))
    bags = mixed_flight(1, 200, only_late)
    assert {b.weight for b in bags} == {WeightCase.LATE}
    assert {b.vision for b in bags} == {VisionCase.MID_MOTION}
    assert bsms_at_start(1, 200, only_late) == 0
    assert not any(b.bsm_at_start for b in bags) and all(b.bsm_has_weight for b in bags)


def test_bsms_at_start_counts_early_and_never() -> None:
    bags = mixed_flight(1, 12, SHARES)
    expected = sum(b.weight in (WeightCase.EARLY, WeightCase.NEVER) for b in bags)
    assert bsms_at_start(1, 12, SHARES) == expected
    assert 0 < expected < 12                              # seed 1: both kinds occur


def test_bad_arguments() -> None:
    with pytest.raises(ValueError, match="bag number"):
        mixed_bag(1, 0, SHARES)
    with pytest.raises(ValueError, match="seed"):
        mixed_bag(-1, 1, SHARES)


@pytest.mark.parametrize(
    ("old", "new", "parameter", "words"),
    [
        ("    early: 0.15", "    early: 0.25", "mixed_flight.weight", "sum to 1"),
        ("    none: 0.6", "    none: 1.6", "mixed_flight.vision.none", ""),
        ("    late: 0.35", "    late: many", "mixed_flight.weight.late", ""),
        ("    mid_motion: 0.2 ", "    mid_motion_s: 0.2 ", "mixed_flight.vision", ""),
        ("mixed_flight:", "mixed_flight_old:", "mixed_flight", ""),
    ],
)
def test_config_errors_name_the_parameter(tmp_path: Path, old: str, new: str,
                                          parameter: str, words: str) -> None:
    text = CHECKIN_CONFIG.read_text()
    assert old in text
    path = tmp_path / "checkin.yaml"
    path.write_text(text.replace(old, new))
    with pytest.raises(ConfigError, match=f"'checkin.{parameter}") as info:
        load_checkin_config(path)
    assert words in str(info.value)


def test_parse_shares_round_trip_and_errors() -> None:
    from baggage_cell_sim.mixed_flight import format_shares, parse_shares

    assert parse_shares("0.15,0.35,0.5/0.6,0.2,0.2") == SHARES
    assert parse_shares(format_shares(SHARES)) == SHARES
    assert parse_shares(" 0, 1, 0 / 1, 0, 0 ").weight.late == 1.0
    with pytest.raises(ConfigError, match="'mixed_shares.weight'.*sum to 1"):
        parse_shares("0.2,0.35,0.5/0.6,0.2,0.2")
    with pytest.raises(ConfigError, match="'mixed_shares.vision.none'"):
        parse_shares("1,0,0/1.5,-0.5,0")
    for bad, words in (("1,0,0", "EARLY,LATE,NEVER"), ("1,0/1,0,0", "3 weight shares"),
                       ("1,0,0/a,b,c", "vision shares must be numbers")):
        with pytest.raises(ValueError, match=words):
            parse_shares(bad)
