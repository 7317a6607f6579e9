"""The planner node: ROS plumbing around :class:`~aostp_planner.planner_service.PlannerService`.

Subscribes /cell/bsm, /cell/bag_event, /cell/flight_stats, /estimator/mass,
/vision/end_position and (scenarios with a stage 1, ``stage1_start`` measured) /r3/joint_states
(stage 1 starts at the measured arm state, :mod:`aostp_planner.measured_state`: in lockstep
the stage-1 answer waits for the sample stamped t_0 + t_1 - ``lockstep_sample_lead_s``, so it
is planned from the same samples on every run; in real time it is planned at once from the
newest sample; without a joint-state publisher, or with no sample near enough, it starts at
theta_0R(t_1), said in the reason); publishes
/planner/reference (SplineTrajectory, one per tag and stage),
/planner/return_reference (the empty return motion, STAGE_RETURN, once at start-up:
:mod:`aostp_planner.return_motion`),
/planner/joint_trajectory (samples with positions, velocities, accelerations and feed-forward
efforts at the planned mean mass), /planner/verdict (PlannerVerdict: the typed decision for
every tag and stage), /planner/status, /cell/node_ready (NodeReady; READY once its inputs are
matched, :mod:`aostp_common.readiness`) and /diagnostics; serves /planner/plan
(PlanTrajectory: a database lookup where the scenario's stage-0 database describes the
request, else an online solve; see :meth:`PlannerService.plan_request`; it answers in its
response, no verdict). Names and QoS come from :mod:`aostp_common.topics`; the protocol is
docs/lockstep.md. The node converts messages (:mod:`aostp_planner.conversions`), keeps the
timing of each bag in a :class:`~aostp_planner.stage1_scheduler.Stage1Scheduler` and asks the
service; what it subscribes to and waits for comes from the scenario table
(:mod:`aostp_common.scenarios`), its parameters from :mod:`aostp_planner.node_startup`.

Verdicts: every per-tag decision (stage 0: REFERENCE or MANUAL_HANDLING; stage 1: REFERENCE or
NO_CORRECTION) is one PlannerVerdict, published right after its SplineTrajectory, with the
typed ``cause`` and ``method``, the wall latency from receiving the triggering input (stage 0:
AT_PICKUP; stage 1: the estimate or mid-motion correction; the watchdog: PICKED) and the
real-time budget (stage 0: ``pickup_dwell_s``; stage 1: t_0 + t_1 - the input's stamp).
PlannerStatus.message and /diagnostics say the same in prose, for people; nothing is decided
from prose. What only people and tools read (the JointTrajectory of a reference, the status,
/diagnostics and the log line of a decision, the /diagnostics entry of a refused
PlanTrajectory request) is published right after the callback that decided, from a guard
condition: the reference, its verdict and a service response go out first, in the same
order as before, and nothing is dropped (:meth:`PlannerNode._defer`). A repeated AT_PICKUP
(the controller re-sends it while it waits) gets the earlier answers again, never a new plan.

Timing: on AT_PICKUP (stamp T) the stage-0 reference starts at T + ``pickup_dwell_s``; the
stage-1 reference (scenarios with a stage-1 trigger: 5 and 6) starts at t_0 + ``t_1`` with t_0
the PICKED stamp (or T + dwell before it). An estimate published (header stamp) after
t_0 + t_1 is late. If no usable estimate (or correction) was decided by
t_0 + t_1 + ``watchdog_grace_s`` of ROS time, the node says NO_CORRECTION (INPUT_MISSING;
"keeping theta_0R (principle 2)" on /planner/status and /diagnostics) and sends no stage 1.
With ``lockstep`` (sim time; the controller holds the clock until the verdict) the waits for
owed inputs are wall time instead, at most ``lockstep_input_timeout_s`` from PICKED (stage 1)
or from AT_PICKUP (every stage 0 waits for the bag's BSM, scenario 7 also for its vision
correction), on a steady-clock timer: the ROS clock stands still. The watchdog timer
(every ``WATCHDOG_PERIOD_S``) runs only while some bag waits for an input, so an idle node's
executor wakes for requests and inputs only.

The node spins a SingleThreadedExecutor: rclpy's MultiThreadedExecutor busy-loops
in its wait set and starves the planning thread of the GIL (estimate -> stage-1 reference
p50/p99 149/1126 ms with 20 of 50 too late, against 7.1/8.0 ms and 50 of 50 single-threaded;
`aostp bench --only service`). An online solve therefore holds the callbacks (status timer
included) for up to ``solve_time_limit_s`` per IPOPT run; events queue meanwhile (reliable
QoS), and a controller that hears no NodeReady heartbeat for its planner_timeout_s takes no
new bag.

Heavy bags (BSM weight above the cell limit): no reference is published for the tag, only a
MANUAL_HANDLING verdict (cause OVER_LIMIT), a status and a diagnostics entry; the controller
sends the bag to manual handling (see :mod:`aostp_planner.planner_service`).

Start-up refusals (exit code 2, one line naming the cause): a parameter of the wrong type or
out of range, a corrupt or mismatching database, or a missing one while ``require_databases``.
"""

