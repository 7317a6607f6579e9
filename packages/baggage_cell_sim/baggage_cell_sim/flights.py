"""Simulated check-in: bags of a flight with truncated-normal masses (kg) and their BSMs.

Pure Python + numpy, no ROS. Category parameters, the scenario -> weight-in-BSM table, the
airline prefix, the default flight and the mixed flight's shares (scenario 8, per bag:
:mod:`baggage_cell_sim.mixed_flight`) come from ``config/checkin.yaml``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from types import MappingProxyType

import numpy as np

from aostp_common.bsm import encode_bsm
from aostp_common.config_schema import POSITIVE, CellConstants, load, setting
from aostp_common.scenarios import SCENARIOS as SCENARIO_TABLE
from baggage_cell_sim.mixed_flight import MixedFlightShares

CHECKIN_CONFIG = Path(__file__).resolve().parent / "config" / "checkin.yaml"
"""The version-controlled check-in configuration."""

SCENARIOS = tuple(SCENARIO_TABLE)
"""The scenario numbers of the scenario table (aostp_common/scenarios.py)."""

MIN_REPORTED_WEIGHT_KG = 0.1
"""Smallest weight a BSM reports, kg: a BSM weight of 0 is rejected as absurd."""


CATEGORIES = (1, 2, 3)
"""Bag categories (spec section 1.2): 1 charter, 2 scheduled shuttle route, 3 other."""
FLIGHT_PATTERN = r"[A-Z0-9]{2,3}[0-9]{1,4}[A-Z]?"
"""A flight designator such as LH400."""


@dataclass(frozen=True)
class CategoryParams:
    """Mass distribution of a bag category before truncation, kg (mean and sigma default
    to the category prior of cell_constants.yaml)."""

    name: str = setting()
    mean_kg: float = setting("kg", default_from="prior_mean_kg")
    sigma_kg: float = setting("kg", POSITIVE, default_from="prior_sigma_kg")


@dataclass(frozen=True)
class FlightInfo:
    """An outbound flight as the BSM's .F/ element names it."""

    flight: str = setting(pattern=FLIGHT_PATTERN, what="a flight designator such as 'LH400'")
    date: str = setting(pattern=r"[0-9]{2}[A-Z]{3}", what="a DDMMM date")
    destination: str = setting(pattern=r"[A-Z]{3}", what="a 3-letter airport code")
    travel_class: str = setting(pattern=r"[A-Z]", what="one capital letter")
    category: int = setting(choices=CATEGORIES)


@dataclass(frozen=True)
class CheckinConfig:
    """The check-in simulation's configuration (``checkin.yaml``; the payload limit
    ``max_mass_kg`` is the shared constant of cell_constants.yaml)."""

    max_mass_kg: float = setting("kg", shared="max_mass_kg")
    categories: Mapping[int, CategoryParams] = setting(keys=CATEGORIES)
    weight_in_bsm: Mapping[int, bool] = setting(keys=SCENARIOS)
    airline_prefix: str = setting(pattern=r"[0-9]{3}", what="a 3-digit IATA airline code in "
                                  "quotes (e.g. \"220\")")
    station: str = setting(pattern=r"[A-Z]{3}", what="a 3-letter airport code")
    default_flight: FlightInfo = setting()
    mixed_flight: MixedFlightShares = setting(doc="scenario 8: shares of the weight and "
                                              "vision cases (baggage_cell_sim.mixed_flight)")
    flight_categories: Mapping[str, int] = setting(choices=CATEGORIES, optional=True,
                                                   default_factory=lambda: MappingProxyType({}))

    def weight_included(self, scenario: int) -> bool:
        """True if the BSMs of ``scenario`` carry the bag's weight."""
        if scenario not in self.weight_in_bsm:
            raise ValueError(f"scenario must be one of {sorted(self.weight_in_bsm)}, "
                             f"got {scenario!r}")
        return self.weight_in_bsm[scenario]


def load_checkin_config(path: Path | str | None = None,
                        constants: CellConstants | None = None) -> CheckinConfig:
    """Load and validate ``checkin.yaml``; ``aostp_common.config_schema.ConfigError`` names
    the file and the bad
    parameter (``checkin.<key path>``). The payload limit and category 3's default mean and
    sigma come from cell_constants.yaml."""
    return load(CheckinConfig, Path(path) if path is not None else CHECKIN_CONFIG,
                root="checkin", constants=constants)


@lru_cache(maxsize=1)
def default_checkin_config() -> CheckinConfig:
    """The version-controlled ``checkin.yaml`` (cached)."""
    return load_checkin_config()


@dataclass(frozen=True)
class Bag:
    """One checked bag: its tag, flight, category and true mass (kg)."""

    tag_number: str  # 10-digit licence plate
    flight: str
    flight_date: str  # DDMMM
    destination: str
    category: int  # 1..3
    true_mass_kg: float  # in [0, max_mass], kg
    weight_known_in_bsm: bool  # does the bag's BSM carry the weight (scenario 1, 2)


