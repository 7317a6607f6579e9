"""The simulated cell as the controller node runs it: plant, joint controller, sensors and the
per-bag sequence, advanced one control tick at a time (pure Python, no ROS).

:mod:`baggage_cell_sim.cycle` simulates a whole cycle in one call with the references known in
advance; here the references arrive while the simulation runs (from the planner over DDS), so
the same pieces (:class:`Plant`, :class:`JointController`, :class:`ReferenceSchedule`,
:class:`EffortIntegrator`, the protective stop) are driven tick by tick and the sequence is a
small state machine. Per bag (times in s on the cell's clock, sim or wall):

1. ``pickup``: AT_PICKUP at t_a; the arm holds theta_0 empty for the pick-up dwell (strapping).
   A stage-0 reference for the tag is checked on arrival (:mod:`reference_check`).
2. at t_a + dwell: an accepted reference starts at its start_time t_0 (PICKED at t_0); a
   rejected one, none by t_a + dwell + grace, or the planner's MANUAL_HANDLING verdict sends
   the bag to manual handling (MANUAL_HANDLING + report with its ``manual_cause``, the arm
   never moves).
3. ``motion``: plant with the TRUE mass, feed-forward with the planned mass; in scenarios 5
   and 6 a stage-1 reference that arrived and passed the checks before t_1 = t_0 + t_1_s takes
   over at exactly t_1, else stage 0 continues (``stage1_outcome`` says why: the planner's
   NO_CORRECTION verdict, or LATE, then also late_correction).

Lockstep (sim time, docs/lockstep.md): the simulation does not advance (:attr:`paused`) at the
end of the dwell until the stage-0 reference or a MANUAL_HANDLING verdict arrived, at
t_1 - delta until the stage-1 reference or a NO_CORRECTION verdict arrived, while no bag is in
the cell and the next expected one has not arrived or intake is held, and while the caller
freezes it (``freeze``: a node restart); the caller enforces a wall-clock failure timeout
(:meth:`lockstep_timeout`). Without lockstep, real-time rules apply: a bag whose dwell ended
without a reference while the planner is not available waits at the pick-up and gets a new
dwell once it is back (:attr:`planner_available`).
4. DROPPED at t_f; ``drop`` dwell holding theta_f with the bag; release; ``return`` empty along
   theta_R; the :class:`BagReport`. The return starts where the arm is: after a bag whose
   final target is the nominal end point, the planner's nominal return; after a corrected
   target (a vision correction), the return the planner published with the bag's tag from
   that target at DROPPED (:meth:`offer_return`). Until it is there the arm holds the target empty
   (lockstep: the simulation waits; real time: at most ``grace_s``); without one (the
   lockstep failure timeout, or the grace) the nominal return runs from the arm's point, an
   anomaly.
5. A protective stop brakes the arm to rest; PROTECTIVE_STOP, the report (protective_stop and
   manual_handling set: the bag is taken off by hand), then the arm is recovered to theta_0 at
   rest (simulated operator recovery) and the cell goes on.

Sensors: the controller sees encoder angles and tachometer velocities
(:class:`MeasurementSimulator`, re-seeded per bag from (seed, bag number), so the draws of a
bag do not depend on how many idle ticks came before it) and the plant receives the commanded
torque plus actuator noise;
joint-state samples carry the measured q, qd and the commanded torque averaged over the
sample period (zero-order hold), every ``joint_state_every`` ticks.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from aostp_common.scenarios import SCENARIOS
from aostp_common.verdicts import (
    Cause,
    ManualCause,
    MassInformation,
    Stage1Outcome,
    TargetInformation,
    Verdict,
)
from aostp_planner.config import AostpConfig
from aostp_planner.model.dynamics import motor_torque_limits
from aostp_planner.trajectory import Trajectory
from baggage_cell_sim.controller import JointController, ReferencePoint, ReferenceSchedule
from baggage_cell_sim.cycle import CellConfig
from baggage_cell_sim.measurement import MeasurementSimulator
from baggage_cell_sim.plant import Plant, resolve_torque_limit
from baggage_cell_sim.reference_check import (
    CheckedReference,
    ReferenceRejected,
    arm_state_at,
    check_reference,
)

_EPS = 1e-9

AT_PICKUP, PICKED, DROPPED, MANUAL_HANDLING, PROTECTIVE_STOP = range(5)
"""Event codes, equal to the BagEvent constants."""

SAME_TARGET_RAD = 1e-7
"""A final target within this of the nominal end point [rad, per joint] takes the nominal
return (the planner plans a per-target return beyond 1e-9 rad: return_motion.py)."""
RETURN_MATCH_RAD = 1e-6
"""A bag's return must start at its final target within this [rad, per joint]."""
STAGE_RETURN = 2
"""SplineTrajectory.STAGE_RETURN."""

STAGE1_WINDOW_AFTER_S = 0.15
"""The stage-1 window lasts this long past t_1 [s]: late estimates and the planner's
watchdog (grace 0.1 s) are decided in it (free-running sim time runs at real time there)."""


@dataclass(frozen=True)
class Event:
    """A bag event: code (AT_PICKUP..PROTECTIVE_STOP), tag, time [s], reason."""

    code: int
    tag: str
    t: float
    reason: str = ""


