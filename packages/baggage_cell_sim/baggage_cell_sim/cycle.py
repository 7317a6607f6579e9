"""One full cell cycle in simulation, without ROS.

Phases (global time from 0 at the start of the pick-up dwell):

1. pick-up dwell (strapping, pickup_dwell_s of cell_constants.yaml): the arm holds theta_0;
   the bag still rests on the lift, so plant and controller carry no payload;
2. motion: the bag (TRUE mass in the plant, PLANNED mass in the controller) along the stage-0
   reference; at t_1 (motion time) ``on_t1(state, t_1)`` may return a stage-1 reference
   (a :class:`Trajectory`, or ``(trajectory, planned_mass)``) that takes over at exactly t_1;
3. drop dwell (cutting the straps, default 0.45 s): the reference holds theta_f, the bag is
   still held (released at the end of the dwell);
4. return along theta_R empty (payload 0 in plant and controller).

The controller ticks at ``controller.rate_hz`` with a zero-order hold; extra ticks are
inserted at t_1 and t_f so the switch and the end of the motion happen at exact times. The
control effort of the motion phase (t_0 .. t_f, as (10.1)-(10.12)) is the headline figure;
each phase's effort is also reported. A protective stop ends the cycle after the arm is at
rest with the brakes engaged.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from aostp_common.config_schema import (
    NONNEGATIVE,
    POSITIVE,
    CellConstants,
    Invalid,
    build,
    load,
    setting,
)
from aostp_planner.config import AostpConfig, default_config
from aostp_planner.model.dynamics import motor_torque_limits
from aostp_planner.model.kinematics import tcp_position
from aostp_planner.trajectory import Trajectory
from baggage_cell_sim.controller import (
    ControllerSettings,
    EffortIntegrator,
    JointController,
    ReferenceSchedule,
    StopReport,
    TrackingStats,
)
from baggage_cell_sim.plant import Plant, PlantState, resolve_torque_limit

CONFIG_FILE = Path(__file__).resolve().parent / "config" / "cell.yaml"
_EPS = 1e-9


# -- configuration (schema: aostp_common.config_schema) --------------------------------------
@dataclass(frozen=True)
class CycleSettings:
    """Dwell times [s], correction time t_1 [s], final-position tolerance [rad].

    pickup_dwell_s and t_1_s are the shared constants of cell_constants.yaml.
    """

    pickup_dwell_s: float = setting("s", shared="pickup_dwell_s")
    drop_dwell_s: float = setting("s", NONNEGATIVE)
    t_1_s: float = setting("s", shared="t_1_s")
    position_tolerance_rad: float = setting("rad", POSITIVE)


@dataclass(frozen=True)
class PlantSettings:
    """RK4 rate [Hz] and actuator torque limit ("motor", "planning" or 3 numbers [N m])."""

    rate_hz: float = setting("Hz", POSITIVE)
    torque_limit: str | tuple[float, float, float] = setting("N m", POSITIVE,
                                                             choices=("motor", "planning"))


@dataclass(frozen=True)
class CellConfig:
    """Everything :func:`run_cycle` needs besides the trajectories and masses."""

    cycle: CycleSettings = setting()
    plant: PlantSettings = setting()
    controller: ControllerSettings = setting()

    def check_config(self) -> None:
        ratio = self.plant.rate_hz / self.controller.rate_hz
        if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
            raise Invalid("plant.rate_hz", "must be an integer multiple of controller.rate_hz, "
                          f"got {self.plant.rate_hz} / {self.controller.rate_hz}")


def parse_cell_config(data: Any, *, source: str | Path | None = None,
                      constants: CellConstants | None = None) -> CellConfig:
    """Validate a mapping shaped like ``config/cell.yaml`` into a :class:`CellConfig`."""
    return build(CellConfig, data, root="cell", source=source, constants=constants)


def load_cell_config(path: str | Path | None = None,
                     constants: CellConstants | None = None) -> CellConfig:
    """Load ``config/cell.yaml`` (or ``path``) into a typed :class:`CellConfig`."""
    return load(CellConfig, Path(path) if path is not None else CONFIG_FILE, root="cell",
                constants=constants)


# -- results ----------------------------------------------------------------------------------
@dataclass(frozen=True)
class MotionState(PlantState):
    """The plant state handed to ``on_t1``, with the measured history since t_0.

    history: t [s] (N,), q [rad] (3, N), qd [rad/s] (3, N), tau [N m] (3, N) applied.
    """

    history: dict[str, np.ndarray] = field(default_factory=dict)


@dataclass
class PhaseResult:
    """Effort and peaks of one phase."""

    name: str
    t_start: float
    t_end: float
    effort: EffortIntegrator
    stats: TrackingStats


@dataclass
class CycleResult:
    """Figures of one simulated cycle (times in s, errors in rad, effort V^2 s / (N m)^2 s).

    control_effort*: the motion phase t_0 .. t_f (10.1)-(10.12), per joint and total;
    ``phases`` holds every phase's own effort. final_position_error = q(t_f) - theta_f
    (after a protective stop: the rest position - theta_f); settled_position_error the same
    at the end of the drop dwell. peak_torque_ratio = max |commanded torque| / actuator
    limit (> 1: the command was clipped); peak_torque_ratio_planning = max |applied torque|
    / planning limit tau_max.
    """

    true_mass: float
    planned_mass: float
    motion_time: float
    return_time: float | None
    cycle_time: float | None
    control_effort: np.ndarray
    control_effort_total: float
    control_effort_torque: np.ndarray
    control_effort_torque_total: float
    final_position_error: np.ndarray
    final_tcp_error_m: float
    settled_position_error: np.ndarray | None
    max_tracking_error: np.ndarray
    peak_torque_ratio: float
    peak_torque_ratio_planning: float
    switched: bool
    switch_time: float | None
    anomalies: list[str]
    protective_stop: bool
    stop: StopReport | None
    phases: dict[str, PhaseResult]
    time_series: dict[str, np.ndarray] | None = None

    def summary(self) -> dict[str, Any]:
        """JSON-ready figures."""
        return {
            "true_mass": self.true_mass,
            "planned_mass": self.planned_mass,
            "motion_time": self.motion_time,
            "return_time": self.return_time,
            "cycle_time": self.cycle_time,
            "control_effort": self.control_effort.tolist(),
            "control_effort_total": self.control_effort_total,
            "control_effort_torque": self.control_effort_torque.tolist(),
            "control_effort_torque_total": self.control_effort_torque_total,
            "final_position_error": self.final_position_error.tolist(),
            "final_tcp_error_m": self.final_tcp_error_m,
            "max_tracking_error": self.max_tracking_error.tolist(),
            "peak_torque_ratio": self.peak_torque_ratio,
            "peak_torque_ratio_planning": self.peak_torque_ratio_planning,
            "switched": self.switched,
            "switch_time": self.switch_time,
            "anomalies": list(self.anomalies),
            "protective_stop": self.protective_stop,
            "stop_reason": self.stop.reason if self.stop else None,
        }


OnT1 = Callable[[MotionState, float], "Trajectory | tuple[Trajectory, float] | None"]


# -- the cycle --------------------------------------------------------------------------------
class _Runner:
    def __init__(self, cell: CellConfig, config: AostpConfig, plant: Plant,
                 controller: JointController, record: bool) -> None:
        self.cell = cell
        self.config = config
        self.plant = plant
        self.ctrl = controller
        self.record = record
        self.rows: list[tuple] = []
        self.dt = 1.0 / cell.controller.rate_hz
        self.stopped_and_braked = False

    def phase(self, name: str, offset: float, t_from: float, t_end: Callable[[], float],
              events: dict[float, Callable[[float], None]] | None = None,
              keep: list[tuple] | None = None) -> PhaseResult:
        """Tick from local time t_from to t_end() (re-read every tick); global = offset + t."""
        self.ctrl.reset_accounting()
        self.ctrl.time_offset = offset
        events = dict(events or {})
        grid = lambda k: t_from + k * self.dt  # noqa: E731
        self.ctrl.schedule.prepare(np.arange(t_from, t_end() + self.dt, self.dt))
        k, t = 0, t_from
        while self.ctrl.stopped or t < t_end() - _EPS:
            # once stopped, keep braking past the phase end until the brakes engage
            for ev in [e for e in events if abs(e - t) < _EPS]:
                events.pop(ev)(t)
            state = self.plant.state
            pending = [e for e in events if e > t + _EPS]
            ends = [] if self.ctrl.stopped else [t_end(), *pending]
            t_next = min([grid(k + 1), *ends])
            h = t_next - t
            out = self.ctrl.tick(t, state.q, state.qd, h)
            step = self.plant.step(out.tau_cmd, h)
            if self.record:
                self.rows.append((offset + t, name, state.q, state.qd, out.u, out.du,
                                  step.tau_applied, out.e))
            if keep is not None:
                keep.append((t, state.q, state.qd, step.tau_applied))
            if abs(t_next - grid(k + 1)) < _EPS:
                k += 1
                t_next = grid(k)
            t = t_next
            if self.ctrl.stopped:
                after = self.plant.state
                if self.ctrl.brakes_due(t, after.qd):
                    self.ctrl.record_brakes(offset + t, after.q, after.qd)
                    self.plant.engage_brakes()
                    self.stopped_and_braked = True
                    break
        return PhaseResult(name, offset + t_from, offset + t, self.ctrl.effort, self.ctrl.stats)

    def series(self) -> dict[str, np.ndarray]:
        if not self.rows:
            return {}
        cols = list(zip(*self.rows, strict=True))
        names = ("t", "phase", "q", "qd", "u", "du", "tau", "e")
        out: dict[str, np.ndarray] = {}
        for n, c in zip(names, cols, strict=True):
            out[n] = np.array(c) if n in ("t", "phase") else np.array(c).T
        return out


def run_cycle(
    stage0: Trajectory,
    planned_mass: float,
    true_mass: float,
    return_trajectory: Trajectory | None,
    *,
    on_t1: OnT1 | None = None,
    cell: CellConfig | None = None,
    config: AostpConfig | None = None,
    initial_state: PlantState | None = None,
    record: bool = False,
) -> CycleResult:
    """Simulate pick-up dwell, motion (optionally switched at t_1), drop dwell and return.

    planned_mass [kg] is what the stage-0 feed-forward assumes (the mean of its mass model);
    true_mass [kg] is the bag in the plant. ``return_trajectory=None`` stops after the drop
    dwell (cycle_time then covers pick-up, motion and drop only).
    """
    cell = cell or load_cell_config()
    config = config or stage0.config or default_config()
    theta_0 = stage0.kinematic_state(stage0.t_start)[0][:, 0]
    if initial_state is None:
        initial_state = PlantState(0.0, theta_0, np.zeros(3))
    plant = Plant(0.0, initial_state.q, initial_state.qd, rate_hz=cell.plant.rate_hz,
                  torque_limit=cell.plant.torque_limit, config=config)
    tau_limit = np.minimum(resolve_torque_limit(cell.plant.torque_limit, config),
                           motor_torque_limits(config.robot, cell.controller.u_max))
    anomalies: list[str] = []
    phases: dict[str, PhaseResult] = {}

    # 1. pick-up dwell: hold theta_0 without payload
    ctrl = JointController(ReferenceSchedule(stage0, 0.0), cell.controller, config, tau_limit)
    run = _Runner(cell, config, plant, ctrl, record)
    t0 = stage0.t_start
    dwell = cell.cycle.pickup_dwell_s
    if dwell > 0.0:
        phases["pickup"] = run.phase("pickup", dwell - t0, t0 - dwell, lambda: t0)

    # 2. motion
    motion_schedule = ReferenceSchedule(stage0, planned_mass)
    ctrl.set_schedule(motion_schedule)
    plant.set_payload(true_mass)
    offset = dwell - t0
    history: list[tuple] = []
    switch: dict[str, float] = {}

    def at_t1(t: float) -> None:
        assert on_t1 is not None
        s = plant.state
        hist = {"t": np.array([r[0] for r in history]),
                "q": np.array([r[1] for r in history]).T.reshape(3, -1),
                "qd": np.array([r[2] for r in history]).T.reshape(3, -1),
                "tau": np.array([r[3] for r in history]).T.reshape(3, -1)}
        answer = on_t1(MotionState(t, s.q, s.qd, hist), t)
        if answer is None:
            return
        traj, mass = answer if isinstance(answer, tuple) else (answer, planned_mass)
        if abs(traj.t_start - t) > 1e-6:
            anomalies.append(f"stage-1 reference rejected: it starts at {traj.t_start} s, "
                             f"not at t_1 = {t} s")
            return
        try:
            motion_schedule.accept(traj, mass, t)
        except ValueError as exc:
            anomalies.append(f"stage-1 reference rejected: {exc}")
            return
        switch["t"] = t
        remaining = np.arange(t, motion_schedule.t_end + run.dt, run.dt)
        motion_schedule.prepare(remaining)

    t_1 = t0 + cell.cycle.t_1_s
    events = {t_1: at_t1} if on_t1 is not None and t_1 < stage0.t_end else {}
    if not run.stopped_and_braked:
        phases["motion"] = run.phase("motion", offset, t0, lambda: motion_schedule.t_end,
                                     events, keep=history if on_t1 is not None else None)
    motion = phases.get("motion")
    t_f = motion_schedule.t_end
    theta_f = motion_schedule.theta_f
    end_state = plant.state
    final_err = end_state.q - theta_f
    tcp_err = float(np.linalg.norm(tcp_position(config.robot, end_state.q)
                                   - tcp_position(config.robot, theta_f)))
    motion_stats = motion.stats if motion else TrackingStats()
    motion_effort = motion.effort if motion else EffortIntegrator()
    if not ctrl.stopped:
        worst = int(np.argmax(np.abs(final_err)))
        if abs(final_err[worst]) > cell.cycle.position_tolerance_rad:
            anomalies.append(f"final position error joint {worst + 1} {final_err[worst]:+.4f} rad "
                             f"(> {cell.cycle.position_tolerance_rad} rad)")
        if motion_stats.saturated_time > 0.0:
            anomalies.append(f"torque saturation for {1e3 * motion_stats.saturated_time:.0f} ms "
                             "during the motion")

    # 3. drop dwell: hold theta_f with the bag, released at the end
    settled: np.ndarray | None = None
    drop = cell.cycle.drop_dwell_s
    if not ctrl.stopped and drop > 0.0:
        phases["drop"] = run.phase("drop", offset, t_f, lambda: t_f + drop)
        settled = plant.state.q - theta_f
    t_global = dwell + (t_f - t0) + (drop if "drop" in phases else 0.0)

    # 4. return empty
    return_time: float | None = None
    if not ctrl.stopped and return_trajectory is not None:
        plant.set_payload(0.0)
        ctrl.set_schedule(ReferenceSchedule(return_trajectory, 0.0))
        r0 = return_trajectory.t_start
        phases["return"] = run.phase("return", t_global - r0, r0,
                                     lambda: return_trajectory.t_end)
        return_time = return_trajectory.duration
        t_global += return_time

    stop = ctrl.stop
    if stop is not None:
        anomalies.append(f"protective stop: {stop.reason}")
        if not stop.controlled:
            anomalies.append(f"holding brakes engaged at {stop.speed_at_brakes:.3f} rad/s")
    peak = max((p.stats.peak_torque_ratio for p in phases.values()), default=0.0)
    peak_plan = max((p.stats.peak_torque_ratio_planning for p in phases.values()), default=0.0)
    return CycleResult(
        true_mass=float(true_mass),
        planned_mass=float(planned_mass),
        motion_time=t_f - t0,
        return_time=return_time,
        cycle_time=None if stop is not None else t_global,
        control_effort=motion_effort.voltage.copy(),
        control_effort_total=motion_effort.total_voltage,
        control_effort_torque=motion_effort.torque.copy(),
        control_effort_torque_total=motion_effort.total_torque,
        final_position_error=final_err,
        final_tcp_error_m=tcp_err,
        settled_position_error=settled,
        max_tracking_error=motion_stats.max_error.copy(),
        peak_torque_ratio=peak,
        peak_torque_ratio_planning=peak_plan,
        switched="t" in switch,
        switch_time=switch.get("t"),
        anomalies=anomalies,
        protective_stop=stop is not None,
        stop=stop,
        phases=phases,
        time_series=run.series() if record else None,
    )
