"""The checks of a PlanTrajectory request, one small function per field or group (no ROS).

Each check returns "" when the field is acceptable, else the refusal's reason naming the field
(the service answers success=false with it). :func:`check_request` runs them in the order of
the .srv fields and returns the parsed values (:class:`CheckedRequest`) or the first reason.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from aostp_common.scenarios import SCENARIO_TEXT, SCENARIOS
from aostp_planner.config import AostpConfig
from aostp_planner.errors import InputError
from aostp_planner.inputs import LookupQuery, ServiceLimits, finite, vec3
from aostp_planner.mass_model import MassModel, equal_interval_normal
from aostp_planner.solve import validate_target

Vec3 = tuple[float, float, float]
_SAME_RAD = 1e-9  # rad: a request angle this close to a database's value is that value
_SAME_KG = 1e-9   # kg: the same for fixed masses


@dataclass(frozen=True)
class PlanRequest:
    """The fields of a PlanTrajectory request, as received (unchecked; units as in the .srv:
    kg, rad, rad/s, s, 1/s^2)."""

    scenario: Any
    stage: Any
    mass_mean_kg: Any
    mass_stddev_kg: Any
    distribution: Any
    target_joint_angles: Any
    start_time_s: Any
    start_state_theta: Any
    start_state_thetadot: Any
    start_path_parameter: Any
    start_beta: Any

    @property
    def stage_number(self) -> int:
        """The stage to report on a refusal (0 when the field is not an int)."""
        return int(self.stage) if isinstance(self.stage, int) else 0


@dataclass(frozen=True)
class CheckedRequest:
    """A request whose fields passed their checks: the mass model, the target (None: the
    nominal one) and the start (stage 0: ``theta0`` or None for the nominal start; stage 1:
    ``theta``, ``thetadot``)."""

    stage: int
    mass: MassModel
    target: Vec3 | None
    start_time_s: float
    theta0: Vec3 | None = None
    theta: Vec3 | None = None
    thetadot: Vec3 | None = None
    start_path_parameter: float = 0.0
    start_beta: float = 0.0


def check_scenario(req: PlanRequest) -> str:
    return "" if req.scenario in tuple(SCENARIOS) else \
        f"scenario must be {SCENARIO_TEXT}, got {req.scenario}"


def check_stage(req: PlanRequest) -> str:
    return "" if req.stage in (0, 1) else \
        f"stage must be 0 (STAGE_0) or 1 (STAGE_1), got {req.stage}"


def check_mass_mean(req: PlanRequest, lim: ServiceLimits) -> str:
    v = req.mass_mean_kg
    return "" if finite(v) and 0.0 <= v <= lim.max_mass_kg else \
        f"mass_mean_kg must be finite in [0, {lim.max_mass_kg:g}] kg, got {v}"


def check_mass_stddev(req: PlanRequest, lim: ServiceLimits) -> str:
    v = req.mass_stddev_kg
    return "" if finite(v) and 0.0 <= v <= lim.max_flight_sigma_kg else \
        f"mass_stddev_kg must be finite in [0, {lim.max_flight_sigma_kg:g}] kg, got {v}"


def check_distribution(req: PlanRequest) -> str:
    return "" if req.distribution in (0, 1) else \
        f"distribution must be 0 (NORMAL) or 1 (UNIFORM), got {req.distribution}"


def check_target(req: PlanRequest, config: AostpConfig) -> tuple[Vec3 | None, str]:
    """(target or None for the nominal one, reason)."""
    if not len(req.target_joint_angles):
        return None, ""
    target = vec3(req.target_joint_angles)
    if target is None:
        return None, ("target_joint_angles must be empty or 3 finite angles [rad], got "
                      f"{list(req.target_joint_angles)}")
    try:
        validate_target(target, config)
    except InputError as exc:
        return None, f"target_joint_angles: {exc}"
    return target, ""


def check_start_time(req: PlanRequest) -> str:
    v = req.start_time_s
    return "" if finite(v) and v >= 0.0 else f"start_time_s must be finite and >= 0 s, got {v}"


def check_stage0_start(req: PlanRequest) -> tuple[Vec3 | None, str]:
    """Stage 0 starts from rest: (theta0 or None for the nominal start, reason)."""
    theta0 = None
    if len(req.start_state_theta):
        theta0 = vec3(req.start_state_theta)
        if theta0 is None:
            return None, "start_state_theta must be empty or 3 finite angles at stage 0"
    thetadot = req.start_state_thetadot
    if len(thetadot) and (vec3(thetadot) is None or any(thetadot)):
        return None, "stage 0 starts from rest: start_state_thetadot must be empty or zero"
    if req.start_path_parameter != 0.0:
        return None, f"start_path_parameter must be 0 at stage 0, got {req.start_path_parameter}"
    return theta0, ""


def check_stage1_start(req: PlanRequest) -> tuple[tuple[Vec3, Vec3] | None, str]:
    """Stage 1 starts in motion: ((theta, thetadot), reason)."""
    theta, thetadot = vec3(req.start_state_theta), vec3(req.start_state_thetadot)
    if theta is None or thetadot is None:
        return None, ("stage 1 needs start_state_theta and start_state_thetadot, 3 finite "
                      "values each")
    s = req.start_path_parameter
    if not (finite(s) and 0.0 < s < 1.0):
        return None, f"start_path_parameter must lie in (0, 1) at stage 1, got {s}"
    if not (finite(req.start_beta) and req.start_beta > 0.0):
        return None, f"start_beta must be finite and > 0 1/s^2, got {req.start_beta}"
    return (theta, thetadot), ""


def check_request(req: PlanRequest, config: AostpConfig, limits: ServiceLimits
                  ) -> CheckedRequest | str:
    """Every field checked in order: the parsed request, or the first refusal reason."""
    why = (check_scenario(req) or check_stage(req) or check_mass_mean(req, limits)
           or check_mass_stddev(req, limits) or check_distribution(req))
    if why:
        return why
    target, why = check_target(req, config)
    why = why or check_start_time(req)
    if why:
        return why
    mass = MassModel(float(req.mass_mean_kg), float(req.mass_stddev_kg),
                     "uniform" if req.distribution == 1 else "normal",
                     config.problem.alpha_tau)
    if req.stage == 0:
        theta0, why = check_stage0_start(req)
        return why or CheckedRequest(0, mass, target, float(req.start_time_s), theta0=theta0)
    start, why = check_stage1_start(req)
    if why:
        return why
    return CheckedRequest(1, mass, target, float(req.start_time_s), theta=start[0],
                          thetadot=start[1], start_path_parameter=float(req.start_path_parameter),
                          start_beta=float(req.start_beta))


def database_query(db: Any, name: str, mass: MassModel, target: Vec3 | None,
                   theta0: Vec3 | None, theta_f_nominal: Vec3, distribution: str
                   ) -> LookupQuery | str:
    """The query of a stage-0 request to database ``db`` (called ``name`` in the prose), or
    why the database does not describe it (its ``spec``: stage, axes, fixed values; the
    problem's mass ``distribution``).

    Components that are neither an axis nor fixed must take the value the database was
    built with: the nominal target theta_f [rad], the nominal start theta_0 [rad].

    A uniform ``mass`` (sigma > 0) in a database of normal distributions is queried at the
    normal with the same chance interval (:func:`aostp_planner.mass_model.
    equal_interval_normal`: the same robust constraints, the objective differs by the
    variance term); the caller verifies the answer on the uniform's interval and carries it
    with the uniform's mass model (:func:`aostp_planner.uniform_route.as_uniform`).
    """
    spec = db.spec
    if mass.sigma > 0.0 and mass.distribution == "uniform" and distribution == "normal":
        mass = equal_interval_normal(mass)
    if spec.stage != 0:
        return f"{name} is a stage-1 database: stage-0 request solved online"
    if theta0 is not None and not np.allclose(theta0, db.start_state().theta, rtol=0.0,
                                              atol=_SAME_RAD):
        return f"start_state_theta differs from the start of {name}: solved online"
    theta_f = target or theta_f_nominal
    request = {"mass_mean": mass.mean, "mass_sigma": mass.sigma,
               **{f"theta_f{i + 1}": float(v) for i, v in enumerate(theta_f)}}
    if mass.sigma == 0.0:
        request["mass"] = mass.mean
    names = set(spec.axis_names) | {k for k, _ in spec.fixed}
    if "mass" in names and mass.sigma != 0.0:
        return (f"{name} holds known masses (mass_stddev_kg 0), got mass_stddev_kg "
                f"{mass.sigma:g} kg: solved online")
    if "mass" not in names and mass.sigma > 0.0 and mass.distribution != distribution:
        return (f"{name} holds {distribution} mass distributions, got "
                f"{mass.distribution}: solved online")
    for key, value in spec.fixed:
        if abs(request[key] - value) > _SAME_KG:
            return (f"{key} = {request[key]:g} differs from the fixed {value:g} of {name}: "
                    "solved online")
    for i, value in enumerate(theta_f):
        key = f"theta_f{i + 1}"
        if key not in names and abs(value - theta_f_nominal[i]) > _SAME_RAD:
            return f"{name} holds the nominal target only ({key} differs): solved online"
    return LookupQuery(**{key: request[key] for key in spec.axis_names})
