"""ROS 2 node: the simulated MANUTEC r3 with its joint controller, driving the bag sequence.

Thin adapter around :class:`baggage_cell_sim.cell_runtime.CellRuntime` (plant, control law,
effort, protective stop, sequence). In sim-time mode (``sim_time: true``) it owns /clock and
steps the plant as fast as possible (``real_time_factor`` caps it; 0 = no cap; while no bag
is waiting it runs at 1x); otherwise it follows the wall clock. Topics and QoS:
:mod:`aostp_planner.topics`.

Planner lost: once a planner has been heard on /planner/status (periodic, steady clock), no
new bag is taken while it has been silent for ``planner_timeout_s`` of wall time (killed,
hung, restarting); the bag in hand finishes on its verified reference (or goes to manual
handling when none comes), and intake resumes once the planner has been heard again for
``PLANNER_SETTLE_S`` (its subscriptions need discovery time, else it would miss the next
AT_PICKUP). Without this
the cell would send the whole queue to manual handling ("no reference") during an outage.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import re
import time

import numpy as np
import rclpy
from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.clock import Clock, ClockType
from rclpy.duration import Duration
from rclpy.node import Node
from rosgraph_msgs.msg import Clock as ClockMsg
from sensor_msgs.msg import JointState

from aostp_msgs.msg import (
    BagEvent,
    BaggageSourceMessage,
    BagTruth,
    CycleReport,
    PlannerStatus,
    SplineTrajectory,
)
from aostp_planner import topics
from aostp_planner.node_params import ParameterError, declare, run_node
from baggage_cell_sim.cell_runtime import BagReport, CellRuntime, Event, JointSample
from baggage_cell_sim.cycle import CellConfigError, load_cell_config

_RETURN_CACHE: dict[int, object] = {}
PLANNER_SETTLE_S = 1.5
"""After a planner outage, intake resumes once it has been heard again this long, wall s."""
_STATUS_RE = re.compile(r"(no correction|manual handling)\D*(\d{10})\s*:?\s*(.*)")


def to_time(t: float) -> Time:
    """Seconds -> builtin_interfaces/Time (nanoseconds rounded)."""
    ns = int(round(t * 1e9))
    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def return_trajectory(config):
    """The empty return theta_f -> theta_0: deterministic optimum for 0 kg, solved once.

    Cached in memory and on disk next to the compiled solver (``<cache>/<problem key>/
    return_trajectory.json``); a cached file is used only if it passes verification again.
    """
    key = id(config)
    if key in _RETURN_CACHE:
        return _RETURN_CACHE[key]
    from aostp_planner.problem import AostpProblem, MassModel
    from aostp_planner.solver_cache import cache_dir, cache_key
    from aostp_planner.trajectory import Trajectory

    path = cache_dir() / cache_key(AostpProblem(config)) / "return_trajectory.json"
    traj = None
    try:
        data = json.loads(path.read_text())
        traj = Trajectory(np.asarray(data["gamma_beta"]), np.asarray(data["gamma_theta"]),
                          0.0, 0.0, config)
        if not traj.verify((0.0, 0.0)).ok:
            traj = None
    except (OSError, ValueError, KeyError, TypeError):
        traj = None
    if traj is None:
        from aostp_planner.solve import AostpSolver

        solver = AostpSolver(config)
        nominal = config.problem.nominal
        sol = solver.solve(solver.stage0_input(MassModel(0.0, 0.0), theta_f=nominal.theta_0,
                                               theta_0=nominal.theta_f))
        if not sol.verified:
            raise RuntimeError(f"return trajectory solve failed: {sol.status}")
        traj = sol.trajectory
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = path.with_suffix(f".{os.getpid()}.tmp")
            tmp.write_text(json.dumps({"gamma_beta": traj.gamma_beta.tolist(),
                                       "gamma_theta": traj.gamma_theta.tolist()}))
            tmp.replace(path)
        except OSError:
            pass
    _RETURN_CACHE[key] = traj
    return traj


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
        self.rtf = p["real_time_factor"]
        self.clock_period_s = p["clock_period_s"]
        self.real_time_stage1 = p["real_time_stage1"]
        self._last_clock = -math.inf
        self.lockstep_timeout_s = p["lockstep_timeout_s"]
        self.startup_timeout_s = p["startup_timeout_s"]
        self.wait_for_planner = p["wait_for_planner"]
        self.wait_for_nodes = {n.strip() for n in p["wait_for_nodes"].split(",") if n.strip()}
        self.bag_source = p["bag_source"]
        self.scenario = p["scenario"]
        rate = self.cell.controller.rate_hz
        every = rate / p["joint_state_rate_hz"]
        if abs(every - round(every)) > 1e-9 or round(every) < 1:
            raise ParameterError(f"parameter 'joint_state_rate_hz' must divide the controller "
                                 f"rate {rate:g} Hz, got {p['joint_state_rate_hz']!r}")
        t_start = p["sim_start_s"] if self.sim_time else time.time()
        self.runtime = CellRuntime(
            cell=self.cell, config=self.config, return_trajectory=return_trajectory(self.config),
            scenario=self.scenario, t_start=t_start, seed=p["seed"], noise=p["noise"],
            joint_state_every=int(round(every)), grace_s=p["grace_s"], lockstep=p["lockstep"],
            lockstep_delta_s=p["lockstep_delta_s"])
        self.done = False
        self.started = not (self.sim_time and self.wait_for_planner)
        self._wall_start = time.monotonic()
        self._sim_anchor: tuple[float, float, float] | None = None
        self._pause_since: float | None = None
        self._truth: dict[str, float] = {}
        self._bsm_order: list[str] = []
        self.reports_published = 0
        self.planner_timeout_s = p["planner_timeout_s"]
        self._planner_heard: float | None = None
        self._heard_since: float | None = None     # start of hearing it again after a loss

        self.pub_clock = self.create_publisher(ClockMsg, topics.CLOCK, topics.clock_qos())
        self.pub_js = self.create_publisher(JointState, topics.JOINT_STATES,
                                            topics.joint_states_qos())
        self.pub_event = self.create_publisher(BagEvent, topics.BAG_EVENT, topics.bag_event_qos())
        self.pub_report = self.create_publisher(CycleReport, topics.CYCLE_REPORT,
                                                topics.cycle_report_qos())
        self.pub_diag = self.create_publisher(DiagnosticArray, topics.DIAGNOSTICS,
                                              topics.diagnostics_qos())
        self.create_subscription(BagTruth, topics.BAG_TRUTH, self._on_truth,
                                 topics.bag_truth_qos())
        self.create_subscription(BaggageSourceMessage, topics.BSM, self._on_bsm, topics.bsm_qos())
        self.create_subscription(SplineTrajectory, topics.REFERENCE, self._on_reference,
                                 topics.reference_qos())
        self.create_subscription(PlannerStatus, topics.PLANNER_STATUS, self._on_status,
                                 topics.planner_status_qos())
        self.create_timer(0.001, self._on_timer, clock=Clock(clock_type=ClockType.STEADY_TIME))
        self._publish_clock()
        self.get_logger().info(
            f"scenario {self.scenario}, {'sim' if self.sim_time else 'real'} time, "
            f"{self.bags or 'unlimited'} bags, lockstep {p['lockstep']}")

    # -- parameters -------------------------------------------------------------------------------
    def _declare_parameters(self) -> dict:
        p: dict = {}
        d = lambda name, default, text, **kw: p.__setitem__(  # noqa: E731
            name, declare(self, name, default, text, **kw))
        d("scenario", 5, "scenario 1..7", int_range=(1, 7))
        d("bags", 0, "stop after this many bags (0 = run on)", int_range=(0, 1_000_000))
        d("seed", 0, "seed of the sensor noise", int_range=(0, 2**31 - 1))
        d("sim_time", True, "true: own /clock and step as fast as possible; false: wall clock")
        d("real_time_factor", 0.0, "sim time: cap on sim/wall speed, 0 = none",
          float_range=(0.0, 1000.0))
        d("clock_period_s", 0.005, "sim time: publish /clock every this much sim time "
          "(and at every bag event), s", float_range=(0.0, 0.1))
        d("real_time_stage1", True, "sim time: run [t_0, t_0 + t_1] of each motion at real "
          "time (scenarios 5, 6), so the estimator and planner have the wall time of a real "
          "cell for the stage-1 correction")
        d("lockstep", False, "test option: pause sim time until the planner answered")
        d("lockstep_timeout_s", 10.0, "lockstep: wall-clock wait at most, s",
          float_range=(0.01, 600.0))
        d("lockstep_delta_s", 0.02, "lockstep: pause at t_0 + t_1 - delta, s",
          float_range=(0.0, 0.1))
        d("grace_s", 0.5, "wait this long after the dwell for a reference, s",
          float_range=(0.0, 60.0))
        d("exit_when_done", False, "exit 0 after the last bag")
        d("bag_source", "truth", "bag order: 'truth' (/sim/bag_truth) or 'bsm' (/cell/bsm)",
          choices=("truth", "bsm"))
        d("noise", True, "encoder quantisation, tachometer and actuator noise")
        d("joint_state_rate_hz", 250.0, "JointState rate (divides the controller rate), Hz",
          float_range=(1.0, 1000.0))
        d("sim_start_s", 100.0, "sim time at start-up, s", float_range=(0.0, 1e9))
        d("wait_for_planner", True, "sim time: hold the clock until a planner is connected")
        d("wait_for_nodes", "", "sim time: comma-separated node names whose /cell/bag_event "
          "subscription must be matched before the first bag ('' = any one subscriber; the "
          "launcher names every node it starts, so none misses bag 1)")
        d("startup_timeout_s", 30.0, "sim time: wait for the planner at most, s",
          float_range=(0.0, 3600.0))
        d("planner_timeout_s", 3.0, "take no new bag while the planner (once heard) has been "
          "silent on /planner/status this long, wall s (0 = never hold)",
          float_range=(0.0, 600.0))
        d("cell_config", "", "path of a cell.yaml ('' = the packaged one)")
        try:
            cell = load_cell_config(p["cell_config"] or None)
        except CellConfigError as exc:
            raise ParameterError(f"parameter 'cell_config': {exc}") from exc
        c = cell.cycle
        d("pickup_dwell_s", c.pickup_dwell_s, "pick-up dwell (strapping), s",
          float_range=(0.0, 60.0))
        d("drop_dwell_s", c.drop_dwell_s, "drop dwell (cutting the straps), s",
          float_range=(0.0, 60.0))
        d("t_1_s", c.t_1_s, "stage-1 switch time after t_0, s", float_range=(0.01, 10.0))
        cycle = dataclasses.replace(c, pickup_dwell_s=p["pickup_dwell_s"],
                                    drop_dwell_s=p["drop_dwell_s"], t_1_s=p["t_1_s"])
        self.cell = dataclasses.replace(cell, cycle=cycle)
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

    def _on_status(self, msg: PlannerStatus) -> None:
        now = time.monotonic()
        if self.runtime.hold_intake and self._heard_since is None:
            self._heard_since = now
        self._planner_heard = now
        match = _STATUS_RE.search(msg.message)
        if match:
            self.runtime.planner_says(match[2], match[1], match[3])

    # -- stepping ---------------------------------------------------------------------------------
    def _planner_connected(self) -> bool:
        """The planner publishes references and every awaited node hears the bag events."""
        if self.count_publishers(topics.REFERENCE) == 0:
            return False
        listening = {info.node_name for info in
                     self.get_subscriptions_info_by_topic(topics.BAG_EVENT)}
        sampling = {info.node_name for info in
                    self.get_subscriptions_info_by_topic(topics.JOINT_STATES)}
        need_samples = self.wait_for_nodes & JOINT_STATE_LISTENERS
        return (self.wait_for_nodes <= listening and self.pub_event.get_subscription_count() > 0
                and need_samples <= sampling
                and self.pub_js.get_subscription_count() >= len(need_samples))

    def _on_timer(self) -> None:
        if self.done:
            return
        if not self.started:
            waited = time.monotonic() - self._wall_start
            if self._planner_connected() or waited > self.startup_timeout_s:
                if waited > self.startup_timeout_s:
                    self.get_logger().warning("no planner connected: starting anyway")
                self.started = True
            return
        rt = self.runtime
        self._check_planner()
        deadline = time.monotonic() + 0.005   # short batches: the executor stays responsive
        while time.monotonic() < deadline and not self.done:
            if rt.paused:
                self._pause_since = self._pause_since or time.monotonic()
                if time.monotonic() - self._pause_since > self.lockstep_timeout_s:
                    rt.lockstep_timeout()
                    self._diagnose(DiagnosticStatus.WARN, "lockstep timeout",
                                   rt.bag.tag if rt.bag else "")
                else:
                    return
            self._pause_since = None
            if not self._may_advance():
                return
            events, samples, reports = rt.step()
            self._publish(events, samples, reports)

    def _check_planner(self) -> None:
        """Hold the bag intake while a planner that was heard is silent (see the docstring)."""
        heard = self._planner_heard
        now = time.monotonic()
        silent = heard is not None and now - heard > self.planner_timeout_s
        if silent:
            self._heard_since = None
        lost = self.planner_timeout_s > 0.0 and heard is not None and (
            silent or (self.runtime.hold_intake and (
                self._heard_since is None or now - self._heard_since < PLANNER_SETTLE_S)))
        if lost != self.runtime.hold_intake:
            self.runtime.hold_intake = lost
            text = (f"planner silent for more than {self.planner_timeout_s:g} s: no new bag "
                    "until it is back" if lost else "planner back: bag intake resumes")
            self.get_logger().warning(text)
            self._diagnose(DiagnosticStatus.WARN if lost else DiagnosticStatus.OK, text,
                           self.runtime.bag.tag if self.runtime.bag else "")

    def _may_advance(self) -> bool:
        rt = self.runtime
        wall = time.monotonic()
        if not self.sim_time:
            return rt.now + rt.dt <= time.time()
        rtf = self.rtf if rt.busy else 1.0
        if self.real_time_stage1 and rt.in_stage1_window:
            # the estimator and planner get the wall time they have in the real cell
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
            self.pub_clock.publish(ClockMsg(clock=to_time(now)))
            self._last_clock = now

    def _publish(self, events: list[Event], samples: list[JointSample],
                 reports: list[BagReport]) -> None:
        self._publish_clock(force=bool(events or reports))
        for s in samples:
            js = JointState(name=list(topics.JOINT_NAMES), position=s.q.tolist(),
                            velocity=s.qd.tolist(), effort=s.tau.tolist())
            js.header.stamp = to_time(s.t)
            self.pub_js.publish(js)
        for e in events:
            msg = BagEvent(tag_number=e.tag, event=e.code, reason=e.reason, stamp=to_time(e.t))
            msg.header.stamp = to_time(e.t)
            self.pub_event.publish(msg)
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

    def _report_msg(self, r: BagReport) -> CycleReport:
        msg = CycleReport(
            tag_number=r.tag, scenario=r.scenario, true_mass_kg=r.true_mass_kg,
            known_mass_mean_kg=r.known_mass_mean_kg, known_mass_stddev_kg=r.known_mass_stddev_kg,
            knowledge=r.knowledge, method=r.method, motion_time_s=r.motion_time_s,
            cycle_time_s=r.cycle_time_s, control_effort=list(r.control_effort),
            control_effort_total=r.control_effort_total,
            final_position_error_rad=list(r.final_position_error_rad),
            peak_torque_ratio=r.peak_torque_ratio, late_correction=r.late_correction,
            protective_stop=r.protective_stop, manual_handling=r.manual_handling,
            anomalies=list(r.anomalies))
        msg.header.stamp = to_time(r.t_end)
        return msg

    def _diagnose(self, level: bytes, message: str, tag: str) -> None:
        status = DiagnosticStatus(level=level, name="aostp_controller", message=message,
                                  hardware_id="manutec_r3",
                                  values=[KeyValue(key="tag_number", value=tag)])
        array = DiagnosticArray(status=[status])
        array.header.stamp = to_time(self.runtime.now)
        self.pub_diag.publish(array)


def _spin(node: ControllerNode) -> int:
    while rclpy.ok() and not (node.done and node.exit_when_done):
        rclpy.spin_once(node, timeout_sec=0.05)
    return 0


def main(args: list[str] | None = None) -> None:
    """Run the controller node (exit 2 on a bad parameter)."""
    raise SystemExit(run_node("aostp_controller", ControllerNode, _spin, args))


if __name__ == "__main__":
    main()
