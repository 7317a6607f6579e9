"""``builtin_interfaces/Time`` stamps <-> float seconds, one rule for every node.

:func:`s_to_stamp` rounds to the nearest nanosecond and carries into ``sec``:
``ns = round(t * 1e9)`` (the product in double precision, Python's ``round``: a tie goes to
the even ns), then ``sec, nanosec = divmod(ns, 10**9)``, so ``0 <= nanosec < 10**9`` always.
Refused (``ValueError``): NaN and infinities, and times that round to a negative ns count or
beyond ``sec = 2**31 - 1`` (``Time.sec`` is an int32; ROS time is not negative).

This is, operation for operation, the rule the controller (``/clock``, joint states, bag
events, cycle reports), the vision and the estimator nodes used, so their stamps -- the ones
the cell's determinism rests on -- are unchanged, whatever the time (the controller's grid
restarts at arbitrary times such as t_1, so its times are not whole ns). The planner's own
copy (``sec = floor(t)``, then ``round((t - sec) * 1e9)``) differs from it only when
``t * 1e9`` lies within the product's rounding error (about 1e-4 ns at 1000 s) of a half ns
(about 1 in 12000 arbitrary doubles). The times the planner converts are received stamps
(whole ns) plus constants (pickup dwell 1.25 s, ``t_1`` 0.2 s): within 1e-3 ns of a whole ns
up to 2000 s, so the two rules give the same stamps there (checked on 570000 such times, and
on 680000 multiples of 1 ms and 16 ms up to 5000 s).

:func:`stamp_to_s` is ``float(sec) + 1e-9 * float(nanosec)`` (exactly the expression every
node used). A stamp survives ``s_to_stamp(stamp_to_s(stamp))`` unchanged while ``sec < 2**21``
(24 days; the sim clock starts at 100 s). A wall-clock time (~1.8e9 s) is only good to about
0.12 us as a double, and ``t * 1e9`` adds up to 0.13 us more (the planner's rule does not):
float wall times are for the bench and logs; stamps that must be exact come from the clock
(``Clock.now().to_msg()``, integer ns) or stay ``int`` ns (MCAP log times).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # imported in s_to_stamp, so this module imports without ROS
    from builtin_interfaces.msg import Time

NS_PER_S = 1_000_000_000
"""Nanoseconds per second."""

MAX_SEC = 2**31 - 1
"""The largest ``Time.sec`` (int32)."""


def stamp_to_s(stamp: Any) -> float:
    """Seconds of a ``builtin_interfaces/Time`` (or anything with ``sec`` and ``nanosec``)."""
    return float(stamp.sec) + 1e-9 * float(stamp.nanosec)


def s_to_ns(t: float) -> int:
    """``t`` [s] as whole nanoseconds: nearest, ties to even (see the module docstring)."""
    if not math.isfinite(t):
        raise ValueError(f"time {t!r} s is not finite")
    ns = round(t * 1e9)
    if ns < 0:
        raise ValueError(f"time {t!r} s is negative")
    return ns


def s_to_stamp(t: float) -> Time:
    """``t`` [s] as ``builtin_interfaces/Time``: nearest ns, carried into ``sec``; ValueError for
    NaN, infinite, negative or too large (``sec`` > 2**31 - 1) times."""
    from builtin_interfaces.msg import Time

    sec, nanosec = divmod(s_to_ns(t), NS_PER_S)
    if sec > MAX_SEC:
        raise ValueError(f"time {t!r} s does not fit builtin_interfaces/Time (sec is int32)")
    return Time(sec=sec, nanosec=nanosec)
