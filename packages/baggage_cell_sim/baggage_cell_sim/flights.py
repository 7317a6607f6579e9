"""Simulated check-in: bags of a flight with truncated-normal masses (kg) and their BSMs.

Pure Python + numpy, no ROS. Category parameters, the scenario -> weight-in-BSM table, the
airline prefix and the default flight come from ``config/checkin.yaml``.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from types import MappingProxyType
from typing import Any

import numpy as np
import yaml

from aostp_common.bsm import encode_bsm
from aostp_planner.config import ConfigError

CHECKIN_CONFIG = Path(__file__).resolve().parent / "config" / "checkin.yaml"
"""The version-controlled check-in configuration."""

SCENARIOS = range(1, 8)
"""The dissertation's scenarios 1..7."""

MIN_REPORTED_WEIGHT_KG = 0.1
"""Smallest weight a BSM reports, kg: a BSM weight of 0 is rejected as absurd."""


@dataclass(frozen=True)
class CategoryParams:
    """Mass distribution of a bag category before truncation, kg."""

    name: str
    mean_kg: float
    sigma_kg: float


@dataclass(frozen=True)
class FlightInfo:
    """An outbound flight as the BSM's .F/ element names it."""

    flight: str  # e.g. "LH400"
    date: str  # DDMMM
    destination: str  # IATA airport code
    travel_class: str  # one letter
    category: int  # 1..3


@dataclass(frozen=True)
class CheckinConfig:
    """The check-in simulation's configuration (``checkin.yaml``)."""

    max_mass_kg: float
    categories: Mapping[int, CategoryParams]
    weight_in_bsm: Mapping[int, bool]
    airline_prefix: str
    station: str
    default_flight: FlightInfo
    flight_categories: Mapping[str, int]

    def weight_included(self, scenario: int) -> bool:
        """True if the BSMs of ``scenario`` carry the bag's weight."""
        if scenario not in self.weight_in_bsm:
            raise ValueError(f"scenario must be one of {sorted(self.weight_in_bsm)}, "
                             f"got {scenario!r}")
        return self.weight_in_bsm[scenario]


def _param(name: str) -> str:
    return f"config parameter 'checkin.{name}'"


def _number(value: Any, name: str, *, positive: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ConfigError(f"{_param(name)} must be a number, got {value!r}")
    number = float(value)
    if not math.isfinite(number) or (positive and number <= 0.0):
        raise ConfigError(f"{_param(name)} must be finite{' and > 0' if positive else ''}, "
                          f"got {value!r}")
    return number


def _mapping(data: Any, name: str) -> dict[Any, Any]:
    if not isinstance(data, dict):
        raise ConfigError(f"{_param(name)} must be a mapping, got {data!r}")
    return data


def _get(data: dict[str, Any], key: str, prefix: str = "") -> Any:
    if key not in data:
        raise ConfigError(f"{_param(prefix + key)} is missing")
    return data[key]


def _category_number(value: Any, name: str) -> int:
    if isinstance(value, bool) or value not in (1, 2, 3):
        raise ConfigError(f"{_param(name)} must be a bag category 1, 2 or 3, got {value!r}")
    return int(value)


def _text(value: Any, name: str, pattern: str, what: str) -> str:
    if not isinstance(value, str) or not re.fullmatch(pattern, value):
        raise ConfigError(f"{_param(name)} must be {what}, got {value!r}")
    return value


def load_checkin_config(path: Path | str | None = None) -> CheckinConfig:
    """Load and validate ``checkin.yaml``; :class:`ConfigError` names the bad parameter."""
    file = Path(path) if path is not None else CHECKIN_CONFIG
    try:
        data = _mapping(yaml.safe_load(file.read_text(encoding="utf-8")), "")
    except FileNotFoundError as exc:
        raise ConfigError(f"config file {file} is missing") from exc
    except yaml.YAMLError as exc:
        raise ConfigError(f"config file {file} is not valid YAML: {exc}") from exc

    categories: dict[int, CategoryParams] = {}
    for key, value in _mapping(_get(data, "categories"), "categories").items():
        number = _category_number(key, f"categories.{key}")
        entry = _mapping(value, f"categories.{key}")
        p = f"categories.{key}."
        categories[number] = CategoryParams(
            name=str(_get(entry, "name", p)),
            mean_kg=_number(_get(entry, "mean_kg", p), p + "mean_kg"),
            sigma_kg=_number(_get(entry, "sigma_kg", p), p + "sigma_kg", positive=True),
        )
    if sorted(categories) != [1, 2, 3]:
        raise ConfigError(f"{_param('categories')} must define categories 1, 2 and 3, "
                          f"got {sorted(categories)}")

    weight_in_bsm: dict[int, bool] = {}
    for key, value in _mapping(_get(data, "weight_in_bsm"), "weight_in_bsm").items():
        if isinstance(key, bool) or key not in SCENARIOS:
            raise ConfigError(f"{_param('weight_in_bsm')} keys must be scenarios 1..7, "
                              f"got {key!r}")
        if not isinstance(value, bool):
            raise ConfigError(f"{_param(f'weight_in_bsm.{key}')} must be true or false, "
                              f"got {value!r}")
        weight_in_bsm[int(key)] = value
    if sorted(weight_in_bsm) != list(SCENARIOS):
        raise ConfigError(f"{_param('weight_in_bsm')} must list every scenario 1..7, "
                          f"got {sorted(weight_in_bsm)}")

    flight = _mapping(_get(data, "default_flight"), "default_flight")
    p = "default_flight."
    default_flight = FlightInfo(
        flight=_text(_get(flight, "flight", p), p + "flight", r"[A-Z0-9]{2,3}[0-9]{1,4}[A-Z]?",
                     "a flight designator such as 'LH400'"),
        date=_text(_get(flight, "date", p), p + "date", r"[0-9]{2}[A-Z]{3}", "a DDMMM date"),
        destination=_text(_get(flight, "destination", p), p + "destination", r"[A-Z]{3}",
                          "a 3-letter airport code"),
        travel_class=_text(_get(flight, "travel_class", p), p + "travel_class", r"[A-Z]",
                           "one capital letter"),
        category=_category_number(_get(flight, "category", p), p + "category"),
    )
    flight_categories = {
        str(k): _category_number(v, f"flight_categories.{k}")
        for k, v in _mapping(data.get("flight_categories", {}), "flight_categories").items()
    }
    max_mass = _number(_get(data, "max_mass_kg"), "max_mass_kg", positive=True)
    return CheckinConfig(
        max_mass_kg=max_mass,
        categories=MappingProxyType(categories),
        weight_in_bsm=MappingProxyType(weight_in_bsm),
        airline_prefix=_text(_get(data, "airline_prefix"), "airline_prefix", r"[0-9]{3}",
                             "a 3-digit IATA airline code in quotes (e.g. \"220\")"),
        station=_text(_get(data, "station"), "station", r"[A-Z]{3}", "a 3-letter airport code"),
        default_flight=default_flight,
        flight_categories=MappingProxyType(flight_categories),
    )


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
    BSMs carry the weight follows ``scenario`` (1..7).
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
