"""Deterministic demo bags for the smoke demo, as BSM fields and raw IATA BSM text.

A stand-in until the BSM codec exists: no ROS imports, no randomness.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

FLIGHTS = (("LH400", "JFK", 2), ("DE1234", "PMI", 1), ("LH2000", "MUC", 2), ("UA961", "IAD", 3))
"""(flight, destination, category) of the demo flights; category as in BaggageSourceMessage."""


@dataclass(frozen=True)
class DemoBag:
    """The parsed fields of one demo BSM (units as in aostp_msgs/BaggageSourceMessage)."""

    tag_number: str
    flight: str
    flight_date: str
    destination: str
    pieces: int
    weight_kg: float  # NaN when the BSM carries no weight
    category: int

    @property
    def weight_known(self) -> bool:
        """True if the BSM states the weight."""
        return not math.isnan(self.weight_kg)


def demo_bag(index: int) -> DemoBag:
    """The ``index``-th demo bag (0-based); every third bag has no weight in its BSM."""
    flight, destination, category = FLIGHTS[index % len(FLIGHTS)]
    weight = math.nan if index % 3 == 2 else 5.0 + 2.5 * (index % 5)
    return DemoBag(
        tag_number=f"0220{123400 + index:06d}",
        flight=flight,
        flight_date="13DEC",
        destination=destination,
        pieces=1,
        weight_kg=weight,
        category=category,
    )


def raw_bsm(bag: DemoBag, station: str = "FRA") -> str:
    """The IATA BSM text of ``bag`` as sent from ``station`` (elements .V .F .N .W)."""
    lines = [
        "BSM",
        f".V/1L{station}",
        f".F/{bag.flight}/{bag.flight_date}/{bag.destination}/Y",
        f".N/{bag.tag_number}001",
    ]
    if bag.weight_known:
        lines.append(f".W/K/{bag.pieces}/{bag.weight_kg:g}")
    lines.append("ENDBSM")
    return "\n".join(lines)
