"""The mixed flight (scenario 8): what the simulated airport knows about each bag, and when.

Pure Python + numpy, no ROS. Every bag of a mixed flight gets one *weight case* and one
*vision case* (dissertation section 2.3.4, Tables 2.1 and 2.2: what is known when; spec
section 1.4: the scenarios compose):

* weight ``EARLY``: its BSM carries the weight and is published at the start of the run
  (scenario 1); ``LATE``: its BSM carries the weight and is published only when the bag
  reaches the pick-up (scenario 2); ``NEVER``: its BSM, without a weight, is published at the
  start (scenarios 4/5: running flight statistics or the estimate at t_1);
* vision ``NONE``: the free place is the nominal one; ``BEFORE_T0``: it moved before the
  motion (scenario 7, a correction at the pick-up); ``MID_MOTION``: it moved during the
  motion (scenario 6, a correction at t_0 + offset).

The cases are a function of (seed, bag number, shares) only: the check-in node and the vision
node draw them independently and agree. Bag numbers count from 1 in the order the cell takes
the bags (the flight's order). The shares come from ``checkin.yaml`` (``mixed_flight:``,
schema :class:`MixedFlightShares`); each group is non-negative and sums to 1. A case with share
0 is never drawn.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum

import numpy as np

from aostp_common.config_schema import Invalid, Range, setting

SHARE = Range(0.0, 1.0)
"""[0, 1]"""
SUM_TOLERANCE = 1e-6
"""How far the shares of one group may sum away from 1 (rounding in the YAML file)."""
STREAM = 0x6D69786564
"""Third word of the per-bag seed ("mixed"): the draws are independent of the flight's mass
draws and of the vision model's perturbations, which use the plain seed."""


class WeightCase(Enum):
    """When the bag's BSM weight is known (the value is the ``checkin.yaml`` key)."""

    EARLY = "early"
    LATE = "late"
    NEVER = "never"


class VisionCase(Enum):
    """Whether and when the vision system finds the free place moved (``checkin.yaml`` key)."""

    NONE = "none"
    BEFORE_T0 = "before_t0"
    MID_MOTION = "mid_motion"


def _check_sum(shares: dict[str, float]) -> None:
    total = sum(shares.values())
    if not math.isclose(total, 1.0, rel_tol=0.0, abs_tol=SUM_TOLERANCE):
        raise Invalid("", f"shares must sum to 1, got {total:g} ({shares})")


@dataclass(frozen=True)
class WeightShares:
    """Share of the bags per weight case (each in [0, 1], summing to 1)."""

    early: float = setting("1", SHARE, doc="BSM with weight at the start of the run")
    late: float = setting("1", SHARE, doc="BSM with weight at the bag's pick-up")
    never: float = setting("1", SHARE, doc="BSM without weight at the start of the run")

    def check_config(self) -> None:
        _check_sum(self.as_dict())

    def as_dict(self) -> dict[str, float]:
        """Key -> share, in the order of :class:`WeightCase`."""
        return {c.value: float(getattr(self, c.value)) for c in WeightCase}


@dataclass(frozen=True)
class VisionShares:
    """Share of the bags per vision case (each in [0, 1], summing to 1)."""

    none: float = setting("1", SHARE, doc="the free place is the nominal one")
    before_t0: float = setting("1", SHARE, doc="a correction at the pick-up (before t_0)")
    mid_motion: float = setting("1", SHARE, doc="a correction at t_0 + offset (before t_1)")

    def check_config(self) -> None:
        _check_sum(self.as_dict())

    def as_dict(self) -> dict[str, float]:
        """Key -> share, in the order of :class:`VisionCase`."""
        return {c.value: float(getattr(self, c.value)) for c in VisionCase}


@dataclass(frozen=True)
class MixedFlightShares:
    """The ``mixed_flight:`` section of ``checkin.yaml``."""

    weight: WeightShares = setting()
    vision: VisionShares = setting()


