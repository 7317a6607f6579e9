"""The simulated MANUTEC r3 joint controller (pure Python, no ROS).

Control law (spec section 4, dissertation (5.6), (5.7), (5.24)-(5.27)):

* feed-forward voltage of the reference, u_ff,i = tau_ff,i / (rho_i V_i) (5.6), with
  tau_ff = F(theta_ref, thetadot_ref, thetaddot_ref; m_plan) by the closed form (4.14)-(4.29)
  and the PLANNED (nominal) mass of the active reference;
* feedback, with Delta = actual - reference ((5.10), (5.27)):

      Delta tau = (grad_theta F - M K_p) Delta theta + (grad_thetadot h - M K_d) Delta thetadot

  all evaluated along the reference with m_plan (5.24). This is the first-order expansion of
  the computed-torque law tau = M(theta)(thetaddot_ref - K_d e' - K_p e) + h(theta, thetadot)
  about the reference: the gradient terms cancel the first-order change of M thetaddot + h
  between reference and actual state, so the linearised error obeys
  e'' + K_d e' + K_p e = 0 per joint. The gradients are exact (CasADi AD of the closed form),
  not finite differences; the tests check them against finite differences.
* total voltage u = u_ff + Delta u with Delta u_i = Delta tau_i / (rho_i V_i) (5.7),
  saturated at +-u_max (u_max_v of cell_constants.yaml, 7.5 V).

Gains. The printed K_p = 34.08 1/s^2 (= the K_i of the original speed loop (13.15)) and
K_d = (0.89, 1.12, 1.34) 1/s give omega_n = 5.84 rad/s and damping ratios
zeta = K_d / (2 sqrt(K_p)) = 0.076, 0.096, 0.115: the loop is stable (all gains positive,
M > 0) but very lightly damped; an error excited during the 1.3 s motion rings at 0.93 Hz
with a 1/e time 2/K_d = 1.5-2.2 s, longer than a cell cycle. In the simulated cell with
the 7.5 kg deterministic reference they give tracking errors up to 0.12 rad (joint 3) for an
empty gripper, ringing of +-0.2 rad during the drop dwell (a protective stop at 0.15 rad)
and final errors of 0.02-0.05 rad: too weak for this fast motion. The cell default
(``config/cell.yaml``) is therefore K_p = 400 1/s^2, K_d = 40 1/s (omega_n = 20 rad/s,
zeta = 1; omega_n dt = 0.04 at 500 Hz): errors <= 5 mrad during the motion and <= 8 mrad
static droop at the drop for 0-15 kg bags on a 7.5 kg plan. The printed gains remain
available (:data:`DISSERTATION_KP`, :data:`DISSERTATION_KD`) for the dissertation's
effort study; the effort is quadratic in the mass mismatch with either set.

Control effort (10.1)-(10.12): R_i = integral Delta u_i^2 dt of the commanded correction
(before saturation). (5.24) has torque dimension but is called a correction voltage; the
model's input is the voltage (5.7), so :class:`EffortIntegrator` keeps both the correction
voltage squared [V^2 s] (primary) and the correction torque squared [(N m)^2 s].
With a zero-order hold, Delta u is constant over a control period, so the sums are exact
integrals of the commanded signal.

Protective stop: any joint whose command is clipped for longer than ``saturation_time_s``,
or any tracking error beyond ``tracking_error_rad``, triggers a stop (ISO 10218 category 1
style): the reference is abandoned and a computed-torque braking law with m_plan
decelerates every joint exponentially (see :meth:`ComputedTorqueLaw.brake`); when all
speeds are below ``rest_velocity`` (or after ``max_brake_time_s``) the holding brakes are
engaged (a stop at a higher speed is reported as uncontrolled).

Units: rad, rad/s, rad/s^2, N m, V, kg, s.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from aostp_common.config_schema import NONNEGATIVE, POSITIVE, cell_constants, setting
from aostp_planner.config import AostpConfig, default_config
from aostp_planner.model.dynamics import inverse_dynamics
from aostp_planner.trajectory import Trajectory

#: Gains as printed in (5.26)/(5.27).
DISSERTATION_KP = (34.08, 34.08, 34.08)
DISSERTATION_KD = (0.89, 1.12, 1.34)
#: Cell default: omega_n = 20 rad/s, critically damped (see the module docstring).
CELL_KP = (400.0, 400.0, 400.0)
CELL_KD = (40.0, 40.0, 40.0)
_TIME_TOL = 1e-9


# -- settings (the schema of cell.yaml's controller section: aostp_common.config_schema) -------
@dataclass(frozen=True)
class Gains:
    """Diagonal PD gains: K_p [1/s^2], K_d [1/s]."""

    kp: tuple[float, float, float] = setting("1/s^2", POSITIVE, default=DISSERTATION_KP)
    kd: tuple[float, float, float] = setting("1/s", POSITIVE, default=DISSERTATION_KD)

    def damping_ratio(self) -> np.ndarray:
        """zeta_i = K_d,i / (2 sqrt(K_p,i)) of the linearised error dynamics."""
        return np.asarray(self.kd) / (2.0 * np.sqrt(np.asarray(self.kp)))


@dataclass(frozen=True)
class StopSettings:
    """Protective-stop thresholds and braking law."""

    enabled: bool = setting(default=True)
    saturation_time_s: float = setting("s", NONNEGATIVE, default=0.05)
    tracking_error_rad: float = setting("rad", POSITIVE, default=0.15)
    brake_gain: float = setting("1/s", POSITIVE, key="brake_gain_per_s", default=15.0)  # K_b
    rest_velocity: float = setting("rad/s", POSITIVE, key="rest_velocity_rad_s", default=0.02)
    max_brake_time_s: float = setting("s", POSITIVE, default=1.5)


@dataclass(frozen=True)
class ControllerSettings:
    """Controller rate [Hz], gains, voltage limit [V], gradient terms on/off, stop settings.

    u_max is the shared u_max_v of cell_constants.yaml (also the default in code).
    """

    rate_hz: float = setting("Hz", POSITIVE, default=500.0)
    gains: Gains = setting(key="", default_factory=lambda: Gains(CELL_KP, CELL_KD))
    u_max: float = setting("V", shared="u_max_v", default_factory=lambda: cell_constants().u_max_v)
    gradient_terms: bool = setting(default=True)
    stop: StopSettings = setting(key="protective_stop", default_factory=StopSettings)


# -- reference -----------------------------------------------------------------------------------
@dataclass(frozen=True)
class ReferenceSegment:
    """A reference trajectory, the mass it was planned for [kg], and when it takes over [s]."""

    trajectory: Trajectory
    planned_mass: float
    t_switch: float


@dataclass(frozen=True)
class ReferencePoint:
    """The reference at one time: theta [rad], thetadot [rad/s], thetaddot [rad/s^2]."""

    t: float
    theta: np.ndarray
    thetadot: np.ndarray
    thetaddot: np.ndarray
    planned_mass: float
    segment: int
    holding: bool


class ReferenceSchedule:
    """Stage-0 reference plus accepted later stages, switched at exact times.

    Before the first segment starts the reference holds its start point; after the active
    segment's t_f it holds theta_f with zero velocity and acceleration.
    """

    def __init__(self, trajectory: Trajectory, planned_mass: float) -> None:
        self.segments: list[ReferenceSegment] = [
            ReferenceSegment(trajectory, float(planned_mass), float(trajectory.t_start))
        ]
        self._cache: dict[float, ReferencePoint] = {}

    def accept(
        self, trajectory: Trajectory, planned_mass: float, t_switch: float | None = None
    ) -> None:
        """Adopt ``trajectory`` from ``t_switch`` (default: its t_start) on [s]."""
        t_switch = float(trajectory.t_start if t_switch is None else t_switch)
        last = self.segments[-1]
        if t_switch < last.t_switch - _TIME_TOL:
            raise ValueError(f"switch time {t_switch} s precedes the active segment's "
                             f"{last.t_switch} s")
        if not (trajectory.t_start - _TIME_TOL <= t_switch <= trajectory.t_end):
            raise ValueError(f"switch time {t_switch} s lies outside the new trajectory "
                             f"[{trajectory.t_start}, {trajectory.t_end}] s")
        self.segments.append(ReferenceSegment(trajectory, float(planned_mass), t_switch))
        self._cache = {t: p for t, p in self._cache.items() if t < t_switch}

    @property
    def switch_times(self) -> list[float]:
        """Times [s] at which a later stage took over."""
        return [s.t_switch for s in self.segments[1:]]

    def segment_index(self, t: float) -> int:
        """Index of the segment active at t (a segment is active from its t_switch on)."""
        idx = 0
        for i, seg in enumerate(self.segments):
            if t >= seg.t_switch:
                idx = i
        return idx

    @property
    def t_end(self) -> float:
        """t_f of the last accepted segment [s]."""
        return self.segments[-1].trajectory.t_end

    @property
    def theta_f(self) -> np.ndarray:
        return self.segments[-1].trajectory.kinematic_state(self.t_end)[0][:, 0]

    def sample(self, times: Sequence[float] | np.ndarray) -> list[ReferencePoint]:
        """Reference points at the given times (vectorised per segment; results cached)."""
        times = np.atleast_1d(np.asarray(times, dtype=float))
        index = np.array([self.segment_index(t) for t in times])
        out: list[ReferencePoint | None] = [None] * len(times)
        for k in np.unique(index):
            seg = self.segments[int(k)]
            traj = seg.trajectory
            sel = np.nonzero(index == k)[0]
            ts = times[sel]
            th, qd, qdd = traj.kinematic_state(ts)
            holding = (ts >= traj.t_end) | (ts < traj.t_start)
            qd[:, holding] = 0.0
            qdd[:, holding] = 0.0
            for j, n in enumerate(sel):
                point = ReferencePoint(float(ts[j]), th[:, j].copy(), qd[:, j].copy(),
                                       qdd[:, j].copy(), seg.planned_mass, int(k),
                                       bool(holding[j]))
                out[n] = point
                self._cache[float(ts[j])] = point
        return out  # type: ignore[return-value]

    def at(self, t: float) -> ReferencePoint:
        """The reference at t (from the cache if :meth:`sample` prepared it)."""
        point = self._cache.get(float(t))
        if point is not None and point.segment == self.segment_index(t):
            return point
        return self.sample([t])[0]

    def prepare(self, times: np.ndarray) -> None:
        """Pre-compute the reference at the upcoming control ticks (speed)."""
        self.sample(times)


# -- control law --------------------------------------------------------------------------------
@dataclass(frozen=True)
class ControlOutput:
    """One control period: voltages [V], torques [N m], errors [rad, rad/s], flags."""

    u: np.ndarray
    u_ff: np.ndarray
    du: np.ndarray
    dtau: np.ndarray
    tau_cmd: np.ndarray
    saturated: np.ndarray
    e: np.ndarray
    edot: np.ndarray
    mode: str = "track"


class ComputedTorqueLaw:
    """Feed-forward (5.6) plus linearised computed-torque feedback (5.24)-(5.27)."""

    def __init__(self, config: AostpConfig | None = None, gains: Gains | None = None,
                 gradient_terms: bool = True, u_max: float | None = None) -> None:
        self.config = config or default_config()
        self.gains = gains or Gains()
        self.kp = np.diag(np.asarray(self.gains.kp, dtype=float))
        self.kd = np.diag(np.asarray(self.gains.kd, dtype=float))
        self.gradient_terms = gradient_terms
        self.u_max = float(self.config.robot.u_max if u_max is None else u_max)
        self.tau_per_volt = np.asarray(self.config.robot.tau_per_volt, dtype=float)
        self._fn = self._build()

    def _build(self) -> ca.Function:
        """One packed function x = (q, qd, qdd, m) -> (F, vec M, vec dF/dq, vec dh/dqd).

        One input and one output vector: each call from Python costs about 60 us instead of
        140 us with four separate matrices (the conversions dominate, not the arithmetic).
        """
        x = ca.SX.sym("x", 10)
        q, qd, qdd, m = x[0:3], x[3:6], x[6:9], x[9]
        F = inverse_dynamics(self.config.robot, q, qd, qdd, m)
        h = ca.substitute(F, qdd, ca.SX.zeros(3))
        parts = [F, ca.jacobian(F, qdd), ca.jacobian(F, q), ca.jacobian(h, qd)]
        return ca.Function("computed_torque", [x], [ca.vertcat(*[ca.vec(p) for p in parts])],
                           ["x"], ["F_M_dFdq_dhdqd"])

    def terms(self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray, m: float
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(F [N m], M [kg m^2], grad_theta F [N m/rad], grad_thetadot h [N m s/rad])."""
        x = np.concatenate([np.ravel(q), np.ravel(qd), np.ravel(qdd), [float(m)]])
        r = np.asarray(self._fn(x)).ravel()
        return (r[:3], r[3:12].reshape(3, 3, order="F"), r[12:21].reshape(3, 3, order="F"),
                r[21:30].reshape(3, 3, order="F"))

    def feedback_matrices(self, ref: ReferencePoint) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(tau_ff, A_theta, A_thetadot): Delta tau = A_theta e + A_thetadot edot."""
        F, M, dq, dqd = self.terms(ref.theta, ref.thetadot, ref.thetaddot, ref.planned_mass)
        a_q, a_v = -M @ self.kp, -M @ self.kd
        if self.gradient_terms:
            a_q, a_v = a_q + dq, a_v + dqd
        return F, a_q, a_v

    def _finish(self, tau_ff: np.ndarray, dtau: np.ndarray, e: np.ndarray,
                edot: np.ndarray, mode: str) -> ControlOutput:
        u_ff = tau_ff / self.tau_per_volt
        du = dtau / self.tau_per_volt
        raw = u_ff + du
        u = np.clip(raw, -self.u_max, self.u_max)
        return ControlOutput(u, u_ff, du, dtau, u * self.tau_per_volt,
                             np.abs(raw) > self.u_max, e, edot, mode)

    def command(self, ref: ReferencePoint, q: np.ndarray, qd: np.ndarray) -> ControlOutput:
        """Voltage command for the actual state (q, qd) against the reference point."""
        tau_ff, a_q, a_v = self.feedback_matrices(ref)
        e = np.asarray(q, dtype=float) - ref.theta
        edot = np.asarray(qd, dtype=float) - ref.thetadot
        return self._finish(tau_ff, a_q @ e + a_v @ edot, e, edot, "track")

    def brake(self, q: np.ndarray, qd: np.ndarray, m_plan: float, gain: float,
              q_stop: np.ndarray, qd_stop: np.ndarray, tau: float) -> ControlOutput:
        """Braking law: computed torque (actual state, m_plan) onto an exponential stop.

        The braking reference leaves the trigger state (q_stop, qd_stop) with
        thetadot_b = qd_stop exp(-K_b tau), tau = time since the trigger [s], so it comes to
        rest at q_stop + qd_stop / K_b; it is tracked critically damped,
        a = thetaddot_b - 2 K_b (qd - thetadot_b) - K_b^2 (q - theta_b),
        tau = M(q) a + h(q, qd). The position term keeps a mass mismatch from making
        the arm drift (static error M^-1 (h_plan - h_true) / K_b^2).
        """
        q = np.asarray(q, dtype=float)
        qd = np.asarray(qd, dtype=float)
        decay = np.exp(-gain * tau)
        th_b = q_stop + qd_stop * (1.0 - decay) / gain
        thd_b = qd_stop * decay
        thdd_b = -gain * thd_b
        e, edot = q - th_b, qd - thd_b
        a = thdd_b - 2.0 * gain * edot - gain * gain * e
        F, *_ = self.terms(q, qd, a, m_plan)
        zero = np.zeros(3)
        return self._finish(F, zero, e, edot, "brake")


# -- effort, statistics, protective stop ----------------------------------------------------------
@dataclass
class EffortIntegrator:
    """R_i = integral Delta u_i^2 dt [V^2 s] and integral Delta tau_i^2 dt [(N m)^2 s]."""

    voltage: np.ndarray = field(default_factory=lambda: np.zeros(3))
    torque: np.ndarray = field(default_factory=lambda: np.zeros(3))
    duration: float = 0.0

    def add(self, du: np.ndarray, dtau: np.ndarray, dt: float) -> None:
        self.voltage = self.voltage + np.square(du) * dt
        self.torque = self.torque + np.square(dtau) * dt
        self.duration += dt

    @property
    def total_voltage(self) -> float:
        """R_ge = sum_i R_i (10.4) [V^2 s]."""
        return float(np.sum(self.voltage))

    @property
    def total_torque(self) -> float:
        return float(np.sum(self.torque))


@dataclass(frozen=True)
class StopReport:
    """A protective stop: why and when [s], when and where the arm came to rest."""

    reason: str
    t_trigger: float
    q_trigger: np.ndarray
    qd_trigger: np.ndarray
    t_brakes: float | None = None
    q_rest: np.ndarray | None = None
    speed_at_brakes: float | None = None
    controlled: bool = True


class ProtectiveStopMonitor:
    """Saturation run-length and tracking-error watchdog."""

    def __init__(self, settings: StopSettings) -> None:
        self.settings = settings
        self.saturated_for = np.zeros(3)

    def update(self, dt: float, saturated: np.ndarray, e: np.ndarray) -> str | None:
        """Advance by one control period dt [s]; return a stop reason or None."""
        self.saturated_for = np.where(saturated, self.saturated_for + dt, 0.0)
        if not self.settings.enabled:
            return None
        s = self.settings
        for i in range(3):
            if self.saturated_for[i] > s.saturation_time_s + 1e-12:
                return (f"joint {i + 1} torque saturated for "
                        f"{1e3 * self.saturated_for[i]:.0f} ms (> {1e3 * s.saturation_time_s:.0f})")
        worst = int(np.argmax(np.abs(e)))
        if abs(e[worst]) > s.tracking_error_rad:
            return (f"joint {worst + 1} tracking error {e[worst]:+.3f} rad "
                    f"(> {s.tracking_error_rad} rad)")
        return None


@dataclass
class TrackingStats:
    """Peaks over the ticks seen: |e| [rad], |edot| [rad/s], |tau_cmd| / limit, |u| / u_max."""

    max_error: np.ndarray = field(default_factory=lambda: np.zeros(3))
    max_error_rate: np.ndarray = field(default_factory=lambda: np.zeros(3))
    peak_torque_ratio: float = 0.0
    peak_torque_ratio_planning: float = 0.0
    saturated_time: float = 0.0

    def add(self, out: ControlOutput, raw_tau: np.ndarray, tau_limit: np.ndarray,
            planning_limit: np.ndarray, dt: float) -> None:
        self.max_error = np.maximum(self.max_error, np.abs(out.e))
        self.max_error_rate = np.maximum(self.max_error_rate, np.abs(out.edot))
        self.peak_torque_ratio = max(self.peak_torque_ratio,
                                     float(np.max(np.abs(raw_tau) / tau_limit)))
        self.peak_torque_ratio_planning = max(
            self.peak_torque_ratio_planning, float(np.max(np.abs(out.tau_cmd) / planning_limit)))
        if np.any(out.saturated):
            self.saturated_time += dt


class JointController:
    """What runs every control period: reference lookup, law, effort, watchdog, braking.

    ``tick(t, q, qd, dt)`` returns the command for [t, t + dt); it integrates the effort of
    that period into ``effort`` and, in track mode, the peaks into ``stats``. After a
    protective stop it returns the braking law's command; ``brakes_due`` says when the
    caller should engage the holding brakes, ``record_brakes`` completes the report.
    """

    def __init__(self, schedule: ReferenceSchedule, settings: ControllerSettings | None = None,
                 config: AostpConfig | None = None, tau_limit: np.ndarray | None = None) -> None:
        self.settings = settings or ControllerSettings()
        self.config = config or default_config()
        self.law = ComputedTorqueLaw(self.config, self.settings.gains,
                                     self.settings.gradient_terms, self.settings.u_max)
        self.tau_limit = (np.abs(self.law.tau_per_volt) * self.law.u_max
                          if tau_limit is None else np.asarray(tau_limit, dtype=float))
        self.planning_limit = np.asarray(self.config.limits.tau_max, dtype=float)
        self.schedule = schedule
        self.monitor = ProtectiveStopMonitor(self.settings.stop)
        self.effort = EffortIntegrator()
        self.stats = TrackingStats()
        self.stop: StopReport | None = None
        self._brake_started: float | None = None
        self._brake_saturated = np.zeros(3)
        self._last_dt = 0.0
        #: added to the tick time in reports (the cycle's global clock) [s]
        self.time_offset = 0.0

    @property
    def stopped(self) -> bool:
        return self.stop is not None

    def reset_accounting(self) -> None:
        """Start new effort and statistics windows (e.g. per cycle phase)."""
        self.effort = EffortIntegrator()
        self.stats = TrackingStats()

    def set_schedule(self, schedule: ReferenceSchedule) -> None:
        self.schedule = schedule

    def tick(self, t: float, q: np.ndarray, qd: np.ndarray, dt: float) -> ControlOutput:
        """Command for the period [t, t + dt) [s] from the measured state (q, qd)."""
        self._last_dt = dt
        if self.stop is not None:
            return self._brake(t, q, qd)
        ref = self.schedule.at(t)
        out = self.law.command(ref, q, qd)
        raw_tau = (out.u_ff + out.du) * self.law.tau_per_volt
        self.effort.add(out.du, out.dtau, dt)
        self.stats.add(out, raw_tau, self.tau_limit, self.planning_limit, dt)
        saturated = out.saturated | (np.abs(raw_tau) > self.tau_limit)
        reason = self.monitor.update(dt, saturated, out.e)
        if reason is not None:
            self.stop = StopReport(reason, t + self.time_offset, np.array(q, dtype=float),
                                   np.array(qd, dtype=float))
            return self._brake(t, q, qd)
        return out

    def _brake(self, t: float, q: np.ndarray, qd: np.ndarray) -> ControlOutput:
        assert self.stop is not None
        if self._brake_started is None:
            self._brake_started = t
        m_plan = self.schedule.segments[self.schedule.segment_index(t)].planned_mass
        out = self.law.brake(q, qd, m_plan, self.settings.stop.brake_gain,
                             self.stop.q_trigger, self.stop.qd_trigger, t - self._brake_started)
        self._brake_saturated = np.where(out.saturated, self._brake_saturated + self._last_dt,
                                         0.0)
        return out

    def brakes_due(self, t: float, qd: np.ndarray) -> bool:
        """True when the braking phase is over: at rest, the braking time is used up, or the
        drives cannot hold the arm (a joint saturated longer than ``saturation_time_s`` while
        braking: the brakes then engage at once, a category-0 fallback)."""
        if self.stop is None or self.stop.t_brakes is not None:
            return False
        s = self.settings.stop
        at_rest = float(np.max(np.abs(qd))) < s.rest_velocity
        started = self._brake_started if self._brake_started is not None else t
        overloaded = bool(np.any(self._brake_saturated > s.saturation_time_s + 1e-12))
        return at_rest or overloaded or (t - started) >= s.max_brake_time_s - 1e-12

    def record_brakes(self, t: float, q: np.ndarray, qd: np.ndarray) -> None:
        """Note that the holding brakes engaged at t with the speed the arm still had."""
        assert self.stop is not None
        speed = float(np.max(np.abs(qd)))
        s = self.settings.stop
        self.stop = StopReport(self.stop.reason, self.stop.t_trigger, self.stop.q_trigger,
                               self.stop.qd_trigger, t, np.array(q, dtype=float), speed,
                               controlled=speed < s.rest_velocity)