from __future__ import annotations

import math
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from diagnostic_msgs.msg import DiagnosticStatus
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from sensor_msgs.msg import JointState
from trajectory_msgs.msg import JointTrajectory

from aostp_common import topics
from aostp_common.diagnostics import DiagnosticsPublisher
from aostp_common.readiness import ReadinessAnnouncer, unmatched_inputs
from aostp_common.scenarios import SCENARIOS, Stage1Trigger
from aostp_common.stamps import stamp_to_s
from aostp_common.verdicts import Cause, Method, Verdict
from aostp_msgs.msg import (
    BagEvent,
    BaggageSourceMessage,
    EndPositionCorrection,
    MassDistribution,
    MassEstimate,
    PlannerStatus,
    PlannerVerdict,
    SplineTrajectory,
)
from aostp_msgs.srv import PlanTrajectory
from aostp_planner import conversions as conv
from aostp_planner.config import AostpConfig, ConfigError, default_config
from aostp_planner.mass_model import distribution_name
from aostp_planner.measured_state import MEASURED, JointStateBuffer, MeasuredState, StateMiss
from aostp_planner.measured_state import reference_state as _reference_state
from aostp_planner.measured_state import settings as _measured_state_settings
from aostp_planner.measured_state import stage1_start as _stage1_start
from aostp_planner.node_startup import (
    StartupError,
    load_databases,
    load_seed_databases,
    read_parameters,
)
from aostp_planner.outcomes import VERDICT_NO_CORRECTION, PlanOutcome, keep_text, status_text
from aostp_planner.planner_service import PlannerService, ServiceLimits, stage0_solve_budget
from aostp_planner.return_motion import ReturnPlanError, plan_return
from aostp_planner.stage1_scheduler import Pending, Stage1Scheduler

__all__ = ["PlannerNode", "StartupError", "main"]

WATCHDOG_PERIOD_S = 0.01
"""Period of the watchdog that gives up owed inputs [s] (ROS clock; steady clock in lockstep)."""
DIAGNOSTIC_MESSAGE_CHARS = 500
"""A /diagnostics message is cut to this many characters."""
_SAME_STAMP_S = 1e-9
"""Two AT_PICKUP stamps this close [s] are the same event (a re-sent request)."""
_TERMINAL_EVENTS = (BagEvent.DROPPED, BagEvent.MANUAL_HANDLING, BagEvent.PROTECTIVE_STOP)
"""Bag events after which the planner forgets the bag."""
_STAGE1_INPUT = {Stage1Trigger.MASS_ESTIMATE: "estimate",
                 Stage1Trigger.VISION_CORRECTION: "vision correction",
                 Stage1Trigger.PER_BAG: "mid-motion vision measurement or estimate"}
"""How the stage-1 input is named in the prose."""


@dataclass
class _Answer:
    """What was published for one tag and stage; a repeated request gets it again."""

    verdict: Any                       # PlannerVerdict
    reference: Any | None = None       # SplineTrajectory of a REFERENCE verdict
    outcome: PlanOutcome | None = None  # None: the watchdog's NO_CORRECTION
    start_time_s: float = math.nan     # start time the answer was planned for (ROS s)