@dataclass(frozen=True)
class JointSample:
    """One joint-state sample: time [s], measured q [rad], qd [rad/s], commanded tau [N m]."""

    t: float
    q: np.ndarray
    qd: np.ndarray
    tau: np.ndarray


@dataclass
class BagReport:
    """The figures of one bag (the CycleReport fields; times s, effort V^2 s)."""

    tag: str
    scenario: int
    true_mass_kg: float
    known_mass_mean_kg: float = math.nan
    known_mass_stddev_kg: float = math.nan
    knowledge: str = ""
    mass_information: MassInformation = MassInformation.PRIOR     # of the final trajectory
    target_information: TargetInformation = TargetInformation.NOMINAL
    stage0_mass_information: MassInformation = MassInformation.PRIOR
    stage0_latency_s: float = math.nan      # the stage-0 verdict's wall latency (NaN: none)
    method: int = 0
    motion_time_s: float = 0.0
    cycle_time_s: float = 0.0
    # the time budget: cycle_time_s = pickup_dwell_s + reference_wait_s + motion_time_s
    # + drop_dwell_s + return_wait_s + return_time_s (:meth:`CellRuntime._fill_budget`)
    pickup_dwell_s: float = 0.0
    reference_wait_s: float = 0.0
    drop_dwell_s: float = 0.0
    return_wait_s: float = 0.0
    return_time_s: float = 0.0
    control_effort: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])
    control_effort_total: float = 0.0
    final_position_error_rad: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])
    peak_torque_ratio: float = 0.0
    late_correction: bool = False
    protective_stop: bool = False
    manual_handling: bool = False
    manual_cause: ManualCause = ManualCause.NONE
    stage1_outcome: Stage1Outcome = Stage1Outcome.NONE
    anomalies: list[str] = field(default_factory=list)
    t_end: float = 0.0




@dataclass(frozen=True)
class VerdictInfo:
    """What a planner verdict said it knew (``PlannerVerdict``'s typed fields; latency s)."""

    mass_information: MassInformation = MassInformation.PRIOR
    target_information: TargetInformation = TargetInformation.NOMINAL
    wall_latency_s: float = math.nan


#: ``CycleReport.knowledge`` of a per-bag scenario (8), from the final answer's typed fields.
MASS_KNOWLEDGE = {
    MassInformation.PRIOR: "prior (robust theta_0R)",
    MassInformation.BSM_EARLY: "bsm weight (early)",
    MassInformation.BSM_AT_PICKUP: "bsm weight (late)",
    MassInformation.FLIGHT_DISTRIBUTION: "flight statistics",
    MassInformation.FLIGHT_STATISTICS: "running flight statistics",
    MassInformation.ESTIMATE: "estimate at t_1",
    MassInformation.SERVICE_REQUEST: "service request",
}
TARGET_KNOWLEDGE = {
    TargetInformation.NOMINAL: "",
    TargetInformation.VISION_BEFORE_T0: ", vision correction before t_0",
    TargetInformation.VISION_MID_MOTION: ", vision correction at t_1",
    TargetInformation.REQUEST: ", requested target",
}


def knowledge_text(info: VerdictInfo) -> str:
    """The knowledge string of a per-bag answer, e.g. "bsm weight (late), vision correction
    before t_0" (the scenario table's wording of scenarios 1..7)."""
    return MASS_KNOWLEDGE[info.mass_information] + TARGET_KNOWLEDGE[info.target_information]


def _enum_or(enum: type, value: int, default: Any) -> Any:
    try:
        return enum(int(value))
    except ValueError:
        return default


@dataclass
class _Bag:
    tag: str
    true_mass: float
    t_pickup: float
    number: int = 0                # 1 for the first bag the cell takes
    phase: str = "pickup"
    stage0: CheckedReference | None = None
    stage0_rejection: str = ""
    stage0_verdict: Verdict | None = None
    stage0_info: VerdictInfo | None = None
    stage0_deadline_missed: bool = False
    stage1: CheckedReference | None = None
    stage1_decided: bool = False   # stage 1 accepted, rejected, or NO_CORRECTION said
    stage1_outcome: Stage1Outcome = Stage1Outcome.NONE
    stage1_verdict: Verdict | None = None
    stage1_info: VerdictInfo | None = None
    stage1_deadline_missed: bool = False
    manual_reason: str = ""        # why the bag must go to manual handling (decided)
    manual_cause: ManualCause = ManualCause.NONE
    waiting_for_planner: bool = False   # real time: dwell over, planner unavailable
    t0: float = math.nan
    t1: float = math.nan
    t_f: float = math.nan
    schedule: ReferenceSchedule | None = None
    report: BagReport | None = None
    switched: bool = False
    t_release: float = math.nan      # end of the drop dwell (the bag is released)
    t_return_start: float = math.nan
    t_return_end: float = math.nan
    returns: list[Any] = field(default_factory=list)   # tagged return messages for this bag
    return_given_up: bool = False    # lockstep failure timeout while waiting for its return


class _HoldSchedule(ReferenceSchedule):
    """A schedule that only holds the end point of its trajectory (sampled once: speed)."""

    def __init__(self, trajectory: Trajectory, planned_mass: float) -> None:
        super().__init__(trajectory, planned_mass)
        self._point = super().sample([trajectory.t_end + 1.0])[0]

    def at(self, t: float) -> ReferencePoint:
        return self._point

    def prepare(self, times: np.ndarray) -> None:
        return None


