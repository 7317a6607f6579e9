"""Typed loader for ``estimator.yaml``: sensor model, mass estimator, flight statistics and
the estimator node's parameter defaults.

Built on the project's one schema (:mod:`aostp_common.config_schema`): every field carries its
unit and range, and every error is one ``aostp_common.config_schema.ConfigError`` naming the
file and the key path (e.g. ``estimator.mass_estimator.filter.window_samples``). t_1 and the
category prior come from ``aostp_common/config/cell_constants.yaml``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from aostp_common.config_schema import (
    NONNEGATIVE,
    POSITIVE,
    CellConstants,
    Invalid,
    Range,
    at_least,
    build,
    load,
    setting,
)

__all__ = ["CONFIG_FILE", "EstimatorConfig", "EstimatorNodeConfig",
           "FlightStatisticsConfig", "MassEstimatorConfig", "SensorConfig",
           "default_estimator_config", "load_estimator_config", "parse_config"]

CONFIG_FILE = Path(__file__).resolve().parent / "estimator.yaml"

Vec3 = tuple[float, float, float]


def _check_window(window: int, poly_order: int, key: str = "window_samples") -> None:
    if window % 2 == 0:
        raise Invalid(key, f"must be odd, got {window}")
    if poly_order >= window:
        raise Invalid(key, f"must be > poly_order ({poly_order}), got {window}")


@dataclass(frozen=True)
class SensorConfig:
    """Sensor model of the simulated robot: encoder step [rad], tacho noise [rad/s],
    actuator torque noise [N m] (standard deviations of white Gaussian noise)."""

    encoder_resolution: Vec3 = setting("rad", NONNEGATIVE)
    velocity_noise_std: Vec3 = setting("rad/s", NONNEGATIVE)
    torque_noise_std: Vec3 = setting("N m", NONNEGATIVE)


@dataclass(frozen=True)
class MassEstimatorConfig:
    """Settings of :class:`aostp_estimator.mass_estimator.PayloadMassEstimator`."""

    t_1: float = setting("s", shared="t_1_s")
    prior_mean: float = setting("kg", key="prior.mean", shared="prior_mean_kg")
    prior_sigma: float = setting("kg", key="prior.sigma", shared="prior_sigma_kg")
    use_prior_in_estimate: bool = setting(key="prior.use_in_estimate")
    window_samples: int = setting("", at_least(3), key="filter.window_samples")
    poly_order: int = setting("", Range(1, 4), key="filter.poly_order")
    torque_hold: str = setting(key="filter.torque_hold", choices=("zoh", "sample"))
    instrument: str = setting(key="filter.instrument", choices=("model", "none"))
    velocity_std: Vec3 = setting("rad/s", NONNEGATIVE, key="noise.velocity_std")
    torque_std: Vec3 = setting("N m", POSITIVE, key="noise.torque_std")
    standard_error_method: str = setting(key="standard_error.method",
                                         choices=("ma", "hac", "rls"))
    hac_lags: int = setting("", NONNEGATIVE, key="standard_error.hac_lags")  # 0: 2 x window
    min_equations: int = setting("", at_least(2), key="validity.min_equations")
    max_standard_error: float = setting("kg", POSITIVE, key="validity.max_standard_error")
    max_abs_input: float = setting("", POSITIVE, key="validity.max_abs_input")
    mass_range: tuple[float, float] = setting("kg", key="validity.mass_range")

    def check_config(self) -> None:
        _check_window(self.window_samples, self.poly_order)
        if not self.mass_range[0] < self.mass_range[1]:
            raise Invalid("mass_range", f"must be [low, high] with low < high, got "
                          f"{list(self.mass_range)}")


@dataclass(frozen=True)
class FlightStatisticsConfig:
    """Settings of :class:`aostp_estimator.flight_statistics.FlightStatistics` [kg]."""

    prior_mean: float = setting("kg", shared="prior_mean_kg")
    prior_sigma: float = setting("kg", shared="prior_sigma_kg")
    min_samples: int = setting("", at_least(2))
    change_threshold: float = setting("kg", NONNEGATIVE)
    max_weight: float = setting("kg", shared="flight_weight_max_kg")

    def check_config(self) -> None:
        if self.prior_mean > self.max_weight:
            raise Invalid("max_weight", f"must be >= the category prior mean "
                          f"{self.prior_mean:g} kg, got {self.max_weight:g}")


@dataclass(frozen=True)
class EstimatorNodeConfig:
    """Defaults of the ROS parameters of :mod:`aostp_estimator.estimator_node` (its input is
    the controller's /r3/joint_states, 250 Hz by default)."""

    delta_s: float = setting("s", Range(0.0, 1.0))
    window_samples: int = setting("", Range(3, 1001))


@dataclass(frozen=True)
class EstimatorConfig:
    """All of ``estimator.yaml``."""

    sensors: SensorConfig = setting()
    mass_estimator: MassEstimatorConfig = setting()
    flight_statistics: FlightStatisticsConfig = setting()
    node: EstimatorNodeConfig = setting()

    def check_config(self) -> None:
        _check_window(self.node.window_samples, self.mass_estimator.poly_order,
                      "node.window_samples")
        if self.node.delta_s >= self.mass_estimator.t_1:
            raise Invalid("node.delta_s", f"must be < t_1 = {self.mass_estimator.t_1} s, got "
                          f"{self.node.delta_s}")


def parse_config(data: Any, *, source: Path | str | None = None,
                 constants: CellConstants | None = None) -> EstimatorConfig:
    """Validate a parsed ``estimator.yaml`` mapping into typed settings."""
    return build(EstimatorConfig, data, root="estimator", source=source, constants=constants)


def load_estimator_config(path: Path | str | None = None,
                          constants: CellConstants | None = None) -> EstimatorConfig:
    """Load ``estimator.yaml`` (default: the packaged file)."""
    return load(EstimatorConfig, Path(path) if path is not None else CONFIG_FILE,
                root="estimator", constants=constants)


def default_estimator_config() -> EstimatorConfig:
    """The packaged ``estimator.yaml``, parsed."""
    return load_estimator_config()
