"""The measured arm state at the stage-1 switch t_1 (pure Python, no ROS).

Dissertation (8.64)-(8.66): the stage-1 problem starts at t_1 with gamma_1theta := theta_1, the
*measured* joint angles, gamma_1beta := beta(s_1) of the running reference, and gamma_2theta
from the measured velocity thetadot_1 (:func:`aostp_planner.problem.coefficients`: per joint
``gamma_2 = theta_1 + thetadot_1 / (B_2'(0) c sqrt(beta_1))``, c = 1 / (1 - s_1)). Each joint
has its own second coefficient, so any measured velocity vector is met exactly, also one that
is not parallel to the reference's path tangent; the free coefficients 3..K-1 are untouched.

:class:`JointStateBuffer` keeps the newest joint-state samples (t [s], theta [rad], thetadot
[rad/s]) and :meth:`JointStateBuffer.state_at` gives the state at t_1:

* INTERPOLATED: linear between the two samples around t_1 (at most ``max_gap_s`` apart);
* EXTRAPOLATED: from the newest sample before t_1, at most ``max_age_s`` old. With the running
  reference theta_R(t) the tracking error e = theta - theta_R is carried forward, not the
  angle: with d = t_1 - t_n, theta_1 = theta_R(t_1) + e_n + edot_n d + eddot d^2 / 2,
  thetadot_1 = thetadot_R(t_1) + edot_n + eddot d (the error's dynamics are those of the closed
  loop, slower than the motion; eddot is the least-squares slope of edot over the samples of
  the last ``fit_window_s``, 0 with fewer than two); without a reference theta_n +
  thetadot_n d, thetadot_n;
* a :class:`StateMiss` (typed reason and the prose) when no sample is near enough, when the
  buffer is empty, or when t_1 lies after a gap wider than ``max_gap_s``.

Where it is used (the planner node): in lockstep sim time the controller holds the clock at
t_1 - 16 ms until the stage-1 verdict, after the sample stamped t_1 - ``lockstep_sample_lead_s``
is out; the planner waits for that sample, so the state is extrapolated over exactly that lead
from the same samples on every run (in real time it plans at the estimate from the newest
sample, at most ``max_age_s`` old). A miss falls back to the reference start theta_0R(t_1),
said in the outcome's reason: the mass correction is still worth applying, and the reference
start is continuous with the reference the controller tracks. So does a measured start whose
database answer does not verify (the stored free coefficients fit theta_0R(t_1); a heavy bag's
stage 1 touches a torque limit at s_1, which another start can break), unless lockstep lets
the planner move the theta_0R(t_1) answer to the measured start by a Newton step or a solve
(:meth:`aostp_planner.planner_service.PlannerService.plan_stage1`). The controller accepts a
stage 1 that starts at the active reference or at the arm's predicted state at t_1
(:func:`baggage_cell_sim.reference_check.arm_state_at`).

The settings come from ``config/measured_state.yaml`` (:class:`MeasuredStartSettings`).
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass
from enum import IntEnum
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from aostp_common.config_schema import NONNEGATIVE, POSITIVE, at_least, load, setting
from aostp_planner.problem import StartState

if TYPE_CHECKING:
    from aostp_planner.trajectory import Trajectory

__all__ = ["MEASURED", "REFERENCE", "JointStateBuffer", "MeasuredStartSettings", "MeasuredState",
           "MissReason", "StateMiss", "StateSource", "continuity_gap", "load_settings",
           "reference_start", "reference_state", "settings", "stage1_start"]

SETTINGS_FILE = Path(__file__).resolve().parent / "config" / "measured_state.yaml"
MEASURED = "measured"
"""``stage1_start`` value: stage 1 starts at the measured arm state (8.64)-(8.66)."""
REFERENCE = "reference"
"""``stage1_start`` value: stage 1 starts at the stage-0 reference theta_0R(t_1)."""
_EPS_S = 1e-9
"""Two times closer than this [s] are the same instant."""


@dataclass(frozen=True)
class MeasuredStartSettings:
    """Where stage 1 starts and how near a joint-state sample must be (measured_state.yaml)."""

    stage1_start: str = setting(choices=(MEASURED, REFERENCE),
                                doc="measured arm state or the stage-0 reference at t_1")
    buffer_samples: int = setting("", at_least(2), doc="joint-state samples kept")
    max_age_s: float = setting("s", POSITIVE, doc="newest sample at most this old at t_1")
    max_gap_s: float = setting("s", POSITIVE, doc="samples around t_1 at most this far apart")
    fit_window_s: float = setting("s", NONNEGATIVE, doc="samples before the newest whose "
                                  "error rate gives the error's acceleration")
    lockstep_sample_lead_s: float = setting(
        "s", NONNEGATIVE, doc="lockstep: the planner waits for the sample stamped t_1 - lead")
    tolerance_rad: float = setting("rad", POSITIVE, doc="|theta_ref1(t_1) - theta_1| allowed")
    tolerance_rad_s: float = setting("rad/s", POSITIVE,
                                     doc="|thetadot_ref1(t_1) - thetadot_1| allowed")


def load_settings(path: Path | str | None = None) -> MeasuredStartSettings:
    """Load ``measured_state.yaml`` (default: the packaged file); ConfigError on bad input."""
    return load(MeasuredStartSettings, path if path is not None else SETTINGS_FILE,
                root="measured_start")


@lru_cache(maxsize=1)
def settings() -> MeasuredStartSettings:
    """The version-controlled settings (cached)."""
    return load_settings()


class StateSource(IntEnum):
    """How the state at t_1 was obtained from the samples."""

    INTERPOLATED = 1
    EXTRAPOLATED = 2


class MissReason(IntEnum):
    """Why no measured state at t_1 could be given."""

    NO_SAMPLE = 1       # the buffer holds no sample at or before t_1
    TOO_OLD = 2         # the newest sample before t_1 is older than max_age_s
    GAP = 3             # the samples around t_1 are more than max_gap_s apart


@dataclass(frozen=True)
class MeasuredState:
    """The arm's state at ``t`` [s]: theta [rad], thetadot [rad/s]; ``sample_t`` [s] is the
    newest sample used, ``source`` how it was obtained."""

    t: float
    theta: tuple[float, float, float]
    thetadot: tuple[float, float, float]
    sample_t: float
    source: StateSource

    @property
    def age_s(self) -> float:
        """t - sample_t [s] (0 or negative for an interpolated state)."""
        return self.t - self.sample_t


@dataclass(frozen=True)
class StateMiss:
    """No measured state: the typed ``reason`` and the prose ``text``."""

    reason: MissReason
    text: str


ReferenceState = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]]
"""t (N,) [s] -> (theta (3, N) [rad], thetadot (3, N) [rad/s]) of the running reference."""


def reference_state(trajectory: Trajectory, t0: float = 0.0) -> ReferenceState:
    """The kinematic state of ``trajectory`` (on the motion clock) at times t - ``t0`` [s]:
    the :data:`ReferenceState` of a reference started at t0 on the samples' clock."""
    def state(t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        th, qd, _ = trajectory.kinematic_state(np.asarray(t, dtype=float) - t0)
        return th, qd
    return state


class JointStateBuffer:
    """The newest ``maxlen`` joint-state samples, by stamp (see the module docstring)."""

    def __init__(self, maxlen: int = 500) -> None:
        if maxlen < 2:
            raise ValueError(f"a joint-state buffer needs room for 2 samples, got {maxlen}")
        self._t: deque[float] = deque(maxlen=maxlen)
        self._q: deque[np.ndarray] = deque(maxlen=maxlen)
        self._qd: deque[np.ndarray] = deque(maxlen=maxlen)
        self.rejected = 0

    def __len__(self) -> int:
        return len(self._t)

    @property
    def newest_t(self) -> float:
        """Stamp of the newest sample [s]; -inf when empty."""
        return self._t[-1] if self._t else -math.inf

    def clear(self) -> None:
        self._t.clear()
        self._q.clear()
        self._qd.clear()

    def add(self, t: float, theta: object, thetadot: object) -> bool:
        """Keep a sample (t [s], 3 angles [rad], 3 velocities [rad/s]); False (counted in
        ``rejected``) for a non-finite or short one, or one not newer than the newest (the
        controller publishes in time order; a repeat or an old sample is not used)."""
        try:
            q = np.asarray(theta, dtype=float)[:3]
            qd = np.asarray(thetadot, dtype=float)[:3]
            t = float(t)
        except (TypeError, ValueError):
            self.rejected += 1
            return False
        if q.shape != (3,) or qd.shape != (3,) or not (
                math.isfinite(t) and np.all(np.isfinite(q)) and np.all(np.isfinite(qd))):
            self.rejected += 1
            return False
        if self._t and t <= self._t[-1] + _EPS_S:
            self.rejected += 1
            return False
        self._t.append(t)
        self._q.append(q.copy())
        self._qd.append(qd.copy())
        return True

    def has_sample_at_or_after(self, t: float) -> bool:
        """Whether a sample stamped >= t [s] is held."""
        return bool(self._t) and self._t[-1] >= t - _EPS_S

    def state_at(self, t_1: float, max_age_s: float, max_gap_s: float,
                 reference: ReferenceState | None = None,
                 fit_window_s: float = 0.0) -> MeasuredState | StateMiss:
        """The state at ``t_1`` [s] (module docstring); samples after t_1 only interpolate.

        reference: the running reference's state on the samples' clock (extrapolation carries
        the tracking error forward); None: the angles themselves are extrapolated.
        fit_window_s [s]: the samples of this window before the newest give the error's
        acceleration (0: none, first order).
        """
        ts = np.fromiter(self._t, dtype=float, count=len(self._t))
        if ts.size == 0:
            return StateMiss(MissReason.NO_SAMPLE, "no joint-state sample received")
        k = int(np.searchsorted(ts, t_1 + _EPS_S, side="right")) - 1   # newest <= t_1
        if k < 0:
            return StateMiss(MissReason.NO_SAMPLE,
                             f"no joint-state sample at or before t_1 = {t_1:.4f} s "
                             f"(oldest {ts[0]:.4f} s)")
        q_k, qd_k = self._q[k], self._qd[k]
        if abs(ts[k] - t_1) <= _EPS_S:
            return MeasuredState(t_1, _vec(q_k), _vec(qd_k), float(ts[k]),
                                 StateSource.INTERPOLATED)
        if k + 1 < ts.size:      # a sample after t_1: interpolate
            gap = ts[k + 1] - ts[k]
            if gap > max_gap_s + _EPS_S:
                return StateMiss(MissReason.GAP,
                                 f"joint-state samples around t_1 = {t_1:.4f} s are "
                                 f"{1e3 * gap:.1f} ms apart (> {1e3 * max_gap_s:g} ms)")
            w = (t_1 - ts[k]) / gap
            q = (1.0 - w) * q_k + w * self._q[k + 1]
            qd = (1.0 - w) * qd_k + w * self._qd[k + 1]
            return MeasuredState(t_1, _vec(q), _vec(qd), float(ts[k + 1]),
                                 StateSource.INTERPOLATED)
        age = t_1 - ts[k]
        if age > max_age_s + _EPS_S:
            return StateMiss(MissReason.TOO_OLD,
                             f"newest joint-state sample {1e3 * age:.1f} ms before t_1 "
                             f"(> {1e3 * max_age_s:g} ms)")
        if reference is None:
            q, qd = q_k + qd_k * age, qd_k
        else:
            lo = int(np.searchsorted(ts, ts[k] - fit_window_s - _EPS_S, side="left"))
            t_fit = ts[lo:k + 1]
            th_r, qd_r = reference(np.concatenate([t_fit, [t_1]]))
            err = q_k - th_r[:, -2]
            rates = np.stack([self._qd[j] for j in range(lo, k + 1)], axis=1) - qd_r[:, :-1]
            err_acc = np.zeros(3)
            if t_fit.size >= 2:
                dt = t_fit - t_fit.mean()
                err_acc = (rates - rates.mean(axis=1, keepdims=True)) @ dt / float(dt @ dt)
            err_rate = rates[:, -1]
            q = th_r[:, -1] + err + err_rate * age + 0.5 * err_acc * age ** 2
            qd = qd_r[:, -1] + err_rate + err_acc * age
        return MeasuredState(t_1, _vec(q), _vec(qd), float(ts[k]), StateSource.EXTRAPOLATED)


def _vec(v: np.ndarray) -> tuple[float, float, float]:
    return (float(v[0]), float(v[1]), float(v[2]))


def stage1_start(reference: Trajectory, t_1: float, measured: MeasuredState) -> StartState:
    """The stage-1 start (8.64)-(8.66) at ``t_1`` [s, the reference's motion clock]: the path
    parameter s_1 and beta_1 = sdot^2 of the running ``reference`` at t_1 (8.65), the measured
    theta_1 [rad] and thetadot_1 [rad/s] (8.64), (8.66)."""
    return StartState(theta=measured.theta, thetadot=measured.thetadot,
                      s=reference.global_path_parameter(t_1),
                      beta=reference.beta_at_time(t_1), t=t_1, stage=1)


def reference_start(reference: Trajectory, t_1: float) -> StartState:
    """The stage-1 start at the running ``reference``'s own state at ``t_1`` [s]: theta_0R(t_1),
    as :meth:`aostp_planner.solve.AostpSolver.stage1_input` without a start."""
    th, qd, _ = reference.kinematic_state(t_1)
    return StartState(theta=_vec(th[:, 0]), thetadot=_vec(qd[:, 0]),
                      s=reference.global_path_parameter(t_1),
                      beta=reference.beta_at_time(t_1), t=t_1, stage=1)


def continuity_gap(trajectory: Trajectory, start: StartState) -> tuple[float, float]:
    """(max |theta(t_j) - theta_j| [rad], max |thetadot(t_j) - thetadot_j| [rad/s]) over the
    joints of a stage trajectory against the start state it must continue."""
    th, qd, _ = trajectory.kinematic_state(start.t)
    return (float(np.max(np.abs(th[:, 0] - np.asarray(start.theta)))),
            float(np.max(np.abs(qd[:, 0] - np.asarray(start.thetadot)))))
