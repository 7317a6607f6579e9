"""Typed values the planner service takes in (no ROS): acceptance limits, a BSM, a mass
estimate, the flight distribution and a database lookup query.

The node converts messages into these (:mod:`aostp_planner.conversions`); the service never
sees a message or a dict with string keys.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, NamedTuple

from aostp_common.config_schema import cell_constants
from aostp_common.verdicts import Cause


@dataclass(frozen=True)
class ServiceLimits:
    """Input acceptance limits [kg]; outside them an input is refused with a reason."""

    # the cell's payload limit (heavier: manual handling), cell_constants.yaml max_mass_kg
    max_mass_kg: float = field(default_factory=lambda: cell_constants().max_mass_kg)
    max_flight_sigma_kg: float = 5.0     # flight statistics / robust planning
    max_standard_error_kg: float = 0.5   # a mass estimate with a larger standard error is useless
    min_standard_error_kg: float = 0.02  # estimates are planned with at least this sigma
    solve_time_limit_s: float = 10.0     # wall-time limit of each online IPOPT run [s]
    # mixed flight: running flight statistics describe an unweighed bag from this many
    # weighed check-ins on (fewer: nothing is known, theta_0R and the estimate at t_1)
    min_flight_bags: int = 10


def finite(value: Any) -> bool:
    """A real number (not bool) that is finite."""
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def vec3(values: Any) -> tuple[float, float, float] | None:
    """Three finite floats, or None."""
    try:
        out = tuple(float(v) for v in values)
    except (TypeError, ValueError):
        return None
    if len(out) != 3 or not all(math.isfinite(v) for v in out):
        return None
    return out  # type: ignore[return-value]


@dataclass(frozen=True)
class BsmInput:
    """One BaggageSourceMessage as the planner uses it (weight [kg] as sent, unchecked)."""

    tag_number: str
    valid: bool = True
    weight_known: bool = False
    weight_kg: Any = None
    category: int = 0
    reject_reason: str = ""

    @classmethod
    def from_fields(cls, fields: Mapping[str, Any]) -> BsmInput:
        """From a mapping with the message's field names (missing fields: the defaults)."""
        return cls(tag_number=str(fields.get("tag_number", "")),
                   valid=bool(fields.get("valid", True)),
                   weight_known=bool(fields.get("weight_known", False)),
                   weight_kg=fields.get("weight_kg"),
                   category=int(fields.get("category", 0) or 0),
                   reject_reason=str(fields.get("reject_reason") or ""))


@dataclass(frozen=True)
class MassEstimateInput:
    """The estimator's mass estimate of one bag at t_1, values as sent (checked by the service).

    ``late``: stamped after t_0 + t_1 (the node knows t_0); ``tag_number`` None: the bag in
    hand. An estimate that never came is ``MassEstimateInput()`` (no mean: not usable).
    """

    mean_kg: Any = None
    standard_error_kg: Any = None
    valid: bool = True
    late: bool = False
    tag_number: str | None = None


def check_estimate(tag: str, mean: Any, standard_error: Any, valid: bool, late: bool,
                   estimate_tag: str | None, limits: ServiceLimits, t_1: float
                   ) -> tuple[Cause, str]:
    """(cause, why) of a mass estimate [kg] for the bag ``tag``: (NONE, "") if usable;
    INPUT_LATE for a usable estimate stamped after t_0 + ``t_1`` [s], INPUT_REJECTED for one
    that fails a check (the checks come first)."""
    rejected = Cause.INPUT_REJECTED
    if estimate_tag is not None and estimate_tag != tag:
        return rejected, f"estimate for tag {estimate_tag!r}, not the bag in hand {tag!r}"
    if not valid:
        return rejected, "estimator reported no valid estimate"
    if not finite(mean):
        return rejected, f"estimate mean {mean!r} kg is not finite"
    if mean < 0.0 or mean > limits.max_mass_kg:
        return rejected, f"estimate mean {mean:g} kg outside [0, {limits.max_mass_kg:g}]"
    if not finite(standard_error):
        return rejected, f"standard error {standard_error!r} kg is not finite"
    if standard_error < 0.0:
        return rejected, f"standard error {standard_error:g} kg is negative"
    if standard_error > limits.max_standard_error_kg:
        return rejected, (f"standard error {standard_error:g} kg above "
                          f"{limits.max_standard_error_kg:g} kg (huge)")
    if late:
        return Cause.INPUT_LATE, f"estimate arrived after t_0 + t_1 = t_0 + {t_1:g} s (late)"
    return Cause.NONE, ""


class FlightDistribution(NamedTuple):
    """The flight's mass distribution in force: mean and standard deviation [kg], the number of
    bags it stands for and where it comes from (``category_prior`` before any statistics)."""

    mean: float
    std: float
    n: int
    source: str


@dataclass(frozen=True)
class LookupQuery:
    """A database query p_E: values of the database's axes [kg, rad] (grids.yaml names; unset
    components are not part of the query, a database takes its fixed values for them)."""

    mass: float | None = None
    mass_mean: float | None = None
    mass_sigma: float | None = None
    theta_f1: float | None = None
    theta_f2: float | None = None
    theta_f3: float | None = None

    @classmethod
    def known_mass(cls, kg: float) -> LookupQuery:
        """A known mass (database 2)."""
        return cls(mass=kg)

    @classmethod
    def distribution(cls, mean: float, sigma: float) -> LookupQuery:
        """A mass distribution (databases 4 and 5)."""
        return cls(mass_mean=mean, mass_sigma=sigma)

    @classmethod
    def target(cls, theta_f: tuple[float, float, float]) -> LookupQuery:
        """An end point in joint angles (databases 6 and 7)."""
        return cls(theta_f1=theta_f[0], theta_f2=theta_f[1], theta_f3=theta_f[2])

    def values(self) -> dict[str, float]:
        """The query as ``TrajectoryDatabase.lookup`` takes it: axis name -> value."""
        return {name: value for name, value in (
            ("mass", self.mass), ("mass_mean", self.mass_mean), ("mass_sigma", self.mass_sigma),
            ("theta_f1", self.theta_f1), ("theta_f2", self.theta_f2),
            ("theta_f3", self.theta_f3)) if value is not None}
