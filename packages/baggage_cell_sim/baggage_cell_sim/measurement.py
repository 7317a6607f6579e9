"""Sensor simulator of the MANUTEC r3: what the controller really sees of its own motion.

Pure NumPy, no ROS. Given the true joint state and the torques the controller commanded it
produces

- joint angles from incremental encoders: quantised to the encoder step [rad];
- joint velocities from tachometers: true velocity plus white Gaussian noise [rad/s];
- accelerations are *not* measured (footnote 20 of section 2.4.5: the r3 measures velocities
  and derives the rest by filtering) - the estimator has to differentiate;
- the torque that really acts on the joints: the commanded torque plus actuator noise [N m]
  (the controller knows only what it commanded).

All methods accept a joint vector of shape (3,) or a batch of shape (3, N). The random
stream is seeded, so a run is reproducible.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from aostp_estimator.config import SensorConfig, default_estimator_config


def _column(values: tuple[float, float, float], like: np.ndarray) -> np.ndarray:
    return np.reshape(np.asarray(values, dtype=float), (3,) + (1,) * (like.ndim - 1))


def quantise(q: np.ndarray, resolution: tuple[float, float, float]) -> np.ndarray:
    """Encoder reading of angles q [rad]: rounded to the nearest step (step 0: exact)."""
    q = np.asarray(q, dtype=float)
    step = _column(resolution, q)
    safe = np.where(step > 0.0, step, 1.0)
    return np.where(step > 0.0, np.round(q / safe) * safe, q)


@dataclass
class SensorReading:
    """One sample of the sensors: angles [rad], velocities [rad/s], commanded torques [N m]."""

    t: float
    q: np.ndarray
    qd: np.ndarray
    tau_applied: np.ndarray


class MeasurementSimulator:
    """Encoder quantisation, tachometer noise and actuator noise with a seeded RNG."""

    def __init__(self, sensors: SensorConfig | None = None, seed: int | None = 0) -> None:
        self.sensors = sensors if sensors is not None else default_estimator_config().sensors
        self.rng = np.random.default_rng(seed)

    def angles(self, q: np.ndarray) -> np.ndarray:
        """Encoder angles [rad] for true angles q [rad]."""
        return quantise(q, self.sensors.encoder_resolution)

    def velocities(self, qd: np.ndarray) -> np.ndarray:
        """Tachometer velocities [rad/s] for true velocities qd [rad/s]."""
        qd = np.asarray(qd, dtype=float)
        std = _column(self.sensors.velocity_noise_std, qd)
        return qd + std * self.rng.standard_normal(qd.shape)

    def actuate(self, tau_commanded: np.ndarray) -> np.ndarray:
        """Torque [N m] that really acts on the joints when tau_commanded [N m] is commanded."""
        tau = np.asarray(tau_commanded, dtype=float)
        std = _column(self.sensors.torque_noise_std, tau)
        return tau + std * self.rng.standard_normal(tau.shape)

    def measure(self, q: np.ndarray, qd: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(encoder angles [rad], tachometer velocities [rad/s]) of the true state."""
        return self.angles(q), self.velocities(qd)

    def reading(self, t: float, q: np.ndarray, qd: np.ndarray,
                tau_commanded: np.ndarray) -> SensorReading:
        """A full sample as the estimator receives it (torque = what was commanded)."""
        q_meas, qd_meas = self.measure(q, qd)
        return SensorReading(float(t), q_meas, qd_meas, np.array(tau_commanded, dtype=float))
