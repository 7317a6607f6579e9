"""One source of truth for the robot, its limits and the AOSTP problem definition.

The YAML files beside this module are loaded once into frozen dataclasses. Every number
the numerics use comes from here; a hash of the problem-relevant part identifies cached
solver builds and trajectory databases.
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import asdict, dataclass, field, fields, replace
from functools import lru_cache
from pathlib import Path
from typing import Any

import yaml

CONFIG_DIR = Path(__file__).resolve().parent

Vec3 = tuple[float, float, float]


class ConfigError(ValueError):
    """A configuration value is missing, of the wrong type or out of range."""


def _number(value: Any, name: str, *, positive: bool = False, nonneg: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ConfigError(f"config parameter '{name}' must be a number, got {value!r}")
    number = float(value)
    if not math.isfinite(number):
        raise ConfigError(f"config parameter '{name}' must be finite, got {value!r}")
    if positive and number <= 0.0:
        raise ConfigError(f"config parameter '{name}' must be > 0, got {value!r}")
    if nonneg and number < 0.0:
        raise ConfigError(f"config parameter '{name}' must be >= 0, got {value!r}")
    return number


def _integer(value: Any, name: str, *, minimum: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise ConfigError(f"config parameter '{name}' must be an integer, got {value!r}")
    if value < minimum:
        raise ConfigError(f"config parameter '{name}' must be >= {minimum}, got {value!r}")
    return value


def _vec3(value: Any, name: str, *, positive: bool = False, nonneg: bool = False) -> Vec3:
    if not isinstance(value, (list, tuple)) or len(value) != 3:
        raise ConfigError(f"config parameter '{name}' must be a list of 3 numbers, got {value!r}")
    a, b, c = (
        _number(v, f"{name}[{i}]", positive=positive, nonneg=nonneg) for i, v in enumerate(value)
    )
    return (a, b, c)


def _section(data: Any, name: str) -> dict[str, Any]:
    if not isinstance(data, dict):
        raise ConfigError(f"config section '{name}' must be a mapping, got {data!r}")
    return data


def _get(data: dict[str, Any], key: str, prefix: str) -> Any:
    if key not in data:
        raise ConfigError(f"config parameter '{prefix}{key}' is missing")
    return data[key]


@dataclass(frozen=True)
class InertiaTensor:
    """Inertia tensor about the centre of mass [kg m^2]."""

    xx: float
    xy: float
    xz: float
    yy: float
    yz: float
    zz: float


@dataclass(frozen=True)
class RobotParameters:
    """MANUTEC r3 parameters of Table 4.1 (SI units)."""

    a1: float
    a3: float
    a4: float
    I_A1: float
    I_A2: InertiaTensor
    I_A3: InertiaTensor
    m_G2: float
    m_G3: float
    s2: Vec3
    s3: Vec3
    I_R: Vec3
    rho: Vec3
    V: Vec3
    u_max: float
    g: float

    @property
    def tau_per_volt(self) -> Vec3:
        """rho_i V_i [N m / V]: u_i = tau_i / (rho_i V_i), (5.6)."""
        return (
            self.rho[0] * self.V[0],
            self.rho[1] * self.V[1],
            self.rho[2] * self.V[2],
        )


@dataclass(frozen=True)
class Limits:
    """Symmetric joint, velocity and torque limits (6.2)-(6.15)."""

    theta_max: Vec3
    thetadot_max: Vec3
    tau_max: Vec3


@dataclass(frozen=True)
class Nominal:
    """The fixed motion data of section 8.1."""

    theta_0: Vec3
    theta_f: Vec3
    t_1: float
    prior_mean: float
    prior_sigma: float


@dataclass(frozen=True)
class SolverSettings:
    """IPOPT settings."""

    tol: float
    acceptable_tol: float
    compl_inf_tol: float
    max_iter: int
    print_level: int
    linear_solver: str


@dataclass(frozen=True)
class ProblemSettings:
    """Discretisation and weights of the AOSTP NLP (chapter 7)."""

    intervals: int
    order: int
    k_t: float
    k_e: float
    alpha_tau: float
    distribution: str
    collocation_points: int
    check_points: int
    torque_margin: float
    beta_start: float
    beta_upper_bound: float
    quadrature_points: int
    screening_stride: int
    screening_band: float
    nominal: Nominal
    solver: SolverSettings = field(compare=False)

    @property
    def n_coefficients(self) -> int:
        """K = L + M - 1 coefficients per spline function."""
        return self.intervals + self.order - 1


_SPEED_ONLY = ("solver", "screening_stride", "screening_band")


@dataclass(frozen=True)
class AostpConfig:
    """Everything the numerics need, loaded from one folder of YAML files."""

    robot: RobotParameters
    limits: Limits
    problem: ProblemSettings

    def problem_hash(self) -> str:
        """SHA-256 over every value that changes a solution.

        Excluded: solver verbosity and iteration limits, and the row-screening knobs, which
        change how fast a solution is found, not which.
        """
        payload = {
            "robot": asdict(self.robot),
            "limits": asdict(self.limits),
            "problem": {
                f.name: getattr(self.problem, f.name)
                for f in fields(self.problem)
                if f.name not in _SPEED_ONLY
            },
            "solver_tol": [self.problem.solver.tol, self.problem.solver.linear_solver],
        }
        payload["problem"]["nominal"] = asdict(self.problem.nominal)
        text = json.dumps(payload, sort_keys=True, default=str)
        return hashlib.sha256(text.encode()).hexdigest()

    def codegen_hash(self) -> str:
        """SHA-256 over what the generated solver code depends on.

        Limits, weights, margins, the start beta and solver settings enter at solve time
        (bounds and parameters), so they do not invalidate a compiled solver.
        """
        p = self.problem
        payload = {
            "robot": asdict(self.robot),
            "spline": [p.intervals, p.order],
            "collocation_points": p.collocation_points,
            "quadrature_points": p.quadrature_points,
        }
        text = json.dumps(payload, sort_keys=True, default=str)
        return hashlib.sha256(text.encode()).hexdigest()

    def with_problem(self, **changes: Any) -> AostpConfig:
        """A copy with some problem settings replaced (e.g. ``k_t=0.99, k_e=0.01``)."""
        problem = replace(self.problem, **changes)
        _validate_problem(problem)
        return replace(self, problem=problem)

    def with_limits(self, **changes: Any) -> AostpConfig:
        """A copy with some limits replaced (e.g. ``tau_max=(500.0, 900.0, 300.0)``)."""
        limits = Limits(**{**asdict(self.limits), **changes})
        _vec3(limits.tau_max, "limits.tau_max", positive=True)
        return replace(self, limits=limits)


def _inertia(data: Any, name: str) -> InertiaTensor:
    data = _section(data, name)
    keys = ("xx", "xy", "xz", "yy", "yz", "zz")
    return InertiaTensor(*(_number(_get(data, k, f"{name}."), f"{name}.{k}") for k in keys))


def _load_robot(data: dict[str, Any]) -> RobotParameters:
    kin = _section(_get(data, "kinematics", "robot."), "robot.kinematics")
    links = _section(_get(data, "links", "robot."), "robot.links")
    motors = _section(_get(data, "motors", "robot."), "robot.motors")
    p = "robot.links."
    return RobotParameters(
        a1=_number(_get(kin, "a1", "robot.kinematics."), "robot.kinematics.a1"),
        a3=_number(_get(kin, "a3", "robot.kinematics."), "robot.kinematics.a3", positive=True),
        a4=_number(_get(kin, "a4", "robot.kinematics."), "robot.kinematics.a4", positive=True),
        I_A1=_number(_get(links, "I_A1", p), p + "I_A1", nonneg=True),
        I_A2=_inertia(_get(links, "I_A2", p), p + "I_A2"),
        I_A3=_inertia(_get(links, "I_A3", p), p + "I_A3"),
        m_G2=_number(_get(links, "m_G2", p), p + "m_G2", positive=True),
        m_G3=_number(_get(links, "m_G3", p), p + "m_G3", positive=True),
        s2=_vec3(_get(links, "s2", p), p + "s2"),
        s3=_vec3(_get(links, "s3", p), p + "s3"),
        I_R=_vec3(_get(motors, "I_R", "robot.motors."), "robot.motors.I_R", nonneg=True),
        rho=_vec3(_get(motors, "rho", "robot.motors."), "robot.motors.rho"),
        V=_vec3(_get(motors, "V", "robot.motors."), "robot.motors.V"),
        u_max=_number(
            _get(motors, "u_max", "robot.motors."), "robot.motors.u_max", positive=True
        ),
        g=_number(_get(data, "gravity", "robot."), "robot.gravity", nonneg=True),
    )


def _load_limits(data: dict[str, Any]) -> Limits:
    return Limits(
        theta_max=_vec3(_get(data, "theta_max", "limits."), "limits.theta_max", positive=True),
        thetadot_max=_vec3(
            _get(data, "thetadot_max", "limits."), "limits.thetadot_max", positive=True
        ),
        tau_max=_vec3(_get(data, "tau_max", "limits."), "limits.tau_max", positive=True),
    )


def _validate_problem(p: ProblemSettings) -> None:
    if abs(p.k_t + p.k_e - 1.0) > 1e-12 or not (0.0 <= p.k_t <= 1.0):
        raise ConfigError(
            f"config parameters 'problem.weights.k_t' and 'k_e' must lie in [0, 1] and sum "
            f"to 1, got k_t={p.k_t}, k_e={p.k_e}"
        )
    if not (0.0 < p.alpha_tau < 1.0):
        raise ConfigError(
            f"config parameter 'problem.chance.alpha_tau' must lie in (0, 1), got {p.alpha_tau}"
        )
    if p.distribution not in ("normal", "uniform"):
        raise ConfigError(
            "config parameter 'problem.chance.distribution' must be 'normal' or 'uniform', "
            f"got {p.distribution!r}"
        )
    if p.order != 5 or p.intervals < 2:
        raise ConfigError(
            "config parameters 'problem.spline.order' must be 5 and 'intervals' >= 2 "
            f"(the fixed-coefficient scheme (7.3)-(7.13) needs them), got {p.order}, {p.intervals}"
        )
    if not (0.0 <= p.torque_margin < 0.5):
        raise ConfigError(
            f"config parameter 'problem.torque_margin' must lie in [0, 0.5), got {p.torque_margin}"
        )


def _load_problem(data: dict[str, Any]) -> ProblemSettings:
    spline = _section(_get(data, "spline", "problem."), "problem.spline")
    weights = _section(_get(data, "weights", "problem."), "problem.weights")
    chance = _section(_get(data, "chance", "problem."), "problem.chance")
    nominal = _section(_get(data, "nominal", "problem."), "problem.nominal")
    solver = _section(_get(data, "solver", "problem."), "problem.solver")
    n = "problem.nominal."
    s = "problem.solver."
    problem = ProblemSettings(
        intervals=_integer(_get(spline, "intervals", "problem.spline."), "problem.spline.intervals",
                           minimum=1),
        order=_integer(_get(spline, "order", "problem.spline."), "problem.spline.order",
                       minimum=2),
        k_t=_number(_get(weights, "k_t", "problem.weights."), "problem.weights.k_t", nonneg=True),
        k_e=_number(_get(weights, "k_e", "problem.weights."), "problem.weights.k_e", nonneg=True),
        alpha_tau=_number(_get(chance, "alpha_tau", "problem.chance."),
                          "problem.chance.alpha_tau"),
        distribution=str(_get(chance, "distribution", "problem.chance.")),
        collocation_points=_integer(_get(data, "collocation_points", "problem."),
                                    "problem.collocation_points", minimum=10),
        check_points=_integer(_get(data, "check_points", "problem."), "problem.check_points",
                              minimum=100),
        torque_margin=_number(_get(data, "torque_margin", "problem."), "problem.torque_margin",
                              nonneg=True),
        beta_start=_number(_get(data, "beta_start", "problem."), "problem.beta_start",
                           positive=True),
        beta_upper_bound=_number(_get(data, "beta_upper_bound", "problem."),
                                 "problem.beta_upper_bound", positive=True),
        quadrature_points=_integer(_get(data, "quadrature_points", "problem."),
                                   "problem.quadrature_points", minimum=4),
        screening_stride=_integer(_get(data, "screening_stride", "problem."),
                                  "problem.screening_stride", minimum=1),
        screening_band=_number(_get(data, "screening_band", "problem."),
                               "problem.screening_band", nonneg=True),
        nominal=Nominal(
            theta_0=_vec3(_get(nominal, "theta_0", n), n + "theta_0"),
            theta_f=_vec3(_get(nominal, "theta_f", n), n + "theta_f"),
            t_1=_number(_get(nominal, "t_1", n), n + "t_1", positive=True),
            prior_mean=_number(_get(nominal, "prior_mean", n), n + "prior_mean", nonneg=True),
            prior_sigma=_number(_get(nominal, "prior_sigma", n), n + "prior_sigma", nonneg=True),
        ),
        solver=SolverSettings(
            tol=_number(_get(solver, "tol", s), s + "tol", positive=True),
            acceptable_tol=_number(_get(solver, "acceptable_tol", s), s + "acceptable_tol",
                                   positive=True),
            compl_inf_tol=_number(_get(solver, "compl_inf_tol", s), s + "compl_inf_tol",
                                  positive=True),
            max_iter=_integer(_get(solver, "max_iter", s), s + "max_iter", minimum=1),
            print_level=_integer(_get(solver, "print_level", s), s + "print_level", minimum=0),
            linear_solver=str(_get(solver, "linear_solver", s)),
        ),
    )
    _validate_problem(problem)
    return problem


def _read_yaml(path: Path) -> dict[str, Any]:
    try:
        with path.open(encoding="utf-8") as handle:
            data = yaml.safe_load(handle)
    except FileNotFoundError as exc:
        raise ConfigError(f"config file {path} is missing") from exc
    except yaml.YAMLError as exc:
        raise ConfigError(f"config file {path} is not valid YAML: {exc}") from exc
    return _section(data, path.name)


def load_config(directory: Path | str | None = None) -> AostpConfig:
    """Load ``robot.yaml``, ``limits.yaml`` and ``problem.yaml`` from ``directory``.

    Raises :class:`ConfigError` naming the offending parameter on bad input.
    """
    folder = Path(directory) if directory is not None else CONFIG_DIR
    return AostpConfig(
        robot=_load_robot(_read_yaml(folder / "robot.yaml")),
        limits=_load_limits(_read_yaml(folder / "limits.yaml")),
        problem=_load_problem(_read_yaml(folder / "problem.yaml")),
    )


@lru_cache(maxsize=1)
def default_config() -> AostpConfig:
    """The version-controlled default configuration (cached)."""
    return load_config(CONFIG_DIR)