@dataclass(frozen=True)
class MixedBag:
    """What the simulated airport knows about bag ``number`` of a mixed flight."""

    number: int
    weight: WeightCase
    vision: VisionCase

    @property
    def bsm_at_start(self) -> bool:
        """Whether its BSM is published at the start of the run (EARLY, NEVER)."""
        return self.weight is not WeightCase.LATE

    @property
    def bsm_has_weight(self) -> bool:
        """Whether its BSM carries the weight (EARLY, LATE)."""
        return self.weight is not WeightCase.NEVER


def _pick(u: float, shares: dict[str, float]) -> str:
    """The key whose cumulative-share interval [c_{i-1}, c_i) holds ``u`` in [0, 1); the last
    key with a positive share if rounding leaves ``u`` above the total."""
    total = 0.0
    for key, share in shares.items():
        total += share
        if share > 0.0 and u < total:
            return key
    return [k for k, s in shares.items() if s > 0.0][-1]


def mixed_bag(seed: int, number: int, shares: MixedFlightShares) -> MixedBag:
    """The cases of bag ``number`` (1-based) of a mixed flight with ``seed``.

    Two uniform draws of ``numpy.random.default_rng([seed, number, STREAM])``: the first picks
    the weight case, the second the vision case (independent). ValueError for a negative seed
    or a number < 1.
    """
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be an integer >= 0, got {seed!r}")
    if isinstance(number, bool) or not isinstance(number, (int, np.integer)) or number < 1:
        raise ValueError(f"bag number must be an integer >= 1, got {number!r}")
    u_weight, u_vision = np.random.default_rng([int(seed), int(number), STREAM]).random(2)
    return MixedBag(int(number), WeightCase(_pick(float(u_weight), shares.weight.as_dict())),
                    VisionCase(_pick(float(u_vision), shares.vision.as_dict())))


def mixed_flight(seed: int, n_bags: int, shares: MixedFlightShares) -> list[MixedBag]:
    """The cases of bags 1..``n_bags``."""
    return [mixed_bag(seed, n, shares) for n in range(1, int(n_bags) + 1)]


def bsms_at_start(seed: int, n_bags: int, shares: MixedFlightShares) -> int:
    """How many BSMs check-in publishes at the start of a mixed flight (EARLY + NEVER)."""
    return sum(b.bsm_at_start for b in mixed_flight(seed, n_bags, shares))


def parse_shares(text: str) -> MixedFlightShares:
    """Shares from ``"EARLY,LATE,NEVER/NONE,BEFORE_T0,MID_MOTION"`` (e.g. the defaults
    ``"0.15,0.35,0.5/0.6,0.2,0.2"``; the ``--mixed-shares`` option, the nodes' ``mixed_shares``
    parameter). ValueError (a ConfigError for a bad value, naming ``mixed_shares.<key>``)."""
    from aostp_common.config_schema import check_instance

    groups = text.strip().split("/")
    if len(groups) != 2:
        raise ValueError(f"mixed shares must be 'EARLY,LATE,NEVER/NONE,BEFORE_T0,MID_MOTION', "
                         f"got {text!r}")
    values = []
    for group, name in zip(groups, ("weight", "vision"), strict=True):
        parts = [p.strip() for p in group.split(",")]
        if len(parts) != 3:
            raise ValueError(f"mixed shares: 3 {name} shares expected, got {group!r}")
        try:
            values.append([float(p) for p in parts])
        except ValueError:
            raise ValueError(f"mixed shares: {name} shares must be numbers, got {group!r}") \
                from None
    shares = MixedFlightShares(WeightShares(*values[0]), VisionShares(*values[1]))
    check_instance(shares, root="mixed_shares")
    return shares


def format_shares(shares: MixedFlightShares) -> str:
    """The text :func:`parse_shares` reads back (``repr`` of the floats: exact)."""
    return "/".join(",".join(repr(v) for v in group.as_dict().values())
                    for group in (shares.weight, shares.vision))
