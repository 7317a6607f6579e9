"""ROS 2 node: the simulated MANUTEC r3 with its joint controller, driving the bag sequence.

Thin adapter around :class:`baggage_cell_sim.cell_runtime.CellRuntime` (plant, control law,
effort, protective stop, sequence). In sim-time mode (``sim_time: true``) it owns /clock and
steps the plant as fast as possible (``real_time_factor`` caps it; 0 = no cap; while no bag
is waiting it runs at 1x); otherwise it follows the wall clock. Topics and QoS:
:mod:`aostp_common.topics`.

Lockstep (``lockstep: true``, the default in sim time; docs/lockstep.md): sim time stands
still at every moment a node must act - the end of a pick-up dwell until the planner's
stage-0 answer, t_1 - delta until its stage-1 answer, before each bag until every node in
``wait_for_nodes`` is READY on /cell/node_ready, at an injected kill (``fault_barriers``)
until the killed node's new instance is READY - and nowhere else. While it waits for the
planner it re-sends the bag's AT_PICKUP every ``resend_period_s`` (wall) and whenever a new
planner instance becomes READY; ``lockstep_timeout_s`` (wall, from the later of the start of
the wait and the planner's READY) is the failure timeout after which the bag takes its
fallback. The planner's answers are typed (/planner/verdict, ``PlannerVerdict``); nothing here
parses prose.

Recording (``pace_on_recorder``, lockstep only): the controller does not step while its newest
joint state is more than ``recorder_lag_s`` of sim time ahead of the recorder's
/recorder/progress, so a loaded recorder loses no sample (baggage_cell_sim/recorder_pacing.py).

Readiness (sim and real time): the first bag, and every bag after a node restart, is taken
only once every node in ``wait_for_nodes`` (less the recorder, after the start) is READY and
live (heard within ``planner_timeout_s`` of wall time); the bag in hand finishes on its
verified reference. In real time a bag whose dwell ends while the planner is not available
waits at the pick-up and gets a new dwell once it is back.
"""

from __future__ import annotations

import dataclasses
import math
import time

import numpy as np
from diagnostic_msgs.msg import DiagnosticStatus
from rclpy.clock import Clock, ClockType
from rclpy.duration import Duration
from rclpy.node import Node
from rosgraph_msgs.msg import Clock as ClockMsg
from sensor_msgs.msg import JointState

from aostp_common import topics
from aostp_common.config_schema import ConfigError
from aostp_common.diagnostics import DiagnosticsPublisher
from aostp_common.node_params import ParameterError, declare, run_node
from aostp_common.readiness import ReadinessTracker
from aostp_common.scenarios import SCENARIO_RANGE, SCENARIO_TEXT, SCENARIOS
from aostp_common.stamps import s_to_stamp
from aostp_common.verdicts import Stage1Outcome
from aostp_msgs.msg import (
    BagEvent,
    BaggageSourceMessage,
    BagTruth,
    CycleReport,
    NodeReady,
    PlannerVerdict,
    SplineTrajectory,
)
from aostp_planner.trajectory import Trajectory
from baggage_cell_sim.cell_runtime import (
    AT_PICKUP,
    PICKED,
    BagReport,
    CellRuntime,
    Event,
    JointSample,
)
from baggage_cell_sim.cycle import load_cell_config
from baggage_cell_sim.recorder_pacing import RecorderPacing
from baggage_cell_sim.reference_check import ReferenceRejected, check_reference

PLANNER = "aostp_planner"
RECORDER = "aostp_recorder"
#: Nodes whose restart during a motion means no stage-1 correction can come, per scenario:
#: the planner and the nodes whose inputs stage 1 needs (the scenario table).
STAGE1_NODES = {s.number: (PLANNER, *(f"aostp_{role}" for role in s.stage1_input_roles))
                for s in SCENARIOS.values() if s.has_stage1}


