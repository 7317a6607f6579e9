"""Typed loader for ``estimator.yaml``: sensor model, mass estimator, flight statistics.

Every error names the offending parameter (e.g. ``mass_estimator.filter.window_samples``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

CONFIG_FILE = Path(__file__).resolve().parent / "estimator.yaml"

Vec3 = tuple[float, float, float]


class EstimatorConfigError(ValueError):
    """A parameter of ``estimator.yaml`` is missing, of the wrong type or out of range."""


def _get(data: dict[str, Any], key: str, prefix: str) -> Any:
    if key not in data:
        raise EstimatorConfigError(f"config parameter '{prefix}{key}' is missing")
    return data[key]


def _section(data: dict[str, Any], key: str, prefix: str) -> dict[str, Any]:
    value = _get(data, key, prefix)
    if not isinstance(value, dict):
        raise EstimatorConfigError(
            f"config section '{prefix}{key}' must be a mapping, got {value!r}")
    return value


def _number(value: Any, name: str, *, positive: bool = False, nonneg: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise EstimatorConfigError(f"config parameter '{name}' must be a number, got {value!r}")
    number = float(value)
    if not math.isfinite(number):
        raise EstimatorConfigError(f"config parameter '{name}' must be finite, got {value!r}")
    if positive and number <= 0.0:
        raise EstimatorConfigError(f"config parameter '{name}' must be > 0, got {value!r}")
    if nonneg and number < 0.0:
        raise EstimatorConfigError(f"config parameter '{name}' must be >= 0, got {value!r}")
    return number


def _integer(value: Any, name: str, *, minimum: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise EstimatorConfigError(f"config parameter '{name}' must be an integer, got {value!r}")
    if value < minimum:
        raise EstimatorConfigError(f"config parameter '{name}' must be >= {minimum}, got {value!r}")
    return value


def _boolean(value: Any, name: str) -> bool:
    if not isinstance(value, bool):
        raise EstimatorConfigError(
            f"config parameter '{name}' must be true or false, got {value!r}")
    return value


def _choice(value: Any, name: str, options: tuple[str, ...]) -> str:
    if value not in options:
        raise EstimatorConfigError(
            f"config parameter '{name}' must be one of {', '.join(options)}, got {value!r}")
    return str(value)


def _vec3(value: Any, name: str, *, positive: bool = False, nonneg: bool = False) -> Vec3:
    if not isinstance(value, (list, tuple)) or len(value) != 3:
        raise EstimatorConfigError(
            f"config parameter '{name}' must be a list of 3 numbers, got {value!r}")
    a, b, c = (_number(v, f"{name}[{i}]", positive=positive, nonneg=nonneg)
               for i, v in enumerate(value))
    return (a, b, c)


def _range(value: Any, name: str) -> tuple[float, float]:
    if not isinstance(value, (list, tuple)) or len(value) != 2:
        raise EstimatorConfigError(
            f"config parameter '{name}' must be a list [low, high], got {value!r}")
    low, high = (_number(v, f"{name}[{i}]") for i, v in enumerate(value))
    if not low < high:
        raise EstimatorConfigError(f"config parameter '{name}' must have low < high, got {value!r}")
    return (low, high)


@dataclass(frozen=True)
class SensorConfig:
    """Sensor model of the simulated robot: encoder step [rad], tacho noise [rad/s],
    actuator torque noise [N m] (standard deviations of white Gaussian noise)."""

    encoder_resolution: Vec3
    velocity_noise_std: Vec3
    torque_noise_std: Vec3


@dataclass(frozen=True)
class MassEstimatorConfig:
    """Settings of :class:`aostp_estimator.mass_estimator.PayloadMassEstimator`."""

    t_1: float                      # s
    prior_mean: float               # kg
    prior_sigma: float              # kg
    use_prior_in_estimate: bool
    window_samples: int
    poly_order: int
    torque_hold: str                # "zoh" | "sample"
    instrument: str                 # "model" | "none"
    velocity_std: Vec3              # rad/s
    torque_std: Vec3                # N m
    standard_error_method: str      # "hac" | "rls"
    hac_lags: int                   # 0 = window_samples
    min_equations: int
    max_standard_error: float       # kg
    max_abs_input: float
    mass_range: tuple[float, float]  # kg


@dataclass(frozen=True)
class FlightStatisticsConfig:
    """Settings of :class:`aostp_estimator.flight_statistics.FlightStatistics` [kg]."""

    prior_mean: float
    prior_sigma: float
    min_samples: int
    change_threshold: float
    max_weight: float


@dataclass(frozen=True)
class EstimatorConfig:
    """All of ``estimator.yaml``."""

    sensors: SensorConfig
    mass_estimator: MassEstimatorConfig
    flight_statistics: FlightStatisticsConfig


def _load_sensors(data: dict[str, Any], s: str) -> SensorConfig:
    return SensorConfig(
        encoder_resolution=_vec3(_get(data, "encoder_resolution", s), s + "encoder_resolution",
                                 nonneg=True),
        velocity_noise_std=_vec3(_get(data, "velocity_noise_std", s), s + "velocity_noise_std",
                                 nonneg=True),
        torque_noise_std=_vec3(_get(data, "torque_noise_std", s), s + "torque_noise_std",
                               nonneg=True),
    )


def _load_mass_estimator(data: dict[str, Any], s: str) -> MassEstimatorConfig:
    prior = _section(data, "prior", s)
    sp = s + "prior."
    filt = _section(data, "filter", s)
    sf = s + "filter."
    noise = _section(data, "noise", s)
    sn = s + "noise."
    se = _section(data, "standard_error", s)
    ss = s + "standard_error."
    val = _section(data, "validity", s)
    sv = s + "validity."
    window = _integer(_get(filt, "window_samples", sf), sf + "window_samples", minimum=3)
    if window % 2 == 0:
        raise EstimatorConfigError(
            f"config parameter '{sf}window_samples' must be odd, got {window}")
    order = _integer(_get(filt, "poly_order", sf), sf + "poly_order", minimum=1)
    if order > 4 or order >= window:
        raise EstimatorConfigError(
            f"config parameter '{sf}poly_order' must be in 1..4 and < window_samples, got {order}")
    return MassEstimatorConfig(
        t_1=_number(_get(data, "t_1", s), s + "t_1", positive=True),
        prior_mean=_number(_get(prior, "mean", sp), sp + "mean", nonneg=True),
        prior_sigma=_number(_get(prior, "sigma", sp), sp + "sigma", positive=True),
        use_prior_in_estimate=_boolean(_get(prior, "use_in_estimate", sp),
                                       sp + "use_in_estimate"),
        window_samples=window,
        poly_order=order,
        torque_hold=_choice(_get(filt, "torque_hold", sf), sf + "torque_hold", ("zoh", "sample")),
        instrument=_choice(_get(filt, "instrument", sf), sf + "instrument", ("model", "none")),
        velocity_std=_vec3(_get(noise, "velocity_std", sn), sn + "velocity_std", nonneg=True),
        torque_std=_vec3(_get(noise, "torque_std", sn), sn + "torque_std", positive=True),
        standard_error_method=_choice(_get(se, "method", ss), ss + "method", ("ma", "hac", "rls")),
        hac_lags=_integer(_get(se, "hac_lags", ss), ss + "hac_lags", minimum=0),
        min_equations=_integer(_get(val, "min_equations", sv), sv + "min_equations", minimum=2),
        max_standard_error=_number(_get(val, "max_standard_error", sv),
                                   sv + "max_standard_error", positive=True),
        max_abs_input=_number(_get(val, "max_abs_input", sv), sv + "max_abs_input",
                              positive=True),
        mass_range=_range(_get(val, "mass_range", sv), sv + "mass_range"),
    )


def _load_flight_statistics(data: dict[str, Any], s: str) -> FlightStatisticsConfig:
    cfg = FlightStatisticsConfig(
        prior_mean=_number(_get(data, "prior_mean", s), s + "prior_mean", positive=True),
        prior_sigma=_number(_get(data, "prior_sigma", s), s + "prior_sigma", nonneg=True),
        min_samples=_integer(_get(data, "min_samples", s), s + "min_samples", minimum=2),
        change_threshold=_number(_get(data, "change_threshold", s), s + "change_threshold",
                                 nonneg=True),
        max_weight=_number(_get(data, "max_weight", s), s + "max_weight", positive=True),
    )
    if cfg.prior_mean > cfg.max_weight:
        raise EstimatorConfigError(
            f"config parameter '{s}prior_mean' must be <= {s}max_weight, got {cfg.prior_mean}")
    return cfg


def parse_config(data: Any) -> EstimatorConfig:
    """Validate a parsed ``estimator.yaml`` mapping into typed settings."""
    if not isinstance(data, dict):
        raise EstimatorConfigError(f"config file must be a mapping, got {data!r}")
    return EstimatorConfig(
        sensors=_load_sensors(_section(data, "sensors", ""), "sensors."),
        mass_estimator=_load_mass_estimator(_section(data, "mass_estimator", ""),
                                            "mass_estimator."),
        flight_statistics=_load_flight_statistics(_section(data, "flight_statistics", ""),
                                                  "flight_statistics."),
    )


def load_estimator_config(path: Path | str | None = None) -> EstimatorConfig:
    """Load ``estimator.yaml`` (default: the packaged file)."""
    file = Path(path) if path is not None else CONFIG_FILE
    try:
        with file.open(encoding="utf-8") as handle:
            data = yaml.safe_load(handle)
    except FileNotFoundError as exc:
        raise EstimatorConfigError(f"config file {file} is missing") from exc
    except yaml.YAMLError as exc:
        raise EstimatorConfigError(f"config file {file} is not valid YAML: {exc}") from exc
    return parse_config(data)


def default_estimator_config() -> EstimatorConfig:
    """The packaged ``estimator.yaml``, parsed."""
    return load_estimator_config()
