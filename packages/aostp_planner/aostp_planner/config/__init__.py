"""One source of truth for the robot, its limits and the AOSTP problem definition.

The YAML files beside this module are loaded once into frozen dataclasses through the
project's one schema (:mod:`aostp_common.config_schema`: unit and range of every field in its
metadata, one :class:`ConfigError` naming file, key path and the expected unit/range). The
constants the cell shares (t_1, the category prior, u_max, alpha) come from
``aostp_common/config/cell_constants.yaml``. Every number the numerics use comes from here; a
hash of the problem-relevant part identifies cached solver builds and trajectory databases
(computed over the loaded values, so where a value is written does not change it).
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass, fields, replace
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING, Any

from aostp_common.config_schema import (
    NONNEGATIVE,
    POSITIVE,
    CellConstants,
    ConfigError,
    Invalid,
    Range,
    at_least,
    check_instance,
    load,
    setting,
)

if TYPE_CHECKING:
    from aostp_planner.mass_model import MassModel

__all__ = ["CONFIG_DIR", "AostpConfig", "ConfigError", "InertiaTensor", "Limits", "Nominal",
           "ProblemSettings", "RobotParameters", "SolverSettings", "TimeOptimalSettings",
           "default_config",
           "load_config"]

CONFIG_DIR = Path(__file__).resolve().parent

Vec3 = tuple[float, float, float]


KGM2 = "kg m^2"


@dataclass(frozen=True)
class InertiaTensor:
    """Inertia tensor about the centre of mass [kg m^2]."""

    xx: float = setting(KGM2)
    xy: float = setting(KGM2)
    xz: float = setting(KGM2)
    yy: float = setting(KGM2)
    yz: float = setting(KGM2)
    zz: float = setting(KGM2)


@dataclass(frozen=True)
class RobotParameters:
    """MANUTEC r3 parameters of Table 4.1 (SI units), from ``robot.yaml``."""

    a1: float = setting("m", key="kinematics.a1")
    a3: float = setting("m", POSITIVE, key="kinematics.a3")
    a4: float = setting("m", POSITIVE, key="kinematics.a4")
    I_A1: float = setting(KGM2, NONNEGATIVE, key="links.I_A1")
    I_A2: InertiaTensor = setting(KGM2, key="links.I_A2")
    I_A3: InertiaTensor = setting(KGM2, key="links.I_A3")
    m_G2: float = setting("kg", POSITIVE, key="links.m_G2")
    m_G3: float = setting("kg", POSITIVE, key="links.m_G3")
    s2: Vec3 = setting("m", key="links.s2")
    s3: Vec3 = setting("m", key="links.s3")
    I_R: Vec3 = setting(KGM2, NONNEGATIVE, key="motors.I_R")
    rho: Vec3 = setting("1", key="motors.rho")
    V: Vec3 = setting("N m/V", key="motors.V")
    u_max: float = setting("V", key="motors.u_max", shared="u_max_v")
    g: float = setting("m/s^2", NONNEGATIVE, key="gravity")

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
    """Symmetric joint, velocity and torque limits (6.2)-(6.15), from ``limits.yaml``."""

    theta_max: Vec3 = setting("rad", POSITIVE)
    thetadot_max: Vec3 = setting("rad/s", POSITIVE)
    tau_max: Vec3 = setting("N m", POSITIVE)


@dataclass(frozen=True)
class Nominal:
    """The fixed motion data of section 8.1 (t_1 and the prior: cell_constants.yaml)."""

    theta_0: Vec3 = setting("rad")
    theta_f: Vec3 = setting("rad")
    t_1: float = setting("s", key="t_1", shared="t_1_s")
    prior_mean: float = setting("kg", key="prior_mean", shared="prior_mean_kg")
    prior_sigma: float = setting("kg", key="prior_sigma", shared="prior_sigma_kg")


@dataclass(frozen=True)
class SolverSettings:
    """IPOPT settings, the cold-solve method and the stage-1 start from the previous stage."""

    tol: float = setting("1", POSITIVE)
    acceptable_tol: float = setting("1", POSITIVE)
    compl_inf_tol: float = setting("1", POSITIVE)
    max_iter: int = setting("", at_least(1))
    print_level: int = setting("", Range(0, 12))
    linear_solver: str = setting()
    cold_method: str = setting(choices=("ipopt", "condensed_ipm"))
    ipm_mu_init: float = setting("1", POSITIVE)
    ipm_max_iter: int = setting("", at_least(1))
    stage1_mu_init: float = setting("1", POSITIVE)
    stage1_bound_push: float = setting("1", POSITIVE)
    tightening_newton: bool = setting()


@dataclass(frozen=True)
class TimeOptimalSettings:
    """The pure-time retiming along a fixed path (``time_optimal`` of ``problem.yaml``,
    :mod:`aostp_planner.time_optimal`): a finer beta spline on a refined knot vector."""

    intervals: int = setting("", at_least(4), doc="equal subintervals of the refined knot "
                             "vector, rounded up to a multiple of spline.intervals (the path "
                             "is exact on it: ProblemSettings.refined_intervals)")
    collocation_points: int = setting("", at_least(10), doc="points in s (both ends "
                                      "included) where the limits are imposed")
    tol: float = setting("1", POSITIVE, doc="relative optimality tolerance of the "
                         "interior-point method")
    max_iter: int = setting("", at_least(1), doc="interior-point iterations per round")
    tightening_rounds: int = setting("", Range(0, 20), doc="re-solves with the check-grid "
                                     "points that exceeded a limit added (and, in the second "
                                     "half, those limits tightened)")
    planner_torque_share: float = setting("1", Range(0.1, 1.0), doc="share of each joint's "
                                          "usable torque min(tau_max, |rho V| u_max) the planner "
                                          "node's pure-time references use")


@dataclass(frozen=True)
class ProblemSettings:
    """Discretisation and weights of the AOSTP NLP (chapter 7), from ``problem.yaml``."""

    intervals: int = setting("", at_least(2), key="spline.intervals")
    order: int = setting("", at_least(2), key="spline.order")
    k_t: float = setting("1", Range(0.0, 1.0), key="weights.k_t")
    k_e: float = setting("1/V^2", Range(0.0, 1.0), key="weights.k_e")
    alpha_tau: float = setting("1", key="chance.alpha_tau", shared="alpha")
    distribution: str = setting(key="chance.distribution", choices=("normal", "uniform"))
    collocation_points: int = setting("", at_least(10))
    check_points: int = setting("", at_least(100))
    torque_margin: float = setting("1", Range(0.0, 0.5, hi_open=True))
    beta_start: float = setting("1/s^2", POSITIVE)
    beta_upper_bound: float = setting("1/s^2", POSITIVE)
    quadrature_points: int = setting("", at_least(4))
    screening_stride: int = setting("", at_least(1))
    screening_band: float = setting("1", NONNEGATIVE)
    nominal: Nominal = setting()
    solver: SolverSettings = setting(compare=False)
    time_optimal: TimeOptimalSettings = setting()

    @property
    def n_coefficients(self) -> int:
        """K = L + M - 1 coefficients per spline function."""
        return self.intervals + self.order - 1

    @property
    def refined_intervals(self) -> int:
        """Intervals of a pure-time retimed reference: time_optimal.intervals rounded up to
        a multiple of ``intervals`` (knot insertion keeps the path exact only onto a knot
        vector that contains the NLP's; 256 with the shipped 4)."""
        return -(-self.time_optimal.intervals // self.intervals) * self.intervals

    def check_config(self) -> None:
        if abs(self.k_t + self.k_e - 1.0) > 1e-12:
            raise Invalid("k_t", f"and 'k_e' must sum to 1, got k_t={self.k_t}, k_e={self.k_e}")
        if self.order != 5:
            raise Invalid("order", "must be 5 (the fixed-coefficient scheme (7.3)-(7.13) needs "
                          f"it), got {self.order}")


_SPEED_ONLY = ("solver", "screening_stride", "screening_band")
_NOT_NLP = ("time_optimal",)   # the retiming after the NLP: no NLP solution depends on it


@dataclass(frozen=True)
class AostpConfig:
    """Everything the numerics need, loaded from one folder of YAML files."""

    robot: RobotParameters
    limits: Limits
    problem: ProblemSettings

    def problem_hash(self) -> str:
        """SHA-256 over every value that changes a solution.

        Excluded: solver verbosity and iteration limits, and the row-screening knobs, which
        change how fast a solution is found, not which; the pure-time retiming settings
        (``time_optimal``), which act after the NLP (databases hold NLP solutions).
        """
        payload = {
            "robot": asdict(self.robot),
            "limits": asdict(self.limits),
            "problem": {
                f.name: getattr(self.problem, f.name)
                for f in fields(self.problem)
                if f.name not in _SPEED_ONLY + _NOT_NLP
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
        check_instance(problem, root="problem")
        return replace(self, problem=problem)

    def with_limits(self, **changes: Any) -> AostpConfig:
        """A copy with some limits replaced (e.g. ``tau_max=(500.0, 900.0, 300.0)``)."""
        limits = Limits(**{**asdict(self.limits), **changes})
        check_instance(limits, root="limits")
        return replace(self, limits=limits)

    def mass_model(self, mean: float, sigma: float = 0.0,
                   distribution: str | None = None) -> MassModel:
        """The :class:`~aostp_planner.mass_model.MassModel` of mean / sigma [kg] with this
        configuration's chance-constraint probability alpha (and distribution, unless given)."""
        from aostp_planner.mass_model import MassModel

        prob = self.problem
        return MassModel(mean, sigma, distribution or prob.distribution, prob.alpha_tau)


def load_config(directory: Path | str | None = None,
                constants: CellConstants | None = None) -> AostpConfig:
    """Load ``robot.yaml``, ``limits.yaml`` and ``problem.yaml`` from ``directory``.

    ``constants``: the shared constants (default: ``cell_constants.yaml`` of aostp_common).
    Raises :class:`ConfigError` naming the file and the offending parameter on bad input.
    """
    folder = Path(directory) if directory is not None else CONFIG_DIR
    return AostpConfig(
        robot=load(RobotParameters, folder / "robot.yaml", root="robot", constants=constants),
        limits=load(Limits, folder / "limits.yaml", root="limits", constants=constants),
        problem=load(ProblemSettings, folder / "problem.yaml", root="problem",
                     constants=constants),
    )


@lru_cache(maxsize=1)
def default_config() -> AostpConfig:
    """The version-controlled default configuration (cached)."""
    return load_config(CONFIG_DIR)