def _normal_cdf(z: float) -> float:
    return 0.5 * (1.0 + math.erf(z / math.sqrt(2.0)))


def truncated_normal(rng: np.random.Generator, mean: float, sigma: float, low: float,
                     high: float, size: int) -> np.ndarray:
    """``size`` draws of N(mean, sigma^2) truncated to [low, high] (kg), by rejection."""
    if not (math.isfinite(mean) and math.isfinite(sigma) and sigma > 0.0):
        raise ValueError(f"mean must be finite and sigma > 0, got {mean!r}, {sigma!r}")
    if not (math.isfinite(low) and math.isfinite(high) and low < high):
        raise ValueError(f"truncation interval must be finite with low < high, "
                         f"got [{low!r}, {high!r}]")
    accept = _normal_cdf((high - mean) / sigma) - _normal_cdf((low - mean) / sigma)
    if accept < 1e-4:
        raise ValueError(f"N({mean}, {sigma}^2) has probability {accept:.2g} in "
                         f"[{low}, {high}]: too little for rejection sampling")
    out = np.empty(0)
    while out.size < size:
        need = size - out.size
        draws = rng.normal(mean, sigma, size=int(need / accept * 1.1) + 16)
        out = np.concatenate([out, draws[(draws >= low) & (draws <= high)][:need]])
    return out


def generate_flight(rng: np.random.Generator | int | None, flight: str | None = None,
                    n_bags: int = 20, category: int | None = None, mean: float | None = None,
                    sigma: float | None = None, max_mass: float | None = None,
                    scenario: int = 5, *, flight_date: str | None = None,
                    destination: str | None = None, first_serial: int | None = None,
                    config: CheckinConfig | None = None) -> list[Bag]:
    """The bags of one flight with masses from a normal truncated to [0, max_mass] (kg).

    ``None`` takes the value from ``config`` (default ``checkin.yaml``): the default flight
    (its date, destination and category), the category's mean and sigma (kg), the cell's
    ``max_mass_kg``. Tags are ``0`` + airline prefix + consecutive serials from
    ``first_serial`` (random if None), so they are unique within the flight. Whether the
    BSMs carry the weight follows ``scenario`` (the ``weight_in_bsm`` table; in 8, the
    mixed flight, every bag has it here and the check-in node applies each bag's case of
    :mod:`baggage_cell_sim.mixed_flight`).
    """
    cfg = config or default_checkin_config()
    gen = np.random.default_rng(rng)
    if isinstance(n_bags, bool) or not isinstance(n_bags, int) or not 0 <= n_bags <= 999_999:
        raise ValueError(f"n_bags must be an integer in 0..999999, got {n_bags!r}")
    info = cfg.default_flight
    category = info.category if category is None else category
    if category not in cfg.categories:
        raise ValueError(f"category must be 1, 2 or 3, got {category!r}")
    params = cfg.categories[category]
    mean = params.mean_kg if mean is None else mean
    sigma = params.sigma_kg if sigma is None else sigma
    max_mass = cfg.max_mass_kg if max_mass is None else max_mass
    weight_known = cfg.weight_included(scenario)
    if first_serial is None:
        first_serial = int(gen.integers(0, 1_000_000 - n_bags + 1))
    if not 0 <= first_serial <= 1_000_000 - n_bags:
        raise ValueError(f"first_serial {first_serial} leaves no room for {n_bags} serials")
    masses = truncated_normal(gen, mean, sigma, 0.0, max_mass, n_bags)
    return [
        Bag(
            tag_number=f"0{cfg.airline_prefix}{first_serial + i:06d}",
            flight=info.flight if flight is None else flight,
            flight_date=info.date if flight_date is None else flight_date,
            destination=info.destination if destination is None else destination,
            category=category,
            true_mass_kg=float(mass),
            weight_known_in_bsm=weight_known,
        )
        for i, mass in enumerate(masses)
    ]


def reported_weight_kg(bag: Bag) -> float:
    """The weight the bag's BSM states: the true mass rounded to 0.1 kg, at least 0.1 kg."""
    return max(MIN_REPORTED_WEIGHT_KG, round(bag.true_mass_kg, 1))


def bsm_for_bag(bag: Bag, include_weight: bool | None = None, *, station: str | None = None,
                travel_class: str = "Y", line_ending: str = "\r\n") -> str:
    """The bag's BSM (one bag, tag count 001); with ``.W/K/1/<kg to 0.1>`` if the weight is
    included (default: ``bag.weight_known_in_bsm``), else without a ``.W/`` element.
    """
    include = bag.weight_known_in_bsm if include_weight is None else include_weight
    return encode_bsm(
        tag_number=bag.tag_number,
        flight=bag.flight,
        flight_date=bag.flight_date,
        destination=bag.destination,
        tag_count=1,
        pieces=1 if include else None,
        weight=reported_weight_kg(bag) if include else None,
        weight_unit="K",
        travel_class=travel_class,
        airport=station or default_checkin_config().station,
        line_ending=line_ending,
    )