CLOCK_REPEAT_S = 0.2
"""Lockstep: while sim time stands still, /clock is re-sent every this much wall time, s."""

JOINT_STATE_LISTENERS = frozenset({"aostp_estimator", "aostp_recorder"})
"""Awaited nodes that also need /r3/joint_states from the first bag on (the estimator)."""


class ControllerNode(Node):
    """Simulated r3 + joint controller: /clock, /r3/joint_states, bag events, cycle reports."""

    def __init__(self, **kwargs) -> None:
        super().__init__("aostp_controller", **kwargs)
        p = self._declare_parameters()
        from aostp_planner.config import default_config

        self.config = default_config()
        self.bags = p["bags"]
        self.exit_when_done = p["exit_when_done"]
        self.sim_time = p["sim_time"]
        self.lockstep = p["lockstep"] and self.sim_time
        self.rtf = p["real_time_factor"]
        self.clock_period_s = p["clock_period_s"]
        self.real_time_stage1 = p["real_time_stage1"] and not self.lockstep
        self._last_clock = -math.inf
        self._last_clock_wall = -math.inf   # wall time of the last /clock sent while waiting
        self.lockstep_timeout_s = p["lockstep_timeout_s"]
        self.pacing = RecorderPacing(p["recorder_lag_s"], p["recorder_stale_s"]) \
            if p["pace_on_recorder"] and self.lockstep else None
        self._last_sample_t: float | None = None   # stamp of the newest joint state sent [s]
        self.resend_period_s = p["resend_period_s"]
        self.startup_timeout_s = p["startup_timeout_s"]
        self.wait_for_planner = p["wait_for_planner"]
        self.wait_for_nodes = {n.strip() for n in p["wait_for_nodes"].split(",") if n.strip()}
        self.fault_barriers = _parse_fault_barriers(p["fault_barriers"])
        self.bag_source = p["bag_source"]
        self.scenario = p["scenario"]
        rate = self.cell.controller.rate_hz
        every = rate / p["joint_state_rate_hz"]
        if abs(every - round(every)) > 1e-9 or round(every) < 1:
            raise ParameterError(f"parameter 'joint_state_rate_hz' must divide the controller "
                                 f"rate {rate:g} Hz, got {p['joint_state_rate_hz']!r}")
        t_start = p["sim_start_s"] if self.sim_time else time.time()
        self.runtime = CellRuntime(
            cell=self.cell, config=self.config, return_trajectory=None,
            scenario=self.scenario, t_start=t_start, seed=p["seed"], noise=p["noise"],
            joint_state_every=int(round(every)), grace_s=p["grace_s"], lockstep=self.lockstep,
            lockstep_delta_s=p["lockstep_delta_s"], expected_bags=self.bags,
            enforce_wall_deadlines=p["enforce_wall_deadlines"])
        self.done = False
        self.started = not self.wait_for_planner
        self._wall_start = time.monotonic()
        self._sim_anchor: tuple[float, float, float] | None = None
        self._wait: tuple[str, float] | None = None    # (what, wall s since) while paused
        self._last_resend = -math.inf
        self._truth: dict[str, float] = {}
        self._bsm_order: list[str] = []
        self.reports_published = 0
        self.readiness = ReadinessTracker(self.wait_for_nodes, p["planner_timeout_s"])
        self.intake_nodes = self.wait_for_nodes - {RECORDER}
        self._instances_at_t0: dict[str, int | None] = {}
        self._fault_wait: tuple[str, int | None, float] | None = None  # (node, old id, wall)

        self.pub_clock = self.create_publisher(ClockMsg, topics.CLOCK, topics.clock_qos())
        self.pub_js = self.create_publisher(JointState, topics.JOINT_STATES,
                                            topics.joint_states_qos())
        self.pub_event = self.create_publisher(BagEvent, topics.BAG_EVENT, topics.bag_event_qos())
        self.pub_report = self.create_publisher(CycleReport, topics.CYCLE_REPORT,
                                                topics.cycle_report_qos())
        self.diagnostics = DiagnosticsPublisher(  # stamped with the sim time of the cell
            self, "aostp_controller", "manutec_r3", stamp=lambda: s_to_stamp(self.runtime.now))
        self.diagnostics.start_periodic(self._periodic_status)
        self.create_subscription(BagTruth, topics.BAG_TRUTH, self._on_truth,
                                 topics.bag_truth_qos())
        self.create_subscription(BaggageSourceMessage, topics.BSM, self._on_bsm, topics.bsm_qos())
        self.create_subscription(SplineTrajectory, topics.REFERENCE, self._on_reference,
                                 topics.reference_qos())
        self.create_subscription(SplineTrajectory, topics.RETURN_REFERENCE,
                                 self._on_return_reference, topics.return_reference_qos())
        self.create_subscription(PlannerVerdict, topics.PLANNER_VERDICT, self._on_verdict,
                                 topics.planner_verdict_qos())
        self.create_subscription(NodeReady, topics.NODE_READY, self._on_node_ready,
                                 topics.node_ready_reader_qos())
        if self.pacing is not None:
            self.create_subscription(ClockMsg, topics.RECORDER_PROGRESS, self._on_recorder_progress,
                                     topics.recorder_progress_qos())
        self.create_timer(0.001, self._on_timer, clock=Clock(clock_type=ClockType.STEADY_TIME))
        self._publish_clock()
        self.get_logger().info(
            f"scenario {self.scenario}, {'sim' if self.sim_time else 'real'} time, "
            f"{self.bags or 'unlimited'} bags, lockstep {self.lockstep}, waiting for "
            f"{', '.join(sorted(self.wait_for_nodes)) or 'any planner'}")

    def _periodic_status(self) -> tuple[int, str, dict[str, object]]:
        """The periodic /diagnostics status (DiagnosticsPublisher.start_periodic):
        (level, message, key values)."""
        waiting = self._wait[0] if self._wait is not None else ""
        return 0, f"{self.reports_published} bags done" + (f", waiting for {waiting}"
                                                            if waiting else ""), {
            "bags_handled": self.reports_published, "bags": self.bags, "done": self.done,
            "started": self.started, "waiting_for": waiting, "sim_time_s": self.runtime.now}

    # -- parameters -------------------------------------------------------------------------------
    def _declare_parameters(self) -> dict:
        p: dict = {}
        d = lambda name, default, text, **kw: p.__setitem__(  # noqa: E731
            name, declare(self, name, default, text, **kw))
        d("scenario", 5, f"scenario {SCENARIO_TEXT}", int_range=SCENARIO_RANGE)
        d("bags", 0, "stop after this many bags (0 = run on)", int_range=(0, 1_000_000))
        d("seed", 0, "seed of the sensor noise", int_range=(0, 2**31 - 1))
        d("sim_time", True, "true: own /clock and step as fast as possible; false: wall clock")
        d("real_time_factor", 0.0, "sim time: cap on sim/wall speed, 0 = none",
          float_range=(0.0, 1000.0))
        d("clock_period_s", 0.005, "sim time: publish /clock every this much sim time "
          "(and at every bag event), s", float_range=(0.0, 0.1))
        d("real_time_stage1", True, "free-running sim time (lockstep false): run [t_0, t_0 + "
          "t_1] of each motion at real time (scenarios 5, 6)")
        d("lockstep", True, "sim time: hold sim time at every moment a node must act until "
          "it has (docs/lockstep.md); false: free-running sim time")
        d("lockstep_timeout_s", 60.0, "lockstep: failure timeout of one wait, wall s",
          float_range=(0.01, 3600.0))
        d("resend_period_s", 1.0, "lockstep: re-send the AT_PICKUP of a bag waiting for the "
          "planner this often, wall s", float_range=(0.05, 60.0))
        d("lockstep_delta_s", 0.02, "lockstep: pause at t_0 + t_1 - delta, s",
          float_range=(0.0, 0.1))
        d("enforce_wall_deadlines", False, "a planner answer that missed its real-time "
          "deadline takes its real consequence (stage 0: manual handling, stage 1: keep "
          "stage 0)")
        d("fault_barriers", "", "lockstep: 'BAG:NODE@picked|pickup,...': hold sim time at that "
          "event of that bag until NODE has a new READY instance (injected kills)")
        d("grace_s", 0.5, "real time: wait this long after the dwell for a reference, s",
          float_range=(0.0, 60.0))
        d("exit_when_done", False, "exit 0 after the last bag")
        d("bag_source", "truth", "bag order: 'truth' (/sim/bag_truth) or 'bsm' (/cell/bsm)",
          choices=("truth", "bsm"))
        d("noise", True, "encoder quantisation, tachometer and actuator noise")
        d("joint_state_rate_hz", 250.0, "JointState rate (divides the controller rate), Hz",
          float_range=(1.0, 1000.0))
        d("sim_start_s", 100.0, "sim time at start-up, s", float_range=(0.0, 1e9))
        d("wait_for_planner", True, "hold the first bag until the awaited nodes are ready")
        d("wait_for_nodes", "", "comma-separated node names that must be READY on "
          "/cell/node_ready before a bag is taken and whose /cell/bag_event subscription must "
          "be matched ('' = any planner publishing references and any bag-event subscriber)")
        d("startup_timeout_s", 300.0, "wait for the awaited nodes at most this long before "
          "the first bag, wall s", float_range=(0.0, 3600.0))
        d("planner_timeout_s", 3.0, "an awaited node not heard for this long is not live: "
          "no new bag until it is READY again, wall s", float_range=(0.1, 600.0))
        d("pace_on_recorder", False, "lockstep: do not step while the newest joint state is "
          "more than recorder_lag_s ahead of the recorder's /recorder/progress (a recording "
          "without lost samples; set by aostp cell --record)")
        d("recorder_lag_s", 0.5, "lockstep: how far sim time may run ahead of the recorder, "
          "sim s", float_range=(0.01, 3.0))
        d("recorder_stale_s", 10.0, "lockstep: stop waiting for a recorder whose progress "
          "has not advanced for this long, wall s", float_range=(0.5, 600.0))
        d("cell_config", "", "path of a cell.yaml ('' = the packaged one)")
        try:
            cell = load_cell_config(p["cell_config"] or None)
        except ConfigError as exc:
            raise ParameterError(f"parameter 'cell_config': {exc}") from exc
        c = cell.cycle  # defaults: cell.yaml, cell_constants.yaml (pickup dwell, t_1)
        d("pickup_dwell_s", c.pickup_dwell_s, "pick-up dwell (strapping), s",
          float_range=(0.0, 60.0))
        d("drop_dwell_s", c.drop_dwell_s, "drop dwell (cutting the straps), s",
          float_range=(0.0, 60.0))
        d("t_1_s", c.t_1_s, "stage-1 switch time after t_0, s", float_range=(0.01, 10.0))
        cycle = dataclasses.replace(c, pickup_dwell_s=p["pickup_dwell_s"],
                                    drop_dwell_s=p["drop_dwell_s"], t_1_s=p["t_1_s"])
        self.cell = dataclasses.replace(cell, cycle=cycle)
        try:
            _parse_fault_barriers(p["fault_barriers"])
        except ValueError as exc:
            raise ParameterError(f"parameter 'fault_barriers': {exc}") from exc
        return p

    # -- inputs -----------------------------------------------------------------------------------
    def _on_truth(self, msg: BagTruth) -> None:
        self._truth[msg.tag_number] = msg.true_mass_kg
        if self.bag_source == "truth":
            self.runtime.enqueue(msg.tag_number, msg.true_mass_kg)
        else:
            self._enqueue_bsm_bags()

    def _on_bsm(self, msg: BaggageSourceMessage) -> None:
        if self.bag_source == "bsm" and msg.tag_number and msg.tag_number not in self._bsm_order:
            self._bsm_order.append(msg.tag_number)
            self._enqueue_bsm_bags()

    def _enqueue_bsm_bags(self) -> None:
        while self._bsm_order and self._bsm_order[0] in self._truth:
            tag = self._bsm_order.pop(0)
            self.runtime.enqueue(tag, self._truth[tag])

    def _on_reference(self, msg: SplineTrajectory) -> None:
        note = self.runtime.offer_reference(msg)
        if "rejected" in note or "late" in note:
            self._diagnose(DiagnosticStatus.WARN, note, msg.tag_number)

    def _on_return_reference(self, msg: SplineTrajectory) -> None:
        """The planner's empty return motion: the nominal one (no tag) checked like every
        reference (from the nominal end point, 0 kg), then run after every drop to the nominal
        end point; a rejected one is not used. One with a bag's tag (from its corrected
        target) goes to the runtime, which checks it when that bag's return starts."""
        if msg.tag_number:
            self.runtime.offer_return(msg)
            return
        nominal = self.config.problem.nominal
        try:
            checked = check_reference(msg, config=self.config, tag_number="",
                                      stage=SplineTrajectory.STAGE_RETURN,
                                      theta_start=np.asarray(nominal.theta_f, dtype=float))
        except ReferenceRejected as exc:
            text = f"return reference rejected: {exc}"
            self.get_logger().error(text)
            self._diagnose(DiagnosticStatus.ERROR, text, "")
            return
        traj = checked.trajectory
        self.runtime.set_return_trajectory(
            Trajectory(traj.gamma_beta, traj.gamma_theta, 0.0, 0.0, self.config))

    def _on_verdict(self, msg: PlannerVerdict) -> None:
        self.runtime.on_verdict(msg.tag_number, msg.stage, msg.verdict, msg.cause,
                                msg.deadline_missed, msg.reason,
                                mass_information=msg.mass_information,
                                target_information=msg.target_information,
                                wall_latency_s=msg.wall_latency_s)

    def _on_recorder_progress(self, msg: ClockMsg) -> None:
        assert self.pacing is not None
        self.pacing.on_progress(msg.clock.sec + 1e-9 * msg.clock.nanosec, time.monotonic())

    def _on_node_ready(self, msg: NodeReady) -> None:
        became_ready = self.readiness.update(msg.node_name, msg.instance_id, msg.state,
                                             msg.reason, time.monotonic())
        if became_ready and msg.node_name in self.intake_nodes and self.started:
            self.get_logger().info(f"{msg.node_name} ready (instance {msg.instance_id:x})")
            self._resend_pickup()        # a new instance missed the bag in hand's AT_PICKUP

    # -- readiness --------------------------------------------------------------------------------
    def _planner_connected(self) -> bool:
        """Every awaited node is READY and hears the bag events (or, with none named, a
        planner publishes references and someone hears the bag events)."""
        if not self.wait_for_nodes:
            return (self.count_publishers(topics.REFERENCE) > 0
                    and self.pub_event.get_subscription_count() > 0)
        listening = {info.node_name for info in
                     self.get_subscriptions_info_by_topic(topics.BAG_EVENT)}
        sampling = {info.node_name for info in
                    self.get_subscriptions_info_by_topic(topics.JOINT_STATES)}
        need_samples = self.wait_for_nodes & JOINT_STATE_LISTENERS
        return (self.readiness.all_ready(time.monotonic())
                and self.wait_for_nodes <= listening
                and self.pub_event.get_subscription_count() >= len(self.wait_for_nodes)
                and need_samples <= sampling
                and self.pub_js.get_subscription_count() >= len(need_samples))

    def _update_availability(self) -> None:
        """Intake held while an awaited node is not READY and live (sim and real time)."""
        if not self.intake_nodes:
            return
        rt = self.runtime
        now = time.monotonic()
        ready = self.readiness.all_ready(now, self.intake_nodes)
        rt.planner_available = PLANNER not in self.intake_nodes or \
            self.readiness.is_ready(PLANNER, now)
        if ready == (not rt.hold_intake):
            return
        rt.hold_intake = not ready
        text = ("no new bag until these nodes are ready: "
                + self.readiness.waiting_for(now, self.intake_nodes)) if not ready \
            else "every node ready: bag intake resumes"
        self.get_logger().warning(text)
        self._diagnose(DiagnosticStatus.WARN if not ready else DiagnosticStatus.OK, text,
                       rt.bag.tag if rt.bag else "")

    # -- stepping ---------------------------------------------------------------------------------
    def _on_timer(self) -> None:
        if self.done:
            return
        if not self.started:
            waited = time.monotonic() - self._wall_start
            if self._planner_connected() or waited > self.startup_timeout_s:
                if waited > self.startup_timeout_s:
                    self.get_logger().error(
                        "starting without the awaited nodes after "
                        f"{self.startup_timeout_s:g} s: "
                        + self.readiness.waiting_for(time.monotonic()))
                self.started = True
                if not self.sim_time:
                    self.runtime.set_clock(time.time())
            return
        rt = self.runtime
        self._update_availability()
        deadline = time.monotonic() + 0.005   # short batches: the executor stays responsive
        while time.monotonic() < deadline and not self.done:
            self._check_fault_barrier()
            if rt.paused:
                self._waiting(rt.pause_reason)
                return
            self._wait = None
            if not self._may_advance():
                return
            events, samples, reports = rt.step()
            self._publish(events, samples, reports)

    def _waiting(self, what: str) -> None:
        """Lockstep: sim time stands still; re-send requests, apply the failure timeout."""
        now = time.monotonic()
        if self._wait is None or self._wait[0] != what:
            self._wait = (what, now)
            self._publish_clock(force=True)     # every node sees the exact time of the wait
            self._last_clock_wall = now
        elif now - self._last_clock_wall >= CLOCK_REPEAT_S:
            # rclpy's /clock subscription is best effort, depth 1: a node that lost the one
            # message of the wait (a loaded machine) would never see the time it must act at
            self._publish_clock(force=True)
            self._last_clock_wall = now
        rt = self.runtime
        since = self._wait[1]
        if rt.awaits_planner or what == "return reference":
            ready = self.readiness.ready_since(PLANNER)
            since = max(since, ready) if ready is not None else since
            self._check_stage1_nodes()
            if now - self._last_resend >= self.resend_period_s:
                self._resend_pickup()
        if now - since > self.lockstep_timeout_s:
            text = f"lockstep failure timeout: no {what} within {self.lockstep_timeout_s:g} s"
            self.get_logger().error(text)
            self._diagnose(DiagnosticStatus.ERROR, text, rt.bag.tag if rt.bag else "")
            rt.lockstep_timeout()
            self._fault_wait = None
            self._wait = None

    def _resend_pickup(self) -> None:
        """Re-publish the AT_PICKUP of the bag waiting for its stage-0 answer (original stamp
        in sim time; the planner answers a repeated request with its earlier answer)."""
        self._last_resend = time.monotonic()
        event = self.runtime.pending_pickup()
        if event is not None and (self.lockstep or self.runtime.now <= event.t
                                  + self.cell.cycle.pickup_dwell_s):
            self._publish_event(event)

    def _check_stage1_nodes(self) -> None:
        """A node the stage-1 correction needs restarted since t_0: keep stage 0."""
        rt = self.runtime
        if rt.pause_reason != "stage-1 decision":
            return
        for name in STAGE1_NODES.get(self.scenario, ()):
            if name in self._instances_at_t0 and \
                    self.readiness.instance(name) != self._instances_at_t0[name]:
                rt.keep_stage0(Stage1Outcome.NODE_RESTARTED,
                               f"{name} restarted during the motion: kept stage 0")
                return

    def _check_fault_barrier(self) -> None:
        """Lockstep: at an injected kill, hold sim time until the node's new instance is READY."""
        if self._fault_wait is None:
            return
        name, old, _ = self._fault_wait
        now = time.monotonic()
        if self.readiness.instance(name) not in (None, old) and self.readiness.is_ready(name, now):
            self.get_logger().info(f"{name} back after the injected kill: sim time goes on")
            self._fault_wait = None
            self.runtime.freeze = ""
            self._resend_pickup()

    def _arm_fault_barrier(self, event: Event) -> None:
        rt = self.runtime
        kind = {AT_PICKUP: "pickup", PICKED: "picked"}.get(event.code)
        if kind is None:
            return
        if event.code == PICKED:
            self._instances_at_t0 = {n: self.readiness.instance(n)
                                     for n in STAGE1_NODES.get(self.scenario, ())}
        if not self.lockstep or rt.bag is None or rt.bag.tag != event.tag:
            return
        name = self.fault_barriers.get((rt.bag.number, kind))
        if name is not None and self._fault_wait is None:
            self._fault_wait = (name, self.readiness.instance(name), time.monotonic())
            rt.freeze = f"restart of {name} (injected kill at bag {rt.bag.number} {kind})"

    def _may_advance(self) -> bool:
        rt = self.runtime
        wall = time.monotonic()
        if not self.sim_time:
            return rt.now + rt.dt <= time.time()
        if self.pacing is not None and not self.pacing.given_up:
            if self.pacing.holds(self._last_sample_t, wall):
                return False
            if self.pacing.given_up:
                self.get_logger().warning(
                    f"the recorder's progress has not advanced for {self.pacing.stale_s:g} s: "
                    "sim time no longer waits for it (its recording may lose samples)")
        rtf = self.rtf if rt.busy else 1.0
        if self.real_time_stage1 and rt.in_stage1_window:
            # free-running sim time: the estimator and planner get the wall time of a real cell
            rtf = min(rtf, 1.0) if rtf > 0.0 else 1.0
        if rtf <= 0.0:
            self._sim_anchor = None
            return True
        if self._sim_anchor is None or self._sim_anchor[2] != rtf:
            self._sim_anchor = (wall, rt.now, rtf)
        w0, s0, _ = self._sim_anchor
        return rt.now <= s0 + rtf * (wall - w0)

    # -- outputs ----------------------------------------------------------------------------------
    def _publish_clock(self, force: bool = True) -> None:
        """Publish /clock (sim time): every ``clock_period_s`` of sim time, and at each event.

        Every node with use_sim_time handles each /clock message in Python; at the 500 Hz
        step rate that cost the check-in, estimator and planner nodes a third to half a core
        each. Their timers and stamps need no finer grain than a few milliseconds.
        """
        if not self.sim_time:
            return
        now = self.runtime.now
        if force or now - self._last_clock >= self.clock_period_s - 1e-12:
            self.pub_clock.publish(ClockMsg(clock=s_to_stamp(now)))
            self._last_clock = now

    def _publish(self, events: list[Event], samples: list[JointSample],
                 reports: list[BagReport]) -> None:
        self._publish_clock(force=bool(events or reports))
        for s in samples:
            js = JointState(name=list(topics.JOINT_NAMES), position=s.q.tolist(),
                            velocity=s.qd.tolist(), effort=s.tau.tolist())
            js.header.stamp = s_to_stamp(s.t)
            self.pub_js.publish(js)
            self._last_sample_t = s.t
        for e in events:
            self._publish_event(e)
            self._arm_fault_barrier(e)
            if e.code in (BagEvent.MANUAL_HANDLING, BagEvent.PROTECTIVE_STOP):
                self._diagnose(DiagnosticStatus.WARN if e.code == BagEvent.MANUAL_HANDLING
                               else DiagnosticStatus.ERROR, e.reason, e.tag)
        for r in reports:
            self.pub_report.publish(self._report_msg(r))
            self.reports_published += 1
            self.get_logger().info(
                f"bag {r.tag}: motion {r.motion_time_s:.3f} s, cycle {r.cycle_time_s:.3f} s, "
                f"effort {r.control_effort_total:.4g} V^2 s"
                + (", manual handling" if r.manual_handling else ""))
        if self.bags and self.reports_published >= self.bags and not self.done:
            self.done = True
            self._diagnose(DiagnosticStatus.OK, f"done: {self.reports_published} bags", "")
            self.pub_report.wait_for_all_acked(Duration(seconds=2.0))

    def _publish_event(self, e: Event) -> None:
        msg = BagEvent(tag_number=e.tag, event=e.code, reason=e.reason, stamp=s_to_stamp(e.t))
        msg.header.stamp = s_to_stamp(e.t)
        self.pub_event.publish(msg)

    def _report_msg(self, r: BagReport) -> CycleReport:
        msg = CycleReport(
            tag_number=r.tag, scenario=r.scenario, true_mass_kg=r.true_mass_kg,
            known_mass_mean_kg=r.known_mass_mean_kg, known_mass_stddev_kg=r.known_mass_stddev_kg,
            knowledge=r.knowledge, mass_information=int(r.mass_information),
            target_information=int(r.target_information),
            stage0_mass_information=int(r.stage0_mass_information),
            stage0_latency_s=float(r.stage0_latency_s),
            method=r.method, motion_time_s=r.motion_time_s,
            cycle_time_s=r.cycle_time_s, pickup_dwell_s=r.pickup_dwell_s,
            reference_wait_s=r.reference_wait_s, drop_dwell_s=r.drop_dwell_s,
            return_wait_s=r.return_wait_s, return_time_s=r.return_time_s,
            control_effort=list(r.control_effort),
            control_effort_total=r.control_effort_total,
            final_position_error_rad=list(r.final_position_error_rad),
            peak_torque_ratio=r.peak_torque_ratio, late_correction=r.late_correction,
            protective_stop=r.protective_stop, manual_handling=r.manual_handling,
            manual_cause=int(r.manual_cause), stage1_outcome=int(r.stage1_outcome),
            anomalies=list(r.anomalies))
        msg.header.stamp = s_to_stamp(r.t_end)
        return msg

    def _diagnose(self, level: bytes, message: str, tag: str) -> None:
        self.diagnostics.publish(level, message, {"tag_number": tag})


def _parse_fault_barriers(text: str) -> dict[tuple[int, str], str]:
    """'BAG:NODE@picked|pickup,...' -> {(bag number, event): node name}; ValueError if bad."""
    out: dict[tuple[int, str], str] = {}
    for item in (part.strip() for part in text.split(",")):
        if not item:
            continue
        bag, _, rest = item.partition(":")
        name, _, event = rest.partition("@")
        if not bag.isdigit() or int(bag) < 1 or not name or event not in ("picked", "pickup"):
            raise ValueError(f"item {item!r} must be BAG:NODE@picked or BAG:NODE@pickup")
        out[(int(bag), event)] = name
    return out


def _finished(node: ControllerNode) -> bool:
    """The controller's run ends after the last bag when ``exit_when_done``."""
    return node.done and node.exit_when_done


def main(args: list[str] | None = None) -> None:
    """Run the controller node (exit 2 on a bad parameter)."""
    raise SystemExit(run_node("aostp_controller", ControllerNode, _finished, args))


if __name__ == "__main__":
    main()
