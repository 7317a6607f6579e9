"""The simulated MANUTEC r3 plant: Pinocchio forward dynamics with the TRUE payload.

The plant is the three-joint rigid-body model of :mod:`aostp_planner.model.pinocchio_model`
(incl. the rotor coupling rho_3 I_R3 of (4.21)) with the realised bag mass as a point mass at
the tool centre point. It is independent of the closed form (4.14)-(4.29) that the
controller uses for its feed-forward, as the real robot is independent of its model.

Integration: classical fixed-step Runge-Kutta 4 at ``rate_hz`` (default 1 kHz). The input
torque is held constant over every :meth:`Plant.step` call (zero-order hold of the
controller output, default controller rate 500 Hz = two RK4 steps per control period).
RK4 at 1 ms is far below the plant's time scales (fastest closed-loop mode ~6 rad/s; the
reference accelerations change on the 0.1 s scale), so its error (~1e-10 rad per cycle) is
negligible against the controller's sampling effects.

Actuator limit: |tau_i| <= tau_limit_i [N m] at the gear output, by default the
motor-consistent |rho_i V_i| u_max = (945, 1890, 540) N m. The planning limit of joint 1
(1134 N m, (6.14)) is not motor-consistent (spec section 5); it can be chosen instead.

Mechanical holding brakes: :meth:`Plant.engage_brakes` locks all joints (velocity zero,
position frozen); used by the protective stop after the controlled deceleration.

Units: rad, rad/s, rad/s^2, N m, kg, s.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from aostp_planner.config import AostpConfig, default_config
from aostp_planner.model import pinocchio_model as pm
from aostp_planner.model.dynamics import motor_torque_limits

TORQUE_LIMIT_CHOICES = ("motor", "planning")


def resolve_torque_limit(
    choice: str | Sequence[float], config: AostpConfig | None = None
) -> np.ndarray:
    """Torque limit [N m] from ``"motor"``, ``"planning"`` or three numbers."""
    config = config or default_config()
    if isinstance(choice, str):
        if choice == "motor":
            return motor_torque_limits(config.robot)
        if choice == "planning":
            return np.asarray(config.limits.tau_max, dtype=float)
        raise ValueError(f"torque limit must be one of {TORQUE_LIMIT_CHOICES} or 3 numbers, "
                         f"got {choice!r}")
    limit = np.asarray(choice, dtype=float)
    if limit.shape != (3,) or not np.all(np.isfinite(limit)) or np.any(limit <= 0.0):
        raise ValueError(f"torque limit must be 3 positive numbers [N m], got {choice!r}")
    return limit


@dataclass(frozen=True)
class PlantState:
    """Time t [s], joint angles q [rad] and velocities qd [rad/s] of the plant."""

    t: float
    q: np.ndarray
    qd: np.ndarray


@dataclass(frozen=True)
class StepResult:
    """What one :meth:`Plant.step` applied: torque [N m] after clipping, clip flags."""

    tau_applied: np.ndarray
    saturated: np.ndarray


class Plant:
    """Rigid MANUTEC r3 (3 joints) with a point payload, integrated by fixed-step RK4."""

    def __init__(
        self,
        payload_mass: float,
        q0: Sequence[float],
        qd0: Sequence[float] | None = None,
        *,
        rate_hz: float = 1000.0,
        torque_limit: str | Sequence[float] = "motor",
        config: AostpConfig | None = None,
        t0: float = 0.0,
    ) -> None:
        if not (np.isfinite(rate_hz) and rate_hz > 0.0):
            raise ValueError(f"plant rate must be > 0 Hz, got {rate_hz!r}")
        self.config = config or default_config()
        self.robot = pm.build_model(self.config.robot, payload_mass)
        self.rate_hz = float(rate_hz)
        self.tau_limit = resolve_torque_limit(torque_limit, self.config)
        self._q = np.array(q0, dtype=float).reshape(3)
        self._qd = np.zeros(3) if qd0 is None else np.array(qd0, dtype=float).reshape(3)
        self._t = float(t0)
        self.brakes_engaged = False

    # -- state ---------------------------------------------------------------------------------
    @property
    def payload_mass(self) -> float:
        """True payload at the TCP [kg]."""
        return self.robot.payload_mass

    def set_payload(self, mass: float) -> None:
        """Attach or release a bag: true TCP point mass [kg]."""
        pm.set_payload(self.robot, mass)

    @property
    def state(self) -> PlantState:
        return PlantState(self._t, self._q.copy(), self._qd.copy())

    @property
    def t(self) -> float:
        return self._t

    def engage_brakes(self) -> None:
        """Lock every joint where it is (holding brakes): velocity set to zero."""
        self.brakes_engaged = True
        self._qd = np.zeros(3)

    # -- dynamics --------------------------------------------------------------------------------
    def saturate(self, tau: Sequence[float]) -> StepResult:
        """Clip a torque command to +-tau_limit [N m]."""
        tau = np.asarray(tau, dtype=float).reshape(3)
        applied = np.clip(tau, -self.tau_limit, self.tau_limit)
        return StepResult(applied, np.abs(tau) > self.tau_limit)

    def acceleration(self, q: np.ndarray, qd: np.ndarray, tau: np.ndarray) -> np.ndarray:
        """thetaddot [rad/s^2] for the true payload (ABA + rotor coupling)."""
        return pm.forward_dynamics(self.robot, q, qd, tau)

    def step(self, tau_cmd: Sequence[float], duration: float) -> StepResult:
        """Hold the (clipped) torque for ``duration`` s and integrate with RK4 sub-steps.

        The number of sub-steps is ceil(duration * rate_hz) so the step never exceeds
        1/rate_hz; any duration > 0 is accepted (e.g. a shortened tick before a switch).
        """
        if not duration > 0.0:
            raise ValueError(f"step duration must be > 0 s, got {duration!r}")
        result = self.saturate(tau_cmd)
        if self.brakes_engaged:
            self._t += duration
            return StepResult(np.zeros(3), np.zeros(3, dtype=bool))
        n = max(1, int(np.ceil(duration * self.rate_hz - 1e-9)))
        h = duration / n
        tau = result.tau_applied
        q, qd = self._q, self._qd
        for _ in range(n):
            k1q, k1v = qd, self.acceleration(q, qd, tau)
            q2, v2 = q + 0.5 * h * k1q, qd + 0.5 * h * k1v
            k2q, k2v = v2, self.acceleration(q2, v2, tau)
            q3, v3 = q + 0.5 * h * k2q, qd + 0.5 * h * k2v
            k3q, k3v = v3, self.acceleration(q3, v3, tau)
            q4, v4 = q + h * k3q, qd + h * k3v
            k4q, k4v = v4, self.acceleration(q4, v4, tau)
            q = q + h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q)
            qd = qd + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v)
        if not (np.all(np.isfinite(q)) and np.all(np.isfinite(qd))):
            raise FloatingPointError(f"plant state diverged at t={self._t:.4f} s")
        self._q, self._qd = q, qd
        self._t += duration
        return result
