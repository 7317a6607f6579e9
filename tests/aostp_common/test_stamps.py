"""aostp_common.stamps: one rounding rule for seconds -> builtin_interfaces/Time, and back."""

from __future__ import annotations

import math
import random

import pytest

from aostp_common.stamps import MAX_SEC, NS_PER_S, s_to_ns, s_to_stamp, stamp_to_s


def _pair(t: float) -> tuple[int, int]:
    stamp = s_to_stamp(t)
    return stamp.sec, stamp.nanosec


def _old_node_rule(t: float) -> tuple[int, int]:
    """The copy the controller, vision and estimator nodes had (the cell's stamps)."""
    ns = int(round(t * 1e9))
    return ns // 1_000_000_000, ns % 1_000_000_000


def test_whole_and_fractional_seconds() -> None:
    assert _pair(0.0) == (0, 0)
    assert _pair(100.0) == (100, 0)
    assert _pair(100.016) == (100, 16_000_000)
    assert _pair(1.5) == (1, 500_000_000)
    assert _pair(2.000000001) == (2, 1)
    assert type(s_to_stamp(1.0)).__name__ == "Time"


def test_round_trip_of_stamps() -> None:
    from builtin_interfaces.msg import Time

    rng = random.Random(7)
    stamps = [(rng.randrange(0, 2**21), rng.randrange(0, NS_PER_S)) for _ in range(20000)]
    stamps += [(0, 0), (0, 1), (0, NS_PER_S - 1), (2**21 - 1, NS_PER_S - 1), (100, 0)]
    for sec, nanosec in stamps:
        t = stamp_to_s(Time(sec=sec, nanosec=nanosec))
        assert _pair(t) == (sec, nanosec)
    for k in range(0, 200_000, 7):  # the sim grid: 100 s + k * 2 ms, and 16 ms steps
        for t in (100.0 + k * 0.002, k * 0.016):
            assert _pair(stamp_to_s(s_to_stamp(t))) == _pair(t)


def test_stamp_to_s_is_sec_plus_nanosec() -> None:
    from builtin_interfaces.msg import Time

    assert stamp_to_s(Time(sec=3, nanosec=250_000_000)) == 3.25
    assert stamp_to_s(Time(sec=0, nanosec=1)) == 1e-9
    fake = type("Stamp", (), {"sec": math.inf, "nanosec": 0})()  # duck-typed, as the checks do
    assert stamp_to_s(fake) == math.inf


def test_the_1e9_carry() -> None:
    # a fraction that rounds up to a whole second carries into sec, never nanosec == 1e9
    assert _pair(2.9999999996) == (3, 0)
    assert _pair(0.9999999999) == (1, 0)
    assert _pair(2.9999999994) == (2, 999_999_999)
    rng = random.Random(3)
    for _ in range(20000):
        t = rng.randrange(0, 5000) + rng.choice([1 - 1e-10, 1 - 4e-10, 1 - 6e-10, 0.0, 1e-10])
        sec, nanosec = _pair(t)
        assert 0 <= nanosec < NS_PER_S
        assert sec * NS_PER_S + nanosec == round(t * 1e9)


def test_half_nanoseconds_round_to_even() -> None:
    # j / 1024 s is exactly j * 976562.5 ns (and t * 1e9 is exact): ties go to the even ns
    assert _pair(1 / 1024) == (0, 976_562)
    assert _pair(3 / 1024) == (0, 2_929_688)
    assert _pair(1 + 1 / 1024) == (1, 976_562)
    assert _pair(5 + 3 / 1024) == (5, 2_929_688)
    # the double 5e-10 is a hair above half a ns, but the rule rounds the double product
    # t * 1e9, which is exactly 0.5 here: a tie, to the even 0 (the nodes' rule did the same)
    assert s_to_ns(0.5e-9) == 0 == _old_node_rule(0.5e-9)[1]
    assert s_to_ns(0.6e-9) == 1


def test_same_stamps_as_the_nodes_had() -> None:
    rng = random.Random(11)
    times = [rng.uniform(0.0, 5000.0) for _ in range(50000)]
    times += [100.0 + k * 0.002 for k in range(0, 100000, 3)]
    times += [t0 + k * 0.002 for t0 in (rng.uniform(100, 2000) for _ in range(50))
              for k in range(200)]              # the controller's grid restarted at any time
    for t in times:
        assert _pair(t) == _old_node_rule(t)


@pytest.mark.parametrize("t", [-1.0, -1e-9, -0.6e-9, math.nan, math.inf, -math.inf,
                               float(MAX_SEC) + 1.0, 1e12])
def test_refused_times(t: float) -> None:
    with pytest.raises(ValueError):
        s_to_stamp(t)


def test_tiny_negative_rounds_to_zero_and_the_largest_time_fits() -> None:
    assert _pair(-0.4e-9) == (0, 0)
    assert _pair(-0.0) == (0, 0)
    assert _pair(float(MAX_SEC)) == (MAX_SEC, 0)