class PlannerNode(Node):
    """rclpy node of the planner; see the module docstring."""

    def __init__(self, *, context: Any = None, parameter_overrides: Any = None,
                 service: PlannerService | None = None,
                 config: AostpConfig | None = None) -> None:
        super().__init__("aostp_planner", context=context,
                         parameter_overrides=parameter_overrides or [])
        self.params = p = read_parameters(self)
        self.spec = SCENARIOS[p.scenario]
        try:
            self.config = config or default_config()
        except ConfigError as exc:
            raise StartupError(f"configuration: {exc}") from exc
        self.db_note = ""
        if service is None:
            service, self.db_note = self._make_service()
        self.service = service
        self._trajectory_id = 0
        self.timing = Stage1Scheduler(
            self.spec, pickup_dwell_s=p.pickup_dwell_s, t_1=p.t_1,
            watchdog_grace_s=p.watchdog_grace_s, lockstep=p.lockstep,
            input_timeout_s=p.lockstep_input_timeout_s, ros_now=self._now, wall_now=time.monotonic)
        self._answers: dict[tuple[str, int], _Answer] = {}     # (tag, stage) -> answer
        self._last_message = self.db_note
        # work published after the deciding callback (_defer), in the order it was deferred
        self._deferred: list[Callable[[], None]] = []
        self._after = self.create_guard_condition(self._run_deferred)
        self.pub_reference = self.create_publisher(SplineTrajectory, topics.REFERENCE,
                                                   topics.reference_qos())
        self.pub_return = self.create_publisher(SplineTrajectory, topics.RETURN_REFERENCE,
                                                topics.return_reference_qos())
        self.pub_verdict = self.create_publisher(PlannerVerdict, topics.PLANNER_VERDICT,
                                                 topics.planner_verdict_qos())
        self.pub_joint = self.create_publisher(JointTrajectory, topics.JOINT_TRAJECTORY,
                                               topics.joint_trajectory_qos())
        self.pub_status = self.create_publisher(PlannerStatus, topics.PLANNER_STATUS,
                                                topics.planner_status_qos())
        self.diagnostics = DiagnosticsPublisher(self, "aostp_planner", "aostp_planner")
        self.last_latency_s = math.nan          # [s] of the last verdict (periodic status)
        self.bags_decided = 0                   # stage-0 verdicts (one per bag)
        self._last_decided = ""                 # its tag: a repeated verdict is not counted
        self.diagnostics.start_periodic(self._periodic_status)
        self.create_subscription(BaggageSourceMessage, topics.BSM, self._on_bsm,
                                 topics.bsm_qos())
        self.create_subscription(MassDistribution, topics.FLIGHT_STATS, self._on_flight,
                                 topics.flight_stats_qos())
        # the inputs the node cannot act without (its readiness check)
        self._inputs = {topics.BAG_EVENT: self.create_subscription(
            BagEvent, topics.BAG_EVENT, self._on_bag_event, topics.bag_event_qos())}
        estimates = self.create_subscription(MassEstimate, topics.MASS_ESTIMATE,
                                             self._on_estimate, topics.mass_estimate_qos())
        vision = self.create_subscription(EndPositionCorrection, topics.END_POSITION,
                                          self._on_vision, topics.end_position_qos())
        if self.spec.needs_mass_estimate:
            self._inputs[topics.MASS_ESTIMATE] = estimates
        if self.spec.needs_vision:
            self._inputs[topics.END_POSITION] = vision
        # stage 1 from the measured arm state (8.64)-(8.66): /r3/joint_states into a buffer;
        # not a readiness input (without samples stage 1 starts at theta_0R(t_1))
        self.start_settings = _measured_state_settings()
        self.measured_start = self.spec.has_stage1 and p.stage1_start == MEASURED
        self.joint_states = JointStateBuffer(self.start_settings.buffer_samples)
        # tag -> (received_wall_s, input_stamp_s, estimate) of a stage 1 waiting for its sample
        self._awaiting_sample: dict[str, tuple[float, float, Any]] = {}
        # tag -> a MassEstimate that overtook the bag's PICKED (another topic: the executor
        # may take it first); handled when PICKED comes, so the outcome is the same
        self._estimate_before_picked: dict[str, Any] = {}
        if self.measured_start:
            self.create_subscription(JointState, topics.JOINT_STATES, self._on_joint_state,
                                     topics.joint_states_qos())
        self.create_service(PlanTrajectory, topics.PLAN_SERVICE, self._on_plan)
        self.create_timer(p.status_period_s, self._publish_status,
                          clock=Clock(clock_type=ClockType.STEADY_TIME))
        # lockstep: the ROS clock stands still while the controller waits for this node,
        # so the waits for owed inputs run on the steady clock (docs/lockstep.md)
        # it runs only while a bag waits for an input (_watch), not every 10 ms of an idle
        # node: a service request never waits behind an empty watchdog turn
        self._watchdog_timer = self.create_timer(
            WATCHDOG_PERIOD_S, self._watchdog,
            clock=Clock(clock_type=ClockType.STEADY_TIME) if p.lockstep else None)
        self._watchdog_timer.cancel()
        self.get_logger().info(
            f"planner ready: scenario {p.scenario}, mode {service.mode}, dwell "
            f"{p.pickup_dwell_s} s, t_1 {p.t_1} s"
            + (f", lockstep (input timeout {p.lockstep_input_timeout_s:g} s wall)"
               if p.lockstep else "")
            + (f" ({self.db_note})" if self.db_note else ""))
        self._publish_status()
        self._publish_return()
        # the database, theta_0R and the return are planned by now: READY once the inputs
        # are matched
        self.announcer = ReadinessAnnouncer(self, self._readiness)

    def _make_service(self) -> tuple[PlannerService, str]:
        """The service of the parameters: the scenario's database (or solve-only mode)."""
        p = self.params
        own, note = load_databases(p.scenario, self.config, p.database_dir,
                                   p.require_databases)
        databases, seed_notes = load_seed_databases(p.scenario, self.config, p.database_dir)
        databases.update(own)
        note = "; ".join(n for n in (note, *seed_notes) if n)
        limits = ServiceLimits(max_standard_error_kg=p.max_standard_error_kg,
                               solve_time_limit_s=p.solve_time_limit_s)
        try:
            service = PlannerService(
                self.config, p.scenario, databases, t_1=p.t_1, limits=limits,
                stage0_solve_budget_s=stage0_solve_budget(p.pickup_dwell_s, p.lockstep),
                bsm_weight=p.bsm_weight, time_mode=p.time_mode)
        except Exception as exc:  # noqa: BLE001 - refuse with one line
            raise StartupError(f"planner service: {exc}") from exc
        service.warm_up()
        return service, note

    def _publish_return(self) -> None:
        """The empty return motion (return_motion.py), once: transient local, depth 1."""
        try:
            plan = plan_return(self.config)
        except ReturnPlanError as exc:
            raise StartupError(f"return motion: {exc}") from exc
        self._trajectory_id += 1
        self._return_msg = conv.return_reference_msg(plan, self.params.scenario,
                                                     self._trajectory_id)
        self.pub_return.publish(self._return_msg)

    def _publish_target_returns(self, tag: str, outcomes: list[PlanOutcome]) -> None:
        """At the bag's DROPPED (no decision of it is pending any more, so the solve delays
        none): the return from each corrected target of its published references (a vision
        correction; stage 0 and 1 may differ, the controller takes the one that starts where
        its arm is), tagged with the bag (return_motion.py: warm from the nominal return,
        about 0.5-1 s), then the nominal return again, so the last sample a late-joining
        controller gets is the nominal one. Nothing for references to the nominal end
        point; a failed plan is logged (the controller then falls back to the nominal
        return)."""
        nominal = self.config.problem.nominal.theta_f
        targets: list[tuple[float, ...]] = []
        for out in outcomes:
            target = tuple(float(v) for v in out.solution.input.theta_f)
            if max(abs(a - b) for a, b in zip(target, nominal, strict=True)) > 1e-9 \
                    and target not in targets:
                targets.append(target)
        for target in targets:
            try:
                plan = plan_return(self.config, theta_start=target)
            except Exception as exc:  # noqa: BLE001 - the controller has a fallback; say why
                self.get_logger().error(f"tag {tag}: no return from its target: {exc}")
                continue
            self._trajectory_id += 1
            self.pub_return.publish(conv.return_reference_msg(
                plan, self.params.scenario, self._trajectory_id, tag=tag))
        if targets:
            self.pub_return.publish(self._return_msg)

    # -- helpers ----------------------------------------------------------------------------
    def _defer(self, work: Callable[[], None]) -> None:
        """Run ``work`` after the current callback (and a service's response) is done: the
        guard condition wakes the executor for :meth:`_run_deferred` in its next turn."""
        self._deferred.append(work)
        if len(self._deferred) == 1:
            self._after.trigger()

    def _run_deferred(self) -> None:
        """Everything deferred so far, oldest first (work deferred meanwhile runs next turn)."""
        work, self._deferred = self._deferred, []
        for item in work:
            item()

    def flush_deferred(self) -> None:
        """Run deferred work now (before a shutdown, or in a test without an executor)."""
        self._run_deferred()

    def _periodic_status(self) -> tuple[int, str, dict[str, object]]:
        """The periodic /diagnostics status (DiagnosticsPublisher.start_periodic):
        (level, message, key values)."""
        service = getattr(self, "service", None)
        loaded = sorted(service.databases) if service is not None else []
        bags = self.bags_decided
        return (1 if self.db_note else 0), f"{bags} bags planned" + (
            f"; {self.db_note}" if self.db_note else ""), {
            "bags_handled": bags, "databases_loaded": ",".join(map(str, loaded)),
            "last_latency_s": f"{self.last_latency_s:.4f}", "scenario": self.params.scenario}

    def destroy_node(self) -> None:
        """Publish what is still deferred, then destroy the node (rclpy)."""
        try:
            self.flush_deferred()
        except Exception as exc:  # noqa: BLE001 - a shutdown goes on whatever failed here
            self.get_logger().warning(f"deferred publications lost at shutdown: {exc}")
        if self.params.solved_cache_file:
            try:
                from aostp_planner.solved_cache import write_solved

                n = write_solved(self.params.solved_cache_file, self.config,
                                 self.service.verified_solutions())
                self.get_logger().info(f"{n} verified solves written to "
                                       f"{self.params.solved_cache_file}")
            except Exception as exc:  # noqa: BLE001 - a shutdown goes on whatever failed here
                self.get_logger().warning(f"verified solves not written at shutdown: {exc}")
        super().destroy_node()

    def _now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    def _stamp(self) -> Any:
        return self.get_clock().now().to_msg()

    def _readiness(self) -> str:
        """'' once the node can act (its inputs have publishers), else what it waits for."""
        return unmatched_inputs(self._inputs)

    def _diagnose(self, level: bytes, message: str, **values: Any) -> None:
        self.diagnostics.publish(level, message[:DIAGNOSTIC_MESSAGE_CHARS], values)

    def _publish_status(self, message: str | None = None) -> None:
        if message is None:  # periodic: a summary, never a stale per-tag verdict
            message = self.service.status_summary()
            if self.db_note:
                message += f"; {self.db_note}"
        msg = conv.status_msg(self.service, self.params.scenario, message)
        msg.header.stamp = self._stamp()
        self.pub_status.publish(msg)

    def _reference(self, out: PlanOutcome, start_time_s: float) -> Any:
        """Publish the SplineTrajectory of a verified outcome (a new trajectory_id)."""
        self._trajectory_id += 1
        ref = conv.outcome_to_msg(out, start_time_s, self.params.scenario, self._trajectory_id)
        ref.header.stamp = self._stamp()
        self.pub_reference.publish(ref)
        return ref

    def _verdict(self, tag: str, stage: int, verdict: Verdict, cause: Cause, method: Method,
                 ref: Any | None, mass_mean_kg: float, mass_stddev_kg: float,
                 received_wall_s: float, budget_s: float, reason: str,
                 information: tuple[int, int] = (0, 0)) -> Any:
        """Publish one PlannerVerdict (after its reference, if any) and return it.

        received_wall_s: time.monotonic() [s] when the triggering input was received;
        budget_s: the decision's real-time budget [s], NaN: none; information: its
        (mass_information, target_information).
        """
        msg = conv.verdict_msg(tag, stage, verdict, cause, method, ref, mass_mean_kg,
                               mass_stddev_kg, budget_s, reason)
        msg.mass_information, msg.target_information = (int(v) for v in information)
        msg.header.stamp = self._stamp()
        msg.wall_latency_s = self.last_latency_s = time.monotonic() - received_wall_s
        if stage == 0 and tag != self._last_decided:
            self.bags_decided, self._last_decided = self.bags_decided + 1, tag
        msg.deadline_missed = bool(math.isfinite(budget_s) and msg.wall_latency_s > budget_s)
        self.pub_verdict.publish(msg)
        return msg

    def _report(self, out: PlanOutcome, start_time_s: float, received_wall_s: float,
                budget_s: float) -> None:
        """Publish an outcome: its reference if verified, then its verdict; right after the
        callback (:meth:`_defer`) the JointTrajectory of the reference, and the status,
        /diagnostics and the log saying the same in prose (arguments: :meth:`_verdict`)."""
        ref = self._reference(out, start_time_s) if out.publishes else None
        text = out.status_text
        msg = self._verdict(out.tag, out.stage, out.verdict, out.cause, Method[out.method], ref,
                            out.mass_mean, out.mass_sigma, received_wall_s, budget_s, text,
                            (out.mass_info or 0, out.target_info or 0))
        self._answers[(out.tag, out.stage)] = _Answer(msg, ref, out, start_time_s)
        self._last_message = text
        self._defer(lambda: self._report_after(out, start_time_s, budget_s, ref is not None,
                                               msg.deadline_missed, msg.wall_latency_s, text))

    def _report_after(self, out: PlanOutcome, start_time_s: float, budget_s: float,
                      published: bool, deadline_missed: bool, wall_latency_s: float,
                      text: str) -> None:
        """The deferred part of :meth:`_report`: JointTrajectory, log, /diagnostics, status."""
        if published:
            self.pub_joint.publish(conv.joint_trajectory_msg(
                out.solution.trajectory, start_time_s, out.solution.input.mass.mean,
                self.params.joint_trajectory_points))
        if deadline_missed:
            text_log = (f"{text} [wall latency {1e3 * wall_latency_s:.0f} ms > budget "
                        f"{1e3 * budget_s:.0f} ms]")
        else:
            text_log = text
        if out.fallback or out.manual_handling or not out.publishes or deadline_missed:
            self.get_logger().warning(text_log)
            self._diagnose(DiagnosticStatus.WARN, text, tag=out.tag, stage=out.stage,
                           method=out.method, reason=out.reason, cause=Cause(out.cause).name)
        else:
            self.get_logger().info(text_log)
        self._publish_status(text)

    def _answer_again(self, tag: str, start_time_s: float, received_wall_s: float) -> None:
        """A repeated AT_PICKUP of a tag answered at stage 0 (docs/lockstep.md: re-sent
        while the controller waits, and after it lost the answer): the same stage-0
        reference and verdict again, then the stage-1 ones if decided; nothing is planned
        or counted. A new stamp (real time: a new dwell) re-times the stage-0 reference
        instead (new trajectory_id, start T + dwell), still without planning."""
        first = self._answers[(tag, 0)]
        if first.reference is not None and first.outcome is not None and \
                abs(first.start_time_s - start_time_s) > _SAME_STAMP_S:
            v = first.verdict
            ref = self._reference(first.outcome, start_time_s)
            msg = self._verdict(tag, 0, Verdict(v.verdict), Cause(v.cause), Method(v.method),
                                ref, v.mass_mean_kg, v.mass_stddev_kg, received_wall_s,
                                self.params.pickup_dwell_s, v.reason,
                                (v.mass_information, v.target_information))
            self._answers[(tag, 0)] = _Answer(msg, ref, first.outcome, start_time_s)
            self.get_logger().info(f"tag {tag}: new pick-up dwell, stage-0 reference "
                                   f"re-timed to start {start_time_s:.3f} s")
            return
        for stage in (0, 1):
            answer = self._answers.get((tag, stage))
            if answer is not None:
                if answer.reference is not None:
                    self.pub_reference.publish(answer.reference)
                self.pub_verdict.publish(answer.verdict)
        self.get_logger().debug(f"tag {tag}: repeated AT_PICKUP answered again")

    # -- callbacks --------------------------------------------------------------------------
    def _on_bsm(self, msg: Any) -> None:
        note = self.service.record_bsm(conv.bsm_input(msg), stamp_to_s(msg.header.stamp))
        if note.text and (self.spec.uses_bsm_weight or note.cause == Cause.OVER_LIMIT
                          or note.duplicate):
            self._diagnose(DiagnosticStatus.WARN, f"tag {msg.tag_number}: {note.text}",
                           tag=msg.tag_number)
            self.get_logger().warning(f"tag {msg.tag_number}: {note.text}")
        self._plan_awaited(msg.tag_number)

    def _on_flight(self, msg: Any) -> None:
        note = self.service.on_flight_stats(msg.mean_kg, msg.stddev_kg, msg.sample_count,
                                            msg.source or "flight_statistics",
                                            distribution_name(msg.distribution))
        if note:
            self._diagnose(DiagnosticStatus.WARN, note)
            self.get_logger().warning(note)
        for tag in self.timing.awaiting():  # a stage 0 owed these statistics (mixed flight)
            self._plan_awaited(tag)

    def _on_bag_event(self, msg: Any) -> None:
        received = time.monotonic()
        stamp = stamp_to_s(msg.stamp) or stamp_to_s(msg.header.stamp) or \
            self._now()
        tag = msg.tag_number
        if msg.event == BagEvent.AT_PICKUP:
            self._on_pickup(tag, stamp, received)
        elif msg.event == BagEvent.PICKED:
            if (tag, 1) not in self._answers:
                if self.timing.picked(tag, stamp, received):
                    self._watch()
                early = self._estimate_before_picked.pop(tag, None)
                if early is not None:
                    self._on_estimate(early)
                if self.spec.per_bag:  # its mid-motion measurement may have come first
                    self._stage1_when_complete(tag, received, stamp)
        elif msg.event in _TERMINAL_EVENTS:
            if msg.event == BagEvent.DROPPED:
                published = [a.outcome for a in (self._answers.get((tag, k)) for k in (0, 1))
                             if a is not None and a.reference is not None
                             and a.outcome is not None]
                self._defer(lambda: self._publish_target_returns(tag, published))
            self._awaiting_sample.pop(tag, None)
            self._estimate_before_picked.pop(tag, None)
            self.timing.forget(tag)
            self._answers.pop((tag, 0), None)
            self._answers.pop((tag, 1), None)
            self.service.forget(tag)

    def _on_pickup(self, tag: str, stamp: float, received: float) -> None:
        if self.service.finished(tag):
            self.get_logger().warning(f"AT_PICKUP for tag {tag} ignored: the bag was "
                                      "already handled")
            return
        start = self.timing.at_pickup(tag, stamp)
        self.service.at_pickup(tag, stamp)
        if (tag, 0) in self._answers:
            self._answer_again(tag, start, received)
            return
        if self.timing.is_awaiting(tag):  # a repeat while waiting for an input
            return
        if self._stage0_waits_for(tag):
            # an end point measured before t_0: give the vision node part of the pickup
            # dwell; lockstep: wait for the bag's BSM (and vision) until they came, at most
            # the input timeout; then plan on whatever is known
            self.timing.await_stage0(tag, stamp, received)
            self._watch()
            return
        self._report(self.service.plan_stage0(tag), start, received, self.params.pickup_dwell_s)

    def _stage0_waits_for(self, tag: str) -> str:
        service = self.service
        owed = self.timing.stage0_waits_for(
            service.has_bsm(tag),
            service.has_correction(tag, 0 if self.spec.per_bag else None))
        if not owed and self.params.lockstep and service.owes_flight_statistics(tag):
            owed = "flight statistics"  # of every weighed BSM received (mixed flight)
        return owed

    def _plan_awaited(self, tag: str) -> None:
        """Plan a waiting stage 0 once nothing it waits for is missing."""
        if self.timing.is_awaiting(tag) and not self._stage0_waits_for(tag):
            wait = self.timing.stop_awaiting(tag)
            self._report(self.service.plan_stage0(tag), self.timing.start_time(tag),
                         wait.received_wall_s, self.params.pickup_dwell_s)

    def _stage1(self, tag: str, received_wall_s: float, input_stamp_s: float,
                estimate: Any = None) -> None:
        """Plan and report stage 1 for an estimate or mid-motion correction received at
        ``received_wall_s`` (time.monotonic() s), stamped ``input_stamp_s`` (ROS s)."""
        deadline = self.timing.deadline(tag)
        if deadline is None:
            self.get_logger().warning(f"tag {tag}: stage-1 input for a bag never at the "
                                      "pick-up ignored")
            return
        pend = self.timing.pending(tag)
        if (pend is not None and pend.decided) or (tag, 1) in self._answers:
            if estimate is not None and estimate.late:
                self.get_logger().warning(f"tag {tag}: stage 1 already decided, input "
                                          "ignored (estimate late: after t_0 + t_1)")
            else:
                self.get_logger().debug(f"tag {tag}: stage 1 already decided, input ignored")
            return
        start, start_note = None, ""
        if self.measured_start:
            due = deadline - self.start_settings.lockstep_sample_lead_s
            if self.params.lockstep and not self.joint_states.has_sample_at_or_after(due) \
                    and self.count_publishers(topics.JOINT_STATES) > 0:
                # lockstep: plan once the sample stamped t_1 - lead is in (_on_joint_state):
                # the same samples on every run; bounded by the stage-1 input timeout
                # (watchdog). Real time plans at once from the newest sample (max_age_s).
                self._awaiting_sample[tag] = (received_wall_s, input_stamp_s, estimate)
                return
            start, start_note = self._measured_start(tag, deadline)
        if pend is not None:
            pend.in_progress = True
        try:
            out = self.service.plan_stage1(tag, estimate, start=start, start_note=start_note,
                                           start_solve=self.params.lockstep)
        finally:
            if pend is not None:
                pend.in_progress = False
        if out is None:
            return
        if pend is not None:
            if pend.decided:  # the watchdog already said "no correction"
                self.get_logger().warning(
                    f"tag {tag}: stage-1 answer ({out.method}, {1e3 * out.latency_s:.0f} ms)"
                    " came after t_0 + t_1 + grace; not published")
                return
            pend.decided = True
        self._report(out, deadline, received_wall_s, deadline - input_stamp_s)

    def _measured_start(self, tag: str, t_1_s: float) -> tuple[Any, str]:
        """(the stage-1 StartState from the arm's state at ``t_1_s`` [ROS s], "") or (None,
        why not): s_1, beta_1 of the bag's stage-0 reference, theta_1, thetadot_1 measured
        (:mod:`aostp_planner.measured_state`; extrapolated from the newest sample along the
        stage-0 reference's tracking error)."""
        bag = self.service.bags.get(tag)
        stage0 = bag.stage0.solution if bag is not None and bag.stage0 is not None else None
        if stage0 is None:
            return None, "no stage-0 reference to take s_1, beta_1 from"
        t_1 = self.service.t_1
        cfg = self.start_settings
        state = self.joint_states.state_at(t_1_s, cfg.max_age_s, cfg.max_gap_s,
                                           _reference_state(stage0.trajectory, t_1_s - t_1),
                                           cfg.fit_window_s)
        if isinstance(state, StateMiss):
            return None, state.text
        motion = MeasuredState(t_1, state.theta, state.thetadot, state.sample_t - (t_1_s - t_1),
                               state.source)
        return _stage1_start(stage0.trajectory, t_1, motion), ""

    def _on_joint_state(self, msg: JointState) -> None:
        """A /r3/joint_states sample into the buffer; plans a stage 1 that waited for it. The
        sample is then the decision's last input: its wall latency counts from now and its
        real-time budget is t_0 + t_1 - the sample's stamp (``lockstep_sample_lead_s``)."""
        received = time.monotonic()
        stamp = stamp_to_s(msg.header.stamp)
        if not self.joint_states.add(stamp, list(msg.position), list(msg.velocity)):
            return
        for tag, (_, _, estimate) in list(self._awaiting_sample.items()):
            deadline = self.timing.deadline(tag)
            if deadline is None or self.joint_states.has_sample_at_or_after(
                    deadline - self.start_settings.lockstep_sample_lead_s):
                del self._awaiting_sample[tag]
                if deadline is not None:
                    self._stage1(tag, received, stamp, estimate)

    def _on_estimate(self, msg: Any) -> None:
        received = time.monotonic()
        if not self.spec.needs_mass_estimate:
            return
        tag = msg.tag_number
        if self.timing.pending(tag) is None and (tag, 0) in self._answers and \
                (tag, 1) not in self._answers and self.spec.has_stage1:
            # the bag's stage 0 is decided but its PICKED is not in yet: keep the estimate
            self._estimate_before_picked[tag] = msg
            return
        if self.timing.pending(tag) is None:
            text = (f"estimate for tag {tag!r} ignored: not the bag in hand "
                    f"({', '.join(self.timing.undecided()) or 'none in motion'})")
            self.get_logger().warning(text)
            self._diagnose(DiagnosticStatus.WARN, text, tag=tag, stage=1)
            return
        stamp = stamp_to_s(msg.header.stamp)
        estimate = conv.estimate_input(msg, late=self.timing.is_late(tag, stamp))
        if self.spec.per_bag:  # the mixed flight: stage 1 once every owed input came
            self.service.record_estimate(tag, estimate)
            self._stage1_when_complete(tag, received, stamp)
            return
        self._stage1(tag, received, stamp, estimate)

    def _on_vision(self, msg: Any) -> None:
        received = time.monotonic()
        tag = msg.tag_number
        if self.service.finished(tag):
            return
        note = self.service.on_vision(tag, list(msg.joint_target), msg.reachable,
                                      msg.applies, msg.reason)
        if note:
            self._diagnose(DiagnosticStatus.WARN, f"tag {tag}: {note}", tag=tag)
        if self.spec.stage1_trigger is Stage1Trigger.VISION_CORRECTION and \
                msg.applies == EndPositionCorrection.MID_MOTION:
            self._stage1(tag, received, stamp_to_s(msg.header.stamp))
        elif self.spec.per_bag and msg.applies in (EndPositionCorrection.MID_MOTION,
                                                   EndPositionCorrection.CONFIRMED_MID_MOTION):
            self._stage1_when_complete(tag, received, stamp_to_s(msg.header.stamp))
        self._plan_awaited(tag)

    def _stage1_when_complete(self, tag: str, received_wall_s: float, stamp_s: float) -> None:
        """Mixed flight: plan stage 1 once the bag's owed stage-1 inputs all came (its
        mid-motion measurement; the estimate where stage 0 knew nothing about the mass),
        timed from the last of them; otherwise the watchdog gives them up (NO_CORRECTION)."""
        if self.timing.pending(tag) is None or self.service.stage1_owes(tag):
            return
        bag = self.service.bags.get(tag)
        self._stage1(tag, received_wall_s, stamp_s, bag.estimate if bag is not None else None)

    def _watchdog(self) -> None:
        """Give up owed inputs: a stage 0's vision correction (planned on the nominal target)
        or BSM, and the stage-1 estimate or correction (NO_CORRECTION); ROS time, or wall
        time in lockstep."""
        now = self.timing.watch_now()
        for tag, wait in self.timing.expired_stage0(now):
            self._report(self.service.plan_stage0(tag), self.timing.start_time(tag),
                         wait.received_wall_s, self.params.pickup_dwell_s)
        for tag, pend in self.timing.expired_stage1(now):
            self._no_correction(tag, pend)
        if self.timing.idle():
            self._watchdog_timer.cancel()

    def _watch(self) -> None:
        """Run the watchdog (every ``WATCHDOG_PERIOD_S``) now that a bag waits for an input."""
        if self._watchdog_timer.is_canceled():
            self._watchdog_timer.reset()

    def _no_correction(self, tag: str, pend: Pending) -> None:
        """The watchdog's stage-1 NO_CORRECTION: no input came in time."""
        p = self.params
        pend.decided = True
        if tag in self._awaiting_sample:  # the inputs came; the arm's state at t_1 did not
            what = "joint-state sample at t_1 (measured stage-1 start)"
        else:
            what = (self.service.stage1_owes(tag) if self.spec.per_bag else "") or \
                _STAGE1_INPUT[self.spec.stage1_trigger]
        first = self._answers.get((tag, 0))   # a kept stage 0 knew what its stage 0 knew
        information = (first.verdict.mass_information, first.verdict.target_information) \
            if first is not None else (0, 0)
        if pend.in_progress:
            cause, reason = (Cause.NOT_FINISHED,
                             f"stage-1 planning of the {what} not finished by t_0 + t_1")
        elif p.lockstep:
            cause, reason = (Cause.INPUT_MISSING,
                             f"no usable {what} within {p.lockstep_input_timeout_s:g} s "
                             "(wall) of PICKED (lockstep)")
        else:
            cause, reason = Cause.INPUT_MISSING, f"no usable {what} by t_0 + t_1"
        text = status_text(tag, VERDICT_NO_CORRECTION,
                           f"{keep_text(self.spec.fallback)}: {reason}; stage 1")
        msg = self._verdict(tag, 1, Verdict.NO_CORRECTION, cause, Method.FALLBACK_REFERENCE,
                            None, math.nan, math.nan, pend.picked_wall_s, math.nan, text,
                            information)
        self._answers[(tag, 1)] = _Answer(msg)
        self.service.count_no_correction()
        self._last_message = text
        self.get_logger().warning(text)
        self._diagnose(DiagnosticStatus.WARN, text, tag=tag, stage=1, cause=cause.name)
        self._publish_status(text)

    def _on_plan(self, request: Any, response: Any) -> Any:
        """PlanTrajectory: the service's answer (:meth:`PlannerService.answer_request`) in the
        response; nothing is published before the response is sent (a refusal's
        /diagnostics entry follows it, :meth:`_defer`)."""
        out = self.service.answer_request(conv.plan_request(request))
        response.success = out.publishes
        if out.publishes:
            self._trajectory_id += 1
            traj = conv.outcome_to_msg(out, float(request.start_time_s), int(request.scenario),
                                       self._trajectory_id, msg=response.trajectory)
            traj.header.stamp = self._stamp()
            response.message = (f"{out.method}: verified, t_f - t_j "
                                f"{out.solution.duration:.4f} s, {1e3 * out.latency_s:.1f} ms"
                                + (f"; {out.reason}" if out.reason else ""))
        else:
            response.message = reason = out.reason
            self._defer(lambda: self._diagnose(DiagnosticStatus.WARN,
                                               f"plan request refused: {reason}"))
        return response


def main(args: list[str] | None = None) -> int:
    """Console script ``aostp_planner_node`` (exit 2 with one line on a refused start).

    A SingleThreadedExecutor (see the module docstring); start, signals and shutdown as
    every node of the cell (:func:`aostp_common.node_params.run_node`).
    """
    from aostp_common.node_cli import ParameterRow
    from aostp_common.node_params import run_node
    from aostp_planner.node_startup import PARAMETERS

    rows = [ParameterRow(p.name, repr(p.default), p.description, p.what) for p in PARAMETERS]
    return run_node("aostp_planner_node", PlannerNode, args=args, refusals=(StartupError,),
                    parameters=rows)


if __name__ == "__main__":
    sys.exit(main())