class CellRuntime:
    """Steps the simulated cell; the caller publishes what :meth:`step` returns."""

    def __init__(self, *, cell: CellConfig, config: AostpConfig,
                 return_trajectory: Trajectory | None, scenario: int, t_start: float,
                 seed: int | None = 0, noise: bool = True,
                 joint_state_every: int = 2, grace_s: float = 0.5, lockstep: bool = False,
                 lockstep_delta_s: float = 0.02, expected_bags: int = 0,
                 enforce_wall_deadlines: bool = False) -> None:
        self.cell = cell
        self.config = config
        self.scenario = scenario
        spec = SCENARIOS.get(scenario)
        # whether a bag expects a stage-1 reference at t_1; CycleReport.knowledge per stage
        self.has_stage1 = spec is not None and spec.has_stage1
        self.knowledge = spec.report_knowledge if spec is not None else ""
        self.knowledge_stage1 = spec.report_knowledge_stage1 if spec is not None else ""
        # per-bag scenario (8): the knowledge string from the planner's typed verdicts
        self.per_bag = spec is not None and spec.per_bag
        self.dt = 1.0 / cell.controller.rate_hz
        self.grace_s = grace_s
        self.lockstep = lockstep
        self.delta_s = lockstep_delta_s
        self.expected_bags = expected_bags      # 0: unknown (lockstep idles at the caller's pace)
        self.enforce_wall_deadlines = enforce_wall_deadlines
        self.seed = seed
        self.joint_state_every = joint_state_every
        self.theta_0 = np.asarray(config.problem.nominal.theta_0, dtype=float)
        # the planner's empty return motion (t_start 0); None until it arrives: no bag is
        # taken without it (lockstep: sim time waits for it)
        self.return_trajectory = return_trajectory
        self.return_missing = False   # lockstep failure timeout: bags go to manual handling
        self.tau_limit = np.minimum(resolve_torque_limit(cell.plant.torque_limit, config),
                                    motor_torque_limits(config.robot, cell.controller.u_max))
        self.sensors = MeasurementSimulator(seed=seed) if noise else None
        self.queue: deque[tuple[str, float]] = deque()
        self.queued: set[str] = set()
        self.bag: _Bag | None = None
        self.hold_intake = False   # True: no new bag is taken (a node the bags need is not ready)
        self.planner_available = True   # real time: False while the planner is not live
        self.freeze = ""           # lockstep: non-empty = the caller holds sim time (the reason)
        self.bags_taken = 0
        self.bags_done = 0
        self.ticks = 0
        self._phase_t0 = float(t_start)
        self._phase_k = 0
        self._js_acc: list[tuple[float, np.ndarray, np.ndarray, np.ndarray, float]] = []
        self._samples_out: list[JointSample] = []
        self.now = float(t_start)
        self._reset_arm()

    # -- arm -------------------------------------------------------------------------------------
    def _reset_arm(self) -> None:
        self.plant = Plant(0.0, self.theta_0, rate_hz=self.cell.plant.rate_hz,
                           torque_limit=self.cell.plant.torque_limit, config=self.config,
                           t0=self.now)
        self.ctrl = JointController(self._hold_schedule(), self.cell.controller, self.config,
                                    self.tau_limit)

    def _hold_schedule(self) -> ReferenceSchedule:
        """A reference holding theta_0 at rest, empty (where every return motion ends).

        A constant B-spline path at theta_0 (beta = 1 1/s^2: 1 s long) that ended 1 s ago:
        its end point is theta_0 with zero velocity and acceleration, the same point as the
        end of the return motion.
        """
        k = self.config.problem.n_coefficients
        held = Trajectory(np.ones(k), np.repeat(self.theta_0[:, None], k, axis=1),
                          self.now - 2.0, 0.0, self.config)
        return _HoldSchedule(held, 0.0)

    def set_return_trajectory(self, trajectory: Trajectory) -> None:
        """The planner's nominal return motion (checked by the caller; t_start is ignored)."""
        self.return_trajectory = trajectory

    def offer_return(self, msg: Any) -> str:
        """A return motion with a bag's tag (from its corrected target) arrived: kept for the
        bag in hand, checked when its return starts; returns what was done (a note)."""
        bag = self.bag
        if bag is None or msg.tag_number != bag.tag or bag.phase == "return":
            return "ignored: not the bag in hand"
        bag.returns.append(msg)
        return "return for the bag's target kept"

    def _needs_own_return(self, bag: _Bag) -> bool:
        """True if the bag's final target is not the nominal end point (a vision correction)."""
        assert bag.schedule is not None
        nominal = np.asarray(self.config.problem.nominal.theta_f, dtype=float)
        return bool(np.max(np.abs(bag.schedule.theta_f - nominal)) > SAME_TARGET_RAD)

    def _own_return(self, bag: _Bag) -> Trajectory | None:
        """The bag's tagged return that passes the checks from its final target, or None."""
        assert bag.schedule is not None
        target = bag.schedule.theta_f
        for msg in list(reversed(bag.returns)):
            try:
                checked = check_reference(msg, config=self.config, tag_number=bag.tag,
                                          stage=STAGE_RETURN, theta_start=target)
            except ReferenceRejected as exc:
                self._anomaly(bag, f"return reference rejected: {exc}")
                bag.returns.remove(msg)
                continue
            traj = checked.trajectory
            start = traj.kinematic_state(traj.t_start)[0][:, 0]
            if np.max(np.abs(start - target)) <= RETURN_MATCH_RAD:
                return traj
        return None

    @property
    def awaits_return(self) -> bool:
        """True while the bag in hand's drop dwell is over and its own return is missing."""
        bag = self.bag
        if bag is None or bag.phase != "drop" or bag.return_given_up:
            return False
        if self.now < bag.t_f + self.cell.cycle.drop_dwell_s - _EPS:
            return False
        return self._needs_own_return(bag) and self._own_return(bag) is None

    def _start_phase(self, schedule: ReferenceSchedule | None, t_until: float | None) -> None:
        self._flush_samples()
        self._phase_t0 = self.now
        self._phase_k = 0
        if schedule is not None:
            self.ctrl.set_schedule(schedule)
            if t_until is not None:
                n = int(math.ceil((t_until - self.now) / self.dt)) + 2
                schedule.prepare(self.now + np.arange(max(n, 1)) * self.dt)

    def set_clock(self, t: float) -> None:
        """Move the cell's clock to ``t`` [s] while no bag is in it (real time: the wall clock
        at the start of the run, so the idle wait for the nodes is not stepped through)."""
        if self.bag is not None:
            raise RuntimeError("set_clock with a bag in the cell")
        self._flush_samples()
        self._samples_out = []
        self.now = self._phase_t0 = float(t)
        self._phase_k = 0

    # -- inputs ----------------------------------------------------------------------------------
    @property
    def busy(self) -> bool:
        """True while a bag is in the cell or waiting."""
        return self.bag is not None or bool(self.queue)

    def enqueue(self, tag: str, true_mass_kg: float) -> bool:
        """A bag arrives at the cell (once per tag); False for a duplicate."""
        if not tag or tag in self.queued:
            return False
        self.queued.add(tag)
        self.queue.append((tag, float(true_mass_kg)))
        return True

    def offer_reference(self, msg: Any) -> str:
        """A SplineTrajectory-like message arrived; returns what was done with it (a note)."""
        bag = self.bag
        if bag is None or msg.tag_number != bag.tag:
            return "ignored: not the bag in hand"
        stage = int(msg.stage)
        if stage == 0 and bag.phase == "pickup":
            try:
                bag.stage0 = check_reference(msg, config=self.config, tag_number=bag.tag,
                                             stage=0, theta_start=self.plant.state.q,
                                             not_before_s=self.now - 0.5 * self.dt)
                bag.stage0_rejection = ""
                return "stage 0 accepted"
            except ReferenceRejected as exc:
                bag.stage0, bag.stage0_rejection = None, f"stage-0 reference rejected: {exc}"
                return bag.stage0_rejection
        if stage == 1 and bag.phase == "motion" and not bag.stage1_decided:
            if self.now > bag.t1 + _EPS:
                self._anomaly(bag, "stage-1 reference arrived after t_1")
                return "stage 1 too late"
            assert bag.schedule is not None
            th, qd, _ = bag.stage0.trajectory.kinematic_state(bag.t1)  # type: ignore[union-attr]
            # where the arm will be at t_1 (a stage 1 from the measured state starts there)
            arm = arm_state_at(bag.stage0.trajectory, self.now,  # type: ignore[union-attr]
                               self.plant.state.q, self.plant.state.qd, bag.t1)
            try:
                bag.stage1 = check_reference(msg, config=self.config, tag_number=bag.tag,
                                             stage=1, theta_start=th[:, 0],
                                             thetadot_start=qd[:, 0], start_time_s=bag.t1,
                                             not_before_s=self.now - 0.5 * self.dt,
                                             arm_theta=arm[0], arm_thetadot=arm[1])
                bag.stage1_decided = True
                return "stage 1 accepted"
            except ReferenceRejected as exc:
                self._anomaly(bag, f"stage-1 reference rejected: {exc}")
                bag.stage1_decided = True
                bag.stage1_outcome = Stage1Outcome.REJECTED
                return f"stage-1 reference rejected: {exc}"
        return f"ignored: stage {stage} during {bag.phase}"

    def on_verdict(self, tag: str, stage: int, verdict: int, cause: int = Cause.NONE,
                   deadline_missed: bool = False, reason: str = "", *,
                   mass_information: int = MassInformation.PRIOR,
                   target_information: int = TargetInformation.NOMINAL,
                   wall_latency_s: float = math.nan) -> None:
        """The planner's typed verdict (``PlannerVerdict``) for a tag and stage.

        Stage 0 MANUAL_HANDLING during the pick-up decides manual handling (cause OVER_LIMIT
        or PLANNER_REFUSED); stage 1 NO_CORRECTION during the motion before t_1 decides that
        stage 0 continues. ``deadline_missed`` is kept for :attr:`enforce_wall_deadlines`.
        A verdict for another tag, or too late for its phase, is ignored - except that the
        first stage-0 verdict of the bag in hand is kept for its CycleReport's
        ``stage0_mass_information`` / ``stage0_latency_s`` (and the final trajectory's
        ``mass_information`` / ``target_information``: the applied stage-1 verdict's, else the
        stage-0 verdict's) even when it arrives after the motion started. Unknown enum values
        count as PRIOR / NOMINAL.
        """
        bag = self.bag
        if bag is None or bag.tag != tag:
            return
        verdict = Verdict(int(verdict))
        info = VerdictInfo(_enum_or(MassInformation, mass_information, MassInformation.PRIOR),
                           _enum_or(TargetInformation, target_information,
                                    TargetInformation.NOMINAL), float(wall_latency_s))
        if int(stage) == 0 and (bag.phase == "pickup" or bag.stage0_info is None):
            bag.stage0_info = info
        elif int(stage) == 1 and bag.phase == "motion" and not bag.switched:
            bag.stage1_info = info
        if int(stage) == 0 and bag.phase == "pickup":
            bag.stage0_verdict = verdict
            bag.stage0_deadline_missed = bool(deadline_missed)
            if verdict in (Verdict.MANUAL_HANDLING, Verdict.REFUSED) and not bag.manual_reason:
                bag.manual_reason = reason or "planner asked for manual handling"
                bag.manual_cause = (ManualCause.OVER_LIMIT if int(cause) == Cause.OVER_LIMIT
                                    else ManualCause.PLANNER_REFUSED)
        elif int(stage) == 1 and bag.phase == "motion" and not bag.switched:
            bag.stage1_verdict = verdict
            bag.stage1_deadline_missed = bool(deadline_missed)
            if verdict == Verdict.NO_CORRECTION and not bag.stage1_decided:
                bag.stage1_decided = True
                bag.stage1_outcome = Stage1Outcome.NO_CORRECTION

    def keep_stage0(self, outcome: Stage1Outcome, text: str) -> None:
        """The caller decides stage 1 of the bag in motion: none comes (a node restarted)."""
        bag = self.bag
        if bag is not None and bag.phase == "motion" and not bag.switched \
                and not bag.stage1_decided:
            bag.stage1_decided = True
            bag.stage1_outcome = outcome
            bag.stage1 = None
            self._anomaly(bag, text)

    def pending_pickup(self) -> Event | None:
        """The AT_PICKUP of the bag waiting for its stage-0 decision (to re-send), or None."""
        bag = self.bag
        if bag is None or bag.phase != "pickup" or bag.manual_reason or \
                bag.stage0 is not None or bag.stage0_rejection or bag.waiting_for_planner:
            return None
        return Event(AT_PICKUP, bag.tag, bag.t_pickup)

    @property
    def in_stage1_window(self) -> bool:
        """True from t_0 to t_0 + t_1 + STAGE1_WINDOW_AFTER_S in a stage-1 scenario (5, 6)."""
        bag = self.bag
        return (bag is not None and bag.phase == "motion" and self.has_stage1
                and bag.t0 - _EPS <= self.now < bag.t1 + STAGE1_WINDOW_AFTER_S)

    # -- lockstep --------------------------------------------------------------------------------
    @property
    def paused(self) -> bool:
        """Lockstep: the simulation waits here (see the module docstring; the caller times out)."""
        return bool(self.pause_reason)

    @property
    def pause_reason(self) -> str:
        """Lockstep: what the simulation waits for ('' = it may advance)."""
        if not self.lockstep:
            return ""
        if self.freeze:
            return self.freeze
        bag = self.bag
        if bag is None:
            if self.return_trajectory is None and not self.return_missing \
                    and (self.queue or self.expected_bags):
                return "return reference"
            if self.hold_intake:
                return "intake held: a node the bags need is not ready"
            if not self.queue and self.expected_bags and self.bags_taken < self.expected_bags:
                return "waiting for the next bag"
            return ""
        dwell_end = bag.t_pickup + self.cell.cycle.pickup_dwell_s
        if bag.phase == "pickup" and self.now >= dwell_end - _EPS:
            if bag.manual_reason:
                return ""
            if bag.stage0 is None and not bag.stage0_rejection:
                return "stage-0 reference"
            if self.enforce_wall_deadlines and bag.stage0 is not None \
                    and bag.stage0_verdict is None:
                return "stage-0 verdict (wall deadline enforced)"
            return ""
        # pause once the joint-state sample stamped t_1 - delta is out (one sample period
        # after it), so the estimator can deliver at t_1 - delta
        pause_at = min(bag.t1 - self.delta_s + self.joint_state_every * self.dt, bag.t1)
        if (bag.phase == "motion" and self.has_stage1 and not bag.switched
                and self.now >= pause_at - _EPS and self.now < bag.t1 + _EPS):
            if not bag.stage1_decided:
                return "stage-1 decision"
            if self.enforce_wall_deadlines and bag.stage1 is not None \
                    and bag.stage1_verdict is None:
                return "stage-1 verdict (wall deadline enforced)"
        if self.awaits_return:
            return "return reference for the bag's target"
        return ""

    @property
    def awaits_planner(self) -> bool:
        """Lockstep: paused for an answer of the planner (stage 0 or stage 1)."""
        reason = self.pause_reason
        return reason.startswith("stage-")

    def lockstep_timeout(self) -> None:
        """The caller's wall-clock failure timeout ran out: the fallback of the moment."""
        self.freeze = ""
        bag = self.bag
        if bag is None:
            self.hold_intake = False
            self.return_missing = self.return_trajectory is None
            return
        if bag.phase == "pickup" and bag.stage0 is None and not bag.stage0_rejection:
            bag.manual_reason = "no reference (lockstep failure timeout)"
            bag.manual_cause = ManualCause.NO_REFERENCE
        elif bag.phase == "pickup":
            bag.stage0_verdict = Verdict.REFERENCE     # enforced deadline: verdict lost
        elif bag.phase == "motion" and not bag.stage1_decided:
            bag.stage1_decided = True
            bag.stage1_outcome = Stage1Outcome.LATE
            self._anomaly(bag, "stage-1 reference missing at t_1 (lockstep failure timeout)")
            self._report(bag).late_correction = True
        elif bag.phase == "motion":
            bag.stage1_verdict = Verdict.REFERENCE
        elif bag.phase == "drop":
            bag.return_given_up = True

    # -- stepping --------------------------------------------------------------------------------
    def step(self) -> tuple[list[Event], list[JointSample], list[BagReport]]:
        """Advance by one control tick (or a sequence decision); what to publish."""
        events: list[Event] = []
        samples: list[JointSample] = []
        reports: list[BagReport] = []
        if self.paused:
            return events, samples, reports
        self._sequence(events, reports)
        if self.paused:
            return events, samples, reports
        self._tick(samples, events, reports)
        return events, samples, reports

    def _next_time(self) -> float:
        return self._phase_t0 + (self._phase_k + 1) * self.dt

    def _tick(self, samples: list[JointSample], events: list[Event],
              reports: list[BagReport]) -> None:
        t = self.now
        t_next = self._next_time()
        bag = self.bag
        limit = None
        if bag is not None and bag.phase == "motion" and bag.schedule is not None:
            limit = bag.schedule.t_end
            if not bag.switched and math.isfinite(bag.t1) and t < bag.t1 - _EPS:
                limit = min(limit, bag.t1)
        if limit is not None and t_next > limit + _EPS and limit > t + _EPS:
            t_next = limit
        h = t_next - t
        state = self.plant.state
        if self.sensors is not None:
            q_m, qd_m = self.sensors.measure(state.q, state.qd)
        else:
            q_m, qd_m = state.q, state.qd
        out = self.ctrl.tick(t, q_m, qd_m, h)
        tau = self.sensors.actuate(out.tau_cmd) if self.sensors is not None else out.tau_cmd
        self.plant.step(tau, h)
        self._js_acc.append((t, q_m, qd_m, out.tau_cmd, h))
        if len(self._js_acc) >= self.joint_state_every:
            self._flush_samples()
        samples.extend(self._samples_out)
        self._samples_out = []
        self.ticks += 1
        if abs(t_next - self._next_time()) < _EPS:
            self._phase_k += 1
            self.now = self._next_time() - self.dt
        else:                    # a shortened tick: restart the grid at the exact time
            self.now = t_next
            self._phase_t0, self._phase_k = t_next, 0
        if self.ctrl.stopped and self.ctrl.brakes_due(self.now, self.plant.state.qd):
            self.ctrl.record_brakes(self.now, self.plant.state.q, self.plant.state.qd)
            self.plant.engage_brakes()
            if bag is not None:
                self._protective_stop(bag, events, reports)
            else:
                self._reset_arm()

    def _flush_samples(self) -> None:
        """Close the current joint-state group: q, qd at its first tick, mean torque (ZOH)."""
        acc = self._js_acc
        if not acc:
            return
        weights = np.array([a[4] for a in acc])
        tau_mean = sum(a[3] * a[4] for a in acc) / float(np.sum(weights))
        self._samples_out.append(JointSample(acc[0][0], acc[0][1], acc[0][2], tau_mean))
        self._js_acc = []

    # -- the sequence ------------------------------------------------------------------------------
    def _sequence(self, events: list[Event], reports: list[BagReport]) -> None:
        if self.bag is None:
            if not self.queue or self.hold_intake or (self.return_trajectory is None
                                                      and not self.return_missing):
                return
            tag, mass = self.queue.popleft()
            self.bags_taken += 1
            self.bag = _Bag(tag, mass, self.now, number=self.bags_taken)
            if self.return_trajectory is None:     # the arm could not come back empty
                self.bag.manual_reason = "no return motion from the planner"
                self.bag.manual_cause = ManualCause.NO_REFERENCE
            if self.sensors is not None and self.seed is not None:
                self.sensors.rng = np.random.default_rng([int(self.seed), self.bags_taken])
            events.append(Event(AT_PICKUP, tag, self.now))
            self._start_phase(None, None)
            return
        bag = self.bag
        dwell_end = bag.t_pickup + self.cell.cycle.pickup_dwell_s
        if bag.phase == "pickup":
            if bag.waiting_for_planner:
                if self.planner_available:    # real time: a new dwell, a new AT_PICKUP
                    bag.waiting_for_planner = False
                    bag.t_pickup = self.now
                    events.append(Event(AT_PICKUP, bag.tag, self.now))
                return
            if bag.manual_reason:
                self._manual(bag, bag.manual_reason, events, reports, bag.manual_cause)
            elif self.now < dwell_end - _EPS:
                return
            elif bag.stage0 is not None:
                if self.enforce_wall_deadlines and bag.stage0_deadline_missed:
                    self._manual(bag, "the stage-0 answer missed its real-time deadline "
                                      "(enforced)", events, reports, ManualCause.DEADLINE_MISSED)
                elif bag.stage0.start_time_s < self.now - 0.5 * self.dt:
                    self._manual(bag, f"stage-0 reference came too late: start_time "
                                      f"{bag.stage0.start_time_s:.3f} s is in the past", events,
                                 reports, ManualCause.NO_REFERENCE)
                elif bag.stage0.start_time_s > dwell_end + 5.0:
                    self._manual(bag, "stage-0 reference rejected: start_time "
                                      f"{bag.stage0.start_time_s:.3f} s is more than 5 s after "
                                      "the end of the dwell", events, reports,
                                 ManualCause.REFERENCE_REJECTED)
                elif bag.stage0.start_time_s <= self.now + 0.5 * self.dt:
                    self._start_motion(bag, events)
            elif bag.stage0_rejection:
                self._manual(bag, bag.stage0_rejection, events, reports,
                             ManualCause.REFERENCE_REJECTED)
            elif self.now >= dwell_end + self.grace_s - _EPS and not self.lockstep:
                if self.planner_available:
                    self._manual(bag, "no reference", events, reports, ManualCause.NO_REFERENCE)
                else:
                    bag.waiting_for_planner = True   # the bag waits; not lifted yet
        elif bag.phase == "motion":
            assert bag.schedule is not None
            at_t1 = abs(self.now - bag.t1) < _EPS
            if not bag.switched and at_t1 and self.has_stage1:
                bag.switched = True       # decision taken at t_1, whatever it is
                report = self._report(bag)
                if bag.stage1 is not None and self.enforce_wall_deadlines and \
                        bag.stage1_deadline_missed:
                    bag.stage1_outcome = Stage1Outcome.DEADLINE_MISSED
                    self._anomaly(bag, "the stage-1 answer missed its real-time deadline "
                                       "(enforced): kept stage 0")
                elif bag.stage1 is not None:
                    bag.schedule.accept(bag.stage1.trajectory, bag.stage1.planned_mass_kg, bag.t1)
                    n = int(math.ceil((bag.schedule.t_end - self.now) / self.dt)) + 2
                    bag.schedule.prepare(self._phase_t0 + (self._phase_k + np.arange(n)) * self.dt)
                    bag.stage1_outcome = Stage1Outcome.APPLIED
                elif not bag.stage1_decided:
                    report.late_correction = True
                    bag.stage1_outcome = Stage1Outcome.LATE
                    self._anomaly(bag, "no stage-1 reference by t_1: kept stage 0")
                report.stage1_outcome = bag.stage1_outcome
            if self.now >= bag.schedule.t_end - _EPS:
                self._end_motion(bag, events)
        elif bag.phase == "drop":
            release = bag.t_f + self.cell.cycle.drop_dwell_s
            if self.now < release - _EPS:
                return
            if not math.isfinite(bag.t_release):     # release the bag, hold the target empty
                bag.t_release = self.now
                self.plant.set_payload(0.0)
                self._collect_stats(bag)
                final = bag.schedule.segments[-1] if bag.schedule is not None else None
                if final is not None:
                    self._start_phase(_HoldSchedule(final.trajectory, 0.0), None)
            ret = self.return_trajectory
            if self._needs_own_return(bag):
                own = self._own_return(bag)
                if own is None and not bag.return_given_up and (
                        self.lockstep or self.now < bag.t_release + self.grace_s - _EPS):
                    return                          # wait (lockstep: paused)
                if own is None:
                    self._anomaly(bag, "no return from the bag's target: the nominal return "
                                       "ran from the arm's point")
                else:
                    ret = own
            bag.phase = "return"
            bag.returns = []
            bag.t_return_start = self.now
            traj = Trajectory(ret.gamma_beta, ret.gamma_theta, self.now, 0.0, self.config)
            self._collect_stats(bag)
            self._start_phase(ReferenceSchedule(traj, 0.0), traj.t_end)
            bag.t_return_end = traj.t_end
        elif bag.phase == "return":
            if self.now >= bag.t_return_end - _EPS:
                self._collect_stats(bag)
                self._finish(bag, reports)

    def _report(self, bag: _Bag) -> BagReport:
        if bag.report is None:
            bag.report = BagReport(bag.tag, self.scenario, bag.true_mass)
        return bag.report

    def _anomaly(self, bag: _Bag, text: str) -> None:
        self._report(bag).anomalies.append(text)

    def _start_motion(self, bag: _Bag, events: list[Event]) -> None:
        ref = bag.stage0
        assert ref is not None
        bag.phase = "motion"
        bag.t0 = ref.start_time_s
        bag.t1 = bag.t0 + self.cell.cycle.t_1_s
        report = self._report(bag)
        report.known_mass_mean_kg = ref.planned_mass_kg
        report.known_mass_stddev_kg = ref.planned_stddev_kg
        report.method = ref.method
        report.knowledge = self.knowledge
        self.plant.set_payload(bag.true_mass)
        bag.schedule = ReferenceSchedule(ref.trajectory, ref.planned_mass_kg)
        self.ctrl.reset_accounting()
        self._start_phase(bag.schedule, ref.trajectory.t_end)
        if not self.has_stage1:
            bag.switched = True
        events.append(Event(PICKED, bag.tag, self.now))

    def _collect_stats(self, bag: _Bag) -> None:
        report = self._report(bag)
        report.peak_torque_ratio = max(report.peak_torque_ratio,
                                       self.ctrl.stats.peak_torque_ratio)
        self.ctrl.reset_accounting()

    def _end_motion(self, bag: _Bag, events: list[Event]) -> None:
        assert bag.schedule is not None
        report = self._report(bag)
        bag.t_f = self.now
        effort = self.ctrl.effort
        report.control_effort = effort.voltage.tolist()
        report.control_effort_total = effort.total_voltage
        report.motion_time_s = bag.t_f - bag.t0
        err = self.plant.state.q - bag.schedule.theta_f
        report.final_position_error_rad = err.tolist()
        if len(bag.schedule.segments) > 1 and bag.stage1_outcome == Stage1Outcome.APPLIED:
            report.known_mass_mean_kg = bag.stage1.planned_mass_kg
            report.known_mass_stddev_kg = bag.stage1.planned_stddev_kg
            report.method = bag.stage1.method
            report.knowledge = self.knowledge_stage1 or report.knowledge
        worst = int(np.argmax(np.abs(err)))
        tol = self.cell.cycle.position_tolerance_rad
        if abs(err[worst]) > tol:
            self._anomaly(bag, f"final position error joint {worst + 1} {err[worst]:+.4f} rad "
                               f"(> {tol} rad)")
        if self.ctrl.stats.saturated_time > 0.0:
            self._anomaly(bag, f"torque saturation for {1e3 * self.ctrl.stats.saturated_time:.0f}"
                               " ms during the motion")
        self._collect_stats(bag)
        bag.phase = "drop"
        self._start_phase(bag.schedule, self.now + self.cell.cycle.drop_dwell_s)
        events.append(Event(DROPPED, bag.tag, self.now))

    def _manual(self, bag: _Bag, reason: str, events: list[Event], reports: list[BagReport],
                cause: ManualCause) -> None:
        report = self._report(bag)
        report.manual_handling = True
        report.manual_cause = cause
        report.anomalies.append(f"manual handling: {reason}")
        report.knowledge = "none (manual handling)"
        events.append(Event(MANUAL_HANDLING, bag.tag, self.now, reason))
        self._finish(bag, reports)

    def _protective_stop(self, bag: _Bag, events: list[Event], reports: list[BagReport]) -> None:
        stop = self.ctrl.stop
        assert stop is not None
        report = self._report(bag)
        report.protective_stop = True
        report.manual_handling = True
        report.manual_cause = ManualCause.PROTECTIVE_STOP
        report.anomalies.append(f"protective stop: {stop.reason}")
        if not stop.controlled:
            report.anomalies.append(f"holding brakes engaged at {stop.speed_at_brakes:.3f} rad/s")
        if bag.phase == "motion":
            report.motion_time_s = self.now - bag.t0
            report.control_effort = self.ctrl.effort.voltage.tolist()
            report.control_effort_total = self.ctrl.effort.total_voltage
            if bag.schedule is not None:
                report.final_position_error_rad = (self.plant.state.q
                                                   - bag.schedule.theta_f).tolist()
        self._collect_stats(bag)
        events.append(Event(PROTECTIVE_STOP, bag.tag, self.now, stop.reason))
        self._finish(bag, reports)
        self._reset_arm()           # simulated operator recovery: arm back at theta_0, at rest
        self._start_phase(self._hold_schedule(), None)

    def _fill_information(self, bag: _Bag, report: BagReport) -> None:
        """The typed knowledge fields (and, per bag, the knowledge string) from the verdicts."""
        s0 = bag.stage0_info
        if s0 is not None:
            report.stage0_mass_information = s0.mass_information
            report.stage0_latency_s = s0.wall_latency_s
        final = bag.stage1_info if (bag.stage1_outcome == Stage1Outcome.APPLIED
                                    and bag.stage1_info is not None) else s0
        if final is not None:
            report.mass_information = final.mass_information
            report.target_information = final.target_information
            if self.per_bag and not report.manual_handling:
                report.knowledge = knowledge_text(final)

    def _fill_budget(self, bag: _Bag, report: BagReport) -> None:
        """The cycle's time per phase from the bag's phase boundaries (t_pickup <= end of the
        dwell, t_0, t_f, release, return start, now); a phase not reached is 0, the phase the
        bag ended in lasts until now. The phases add up to now - t_pickup (cycle_time_s)."""
        end = self.now

        def at(t: float, fallback: float) -> float:
            return min(t, end) if math.isfinite(t) else fallback

        t0 = at(bag.t0, end)
        dwell_end = min(bag.t_pickup + self.cell.cycle.pickup_dwell_s, t0)
        t_f = at(bag.t_f, end) if math.isfinite(bag.t0) else t0
        release = at(bag.t_release, end) if math.isfinite(bag.t_f) else t_f
        ret0 = at(bag.t_return_start, end) if math.isfinite(bag.t_release) else release
        report.pickup_dwell_s = max(0.0, dwell_end - bag.t_pickup)
        report.reference_wait_s = t0 - bag.t_pickup - report.pickup_dwell_s
        report.motion_time_s = t_f - t0
        report.drop_dwell_s = release - t_f
        report.return_wait_s = ret0 - release
        report.return_time_s = end - ret0

    def _finish(self, bag: _Bag, reports: list[BagReport]) -> None:
        report = self._report(bag)
        self._fill_information(bag, report)
        self._fill_budget(bag, report)
        report.cycle_time_s = self.now - bag.t_pickup
        report.t_end = self.now
        reports.append(report)
        self.bags_done += 1
        self.bag = None
        if not self.ctrl.stopped:
            self.plant.set_payload(0.0)
            self._start_phase(self._hold_schedule(), None)
