"""Peer planners on the same start/end points, limits and nominal mass, and their execution.

Peers:

- TOPP-RA (``toppra``): time-optimal path parameterisation under the joint-velocity limits
  and the torque limits of ``config/limits.yaml``; the torque constraint uses the project's
  closed-form inverse dynamics (4.14)-(4.29) at the nominal mass, or at several masses at
  once (one constraint each: the equal-guarantee rows of equal_guarantee.py impose both ends
  of the chance interval) (the Pinocchio model of the same robot agrees with it to about
  1e-14, see docs/aostp-formulation.md). Two paths: the straight joint-space line theta_0 ->
  theta_f and the AOSTP solution's own geometric path theta_e(s).
- Ruckig (``ruckig``): jerk-limited time-optimal motion with kinematic limits only: the
  velocity limits of the config, and acceleration/jerk limits as a user would pick them,
  here the peaks of the deterministic AOSTP trajectory per joint (so Ruckig may accelerate
  exactly as hard as AOSTP does somewhere, but everywhere).

Every planner's result is wrapped as a :class:`SampledReference` (or is an AOSTP
:class:`~aostp_planner.trajectory.Trajectory`), measured by :func:`plan_figures` and executed
in the pure simulated controller by :func:`execute_sweep` (feed-forward at the nominal mass,
true masses 0..15 kg).
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from aostp_bench.optional import require
from aostp_common.config_schema import cell_constants
from aostp_planner.config import AostpConfig, default_config
from aostp_planner.model.dynamics import inverse_dynamics, motor_voltage, torque_split

NOMINAL_MASS = cell_constants().prior_mean_kg   # kg, the category prior (cell_constants.yaml)
FULL_SWEEP: tuple[float, ...] = (0.0, 2.5, 5.0, 7.5, 10.0, 12.5, 15.0)
QUICK_SWEEP: tuple[float, ...] = (0.0, 5.0, 10.0, 15.0)

Sampler = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray, np.ndarray]]


class SampledReference:
    """A time-sampled reference with the interface the controller uses of a Trajectory.

    ``sampler(tau)`` gets times since the start, tau in [0, duration] (N,), and returns theta
    [rad], thetadot [rad/s], thetaddot [rad/s^2], each (3, N). Outside [t_start, t_end] the
    state is clamped to the end points (the schedule then zeroes velocity and acceleration).
    """

    def __init__(self, name: str, duration: float, sampler: Sampler,
                 config: AostpConfig | None = None, t_start: float = 0.0) -> None:
        if not (np.isfinite(duration) and duration > 0.0):
            raise ValueError(f"duration must be finite and > 0 s, got {duration}")
        self.name = name
        self._duration = float(duration)
        self._sampler = sampler
        self.config = config or default_config()
        self.t_start = float(t_start)

    @property
    def duration(self) -> float:
        return self._duration

    @property
    def t_end(self) -> float:
        return self.t_start + self._duration

    def kinematic_state(self, t: np.ndarray | float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """theta, thetadot, thetaddot at absolute times t, each (3, N)."""
        tau = np.clip(np.atleast_1d(np.asarray(t, dtype=float)) - self.t_start, 0.0,
                      self._duration)
        q, qd, qdd = self._sampler(tau)
        return (np.asarray(q, dtype=float).reshape(3, -1),
                np.asarray(qd, dtype=float).reshape(3, -1),
                np.asarray(qdd, dtype=float).reshape(3, -1))

    def sample(self, t: np.ndarray | float, mass: float) -> dict[str, np.ndarray]:
        """State, torque [N m] and voltage [V] at t for payload ``mass`` (as Trajectory.sample)."""
        th, qd, qdd = self.kinematic_state(t)
        tau0, tau1 = torque_split(self.config.robot, th, qd, qdd)
        tau = tau0 + mass * tau1
        return {"t": np.atleast_1d(np.asarray(t, dtype=float)), "theta": th, "thetadot": qd,
                "thetaddot": qdd, "tau": tau, "u": motor_voltage(self.config.robot, tau)}


# -- TOPP-RA ---------------------------------------------------------------------------------
def _toppra():
    ta = require("toppra", "the TOPP-RA peer", "peers")

    ta.setup_logging("WARNING")
    return ta


class TrajectoryPath:
    """theta_e(s) of an AOSTP trajectory as a toppra geometric path on s in [0, 1]."""

    def __new__(cls, trajectory: Any):
        ta = _toppra()

        class _Path(ta.interpolator.AbstractGeometricPath):
            def __init__(self, traj: Any) -> None:
                self.traj = traj

            def __call__(self, path_positions, order: int = 0):
                s = np.atleast_1d(np.asarray(path_positions, dtype=float))
                th, d1, d2, _, _ = self.traj.path(np.clip(s, 0.0, 1.0))
                out = (th, d1, d2)[order].T
                return out[0] if np.ndim(path_positions) == 0 else out

            @property
            def dof(self) -> int:
                return 3

            @property
            def path_interval(self):
                return np.array([0.0, 1.0])

        return _Path(trajectory)


def straight_path(config: AostpConfig, theta_0=None, theta_f=None):
    """The straight joint-space line theta_0 -> theta_f as a toppra spline (exactly linear)."""
    ta = _toppra()
    nominal = config.problem.nominal
    q0 = np.asarray(theta_0 or nominal.theta_0, dtype=float)
    qf = np.asarray(theta_f or nominal.theta_f, dtype=float)
    return ta.SplineInterpolator(np.linspace(0.0, 1.0, 5), np.linspace(q0, qf, 5))


def toppra_reference(name: str, path: Any, config: AostpConfig,
                     mass: float | Sequence[float] = NOMINAL_MASS, gridpoints: int = 400,
                     tau_max: Sequence[float] | None = None,
                     thetadot_max: Sequence[float] | None = None) -> SampledReference:
    """TOPP-RA on ``path`` with joint-velocity limits and torque limits at every given mass.

    ``mass`` [kg]: one payload mass, or several (e.g. both ends of a chance interval): one
    JointTorqueConstraint per mass, all imposed at once (tau is affine in m, (4.30), so the
    two interval ends guard every mass between them). ``tau_max`` [N m] / ``thetadot_max``
    [rad/s]: the limits (default: the config's). ``gridpoints`` equal steps in s in [0, 1]
    (Interpolation discretisation, piecewise constant path acceleration). Raises RuntimeError
    if TOPP-RA finds no parameterisation.
    """
    ta = _toppra()
    import toppra.algorithm as algo
    import toppra.constraint as constraint

    lim = config.limits
    v = np.asarray(lim.thetadot_max if thetadot_max is None else thetadot_max, dtype=float)
    tau = np.asarray(lim.tau_max if tau_max is None else tau_max, dtype=float)
    robot = config.robot
    masses = [float(m) for m in np.atleast_1d(np.asarray(mass, dtype=float))]

    def inv_dyn_at(m: float):
        def inv_dyn(q, qd, qdd):
            return np.asarray(inverse_dynamics(robot, np.asarray(q, float), np.asarray(qd, float),
                                               np.asarray(qdd, float), m), dtype=float)
        return inv_dyn

    constraints = [constraint.JointVelocityConstraint(np.stack([-v, v], axis=1))]
    constraints += [
        constraint.JointTorqueConstraint(
            inv_dyn_at(m), np.stack([-tau, tau], axis=1), np.zeros(3),
            discretization_scheme=constraint.DiscretizationType.Interpolation)
        for m in masses]
    instance = algo.TOPPRA(constraints, path, gridpoints=np.linspace(0.0, 1.0, gridpoints + 1),
                           parametrizer="ParametrizeConstAccel")
    jt = instance.compute_trajectory(0.0, 0.0)
    if jt is None:
        raise RuntimeError(f"TOPP-RA found no parameterisation for {name}")
    del ta

    def sampler(t: np.ndarray):
        return jt(t).T, jt(t, 1).T, jt(t, 2).T

    return SampledReference(name, float(jt.duration), sampler, config)


# -- Ruckig ------------------------------------------------------------------------------------
def ruckig_reference(name: str, config: AostpConfig, a_max: Sequence[float],
                     j_max: Sequence[float], theta_0=None, theta_f=None) -> SampledReference:
    """Ruckig from rest to rest with the config's velocity limits and the given a/j limits."""
    ruckig = require("ruckig", "the Ruckig peer", "peers")

    nominal = config.problem.nominal
    inp = ruckig.InputParameter(3)
    inp.current_position = list(theta_0 or nominal.theta_0)
    inp.target_position = list(theta_f or nominal.theta_f)
    inp.current_velocity = inp.current_acceleration = [0.0, 0.0, 0.0]
    inp.target_velocity = inp.target_acceleration = [0.0, 0.0, 0.0]
    inp.max_velocity = [float(x) for x in config.limits.thetadot_max]
    inp.max_acceleration = [float(x) for x in a_max]
    inp.max_jerk = [float(x) for x in j_max]
    otg = ruckig.Ruckig(3)
    traj = ruckig.Trajectory(3)
    result = otg.calculate(inp, traj)
    if result not in (ruckig.Result.Working, ruckig.Result.Finished):
        raise RuntimeError(f"Ruckig failed: {result}")

    def sampler(t: np.ndarray):
        rows = [traj.at_time(float(x)) for x in t]
        q = np.array([r[0] for r in rows]).T
        qd = np.array([r[1] for r in rows]).T
        qdd = np.array([r[2] for r in rows]).T
        return q, qd, qdd

    return SampledReference(name, float(traj.duration), sampler, config)


def kinematic_peaks(reference: Any, points: int = 4000) -> tuple[np.ndarray, np.ndarray]:
    """Per-joint peak |thetaddot| [rad/s^2] and peak |jerk| [rad/s^3] (finite differences)."""
    t = np.linspace(reference.t_start, reference.t_end, points)
    _, _, qdd = reference.kinematic_state(t)
    jerk = np.gradient(qdd, t, axis=1)
    return np.max(np.abs(qdd), axis=1), np.max(np.abs(jerk[:, 2:-2]), axis=1)


# -- figures --------------------------------------------------------------------------------------
def plan_figures(reference: Any, config: AostpConfig, mass: float = NOMINAL_MASS,
                 points: int = 4000) -> dict[str, float]:
    """Motion time [s], energy integral sum u^2 dt [V^2 s], peak |tau|/tau_max and |qd|/qd_max."""
    t = np.linspace(reference.t_start, reference.t_end, points)
    th, qd, qdd = reference.kinematic_state(t)
    tau0, tau1 = torque_split(config.robot, th, qd, qdd)
    tau = tau0 + mass * tau1
    u = np.asarray(motor_voltage(config.robot, tau))
    lim = config.limits
    return {
        "t_motion_s": float(reference.t_end - reference.t_start),
        "energy": float(np.trapezoid(np.sum(u * u, axis=0), t)),
        "peak_torque_ratio": float(np.max(np.abs(tau) / np.asarray(lim.tau_max)[:, None])),
        "peak_velocity_ratio": float(np.max(np.abs(qd)
                                            / np.asarray(lim.thetadot_max)[:, None])),
    }


def motion_only_cell():
    """The cell config with zero dwells: only the loaded motion is simulated."""
    from baggage_cell_sim.cycle import load_cell_config

    cell = load_cell_config()
    cycle = dataclasses.replace(cell.cycle, pickup_dwell_s=0.0, drop_dwell_s=0.0)
    return dataclasses.replace(cell, cycle=cycle)


def execute(reference: Any, true_mass: float, config: AostpConfig,
            planned_mass: float = NOMINAL_MASS, cell: Any = None) -> dict[str, Any]:
    """One motion in the simulated controller + plant; saturation, effort, errors."""
    from baggage_cell_sim.cycle import run_cycle

    r = run_cycle(reference, planned_mass, true_mass, None, cell=cell or motion_only_cell(),
                  config=config)
    motion = r.phases.get("motion")
    saturated_s = motion.stats.saturated_time if motion is not None else 0.0
    return {
        "true_mass": float(true_mass),
        "saturated": bool(saturated_s > 0.0 or r.protective_stop),
        "saturated_time_s": float(saturated_s),
        "protective_stop": bool(r.protective_stop),
        "control_effort": float(r.control_effort_total),
        "peak_command_ratio": float(r.peak_torque_ratio),
        "max_tracking_error_rad": float(np.max(np.abs(r.max_tracking_error))),
        "final_error_rad": float(np.max(np.abs(r.final_position_error))),
        # theta_3(t_f) - theta_3f, signed (Fig. 10.20 plots the third joint's end error)
        "final_error_theta3_rad": float(r.final_position_error[2]),
    }


def execute_sweep(reference: Any, masses: Sequence[float], config: AostpConfig,
                  planned_mass: float = NOMINAL_MASS) -> dict[str, Any]:
    """Execute for every true mass; violation count, mean effort and the per-mass rows."""
    cell = motion_only_cell()
    rows = [execute(reference, m, config, planned_mass, cell) for m in masses]
    return {
        "masses": [float(m) for m in masses],
        "torque_violations": int(sum(r["saturated"] for r in rows)),
        "control_effort": float(np.mean([r["control_effort"] for r in rows])),
        "max_tracking_error_rad": float(max(r["max_tracking_error_rad"] for r in rows)),
        "rows": rows,
    }


def peer_row(name: str, reference: Any, config: AostpConfig, masses: Sequence[float],
             aostp_time: float, plan_time: dict[str, Any] | None = None,
             note: str = "") -> dict[str, Any]:
    """One entry of the ``peers`` list."""
    fig = plan_figures(reference, config)
    started = time.perf_counter()
    sweep = execute_sweep(reference, masses, config)
    return {
        "name": name,
        **fig,
        "torque_violations": sweep["torque_violations"],
        "control_effort": sweep["control_effort"],
        "max_tracking_error_rad": sweep["max_tracking_error_rad"],
        "aostp_over_peer": aostp_time / fig["t_motion_s"],
        "planning_time_s": plan_time,
        "sweep": sweep,
        "sweep_wall_s": time.perf_counter() - started,
        "note": note,
    }
