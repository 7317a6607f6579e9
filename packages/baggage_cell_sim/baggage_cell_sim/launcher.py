"""The cell launcher: every node as its own OS process, one monitor, a summary, clean shutdown.

Start order: recorder (``--record``), planner (waits until it publishes /planner/status, i.e.
theta_0R is ready and its subscriptions exist), estimator, vision (scenarios 6 and 7),
check-in, controller last (it owns /clock in sim-time mode and starts the bags). Each node runs
from its console script in the venv's bin folder, found through the ``console_scripts`` entry
point that names its module. Children run in their own session (a Ctrl-C on the terminal
reaches only the launcher, which then stops them in reverse order: SIGINT, then SIGTERM, then
SIGKILL after timeouts) and get SIGTERM from the kernel if the launcher itself dies
(PR_SET_PDEATHSIG), so no orphans are left.

DDS scope: ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST and the caller's ROS_DOMAIN_ID, or a random
one (1..200) when none is set.

A bag is *finished* by its CycleReport, or by a MANUAL_HANDLING event (a bag that never moves).
A bag is *lost* if check-in announced it (BSM) and it is not finished when the run ends; the
run fails (exit 1) on a lost bag, a node that died, or the timeout.

Faults and respawn (tests, soak; issue 7): ``faults`` is ``"ROLE:BAG:KIND,..."``. For the roles
checkin, estimator and vision the items become that node's ``faults`` parameter (see the nodes;
BAG is the cell's bag number: the n-th BSM, the n-th AT_PICKUP); ``kill:BAG:ROLE`` SIGKILLs ROLE
(planner, estimator, vision) when bag BAG is PICKED (in motion), ``kill:BAG:ROLE@pickup`` at its
AT_PICKUP, and the launcher restarts it (the restarted node gets the rest of its fault schedule,
renumbered). With ``respawn`` any planner/estimator/vision/recorder process that dies
unexpectedly is restarted as well, but still counted in ``nodes_died`` (the run fails). The
summary counts the faults injected, the restarts, the planner's "no correction" verdicts
(fallback at t_1: principle 2), the stage-1 corrections applied, per-tag CycleReports (exactly
one expected), the RSS of every node process (psutil; first sample after the first finished bag,
last, max) and the planner's latency per method (from its per-tag /planner/status texts).
"""

from __future__ import annotations

import ctypes
import json
import math
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from collections import Counter
from dataclasses import dataclass, field
from importlib.metadata import entry_points
from pathlib import Path
from typing import Any

from baggage_cell_sim.processes import child_env

FAULT_ROLES = ("checkin", "estimator", "vision")
#: Scenarios whose bag data are known long before loading (Table 2.1: "known early").
EARLY_KNOWLEDGE = (1, 3)
KILLABLE = ("planner", "estimator", "vision")
RESPAWNABLE = ("planner", "estimator", "vision", "recorder")
_STATUS_DETAIL = None  # compiled lazily (re)


def parse_faults(spec: str) -> tuple[dict[str, dict[int, str]], dict[int, list[tuple[str, str]]]]:
    """(per-role node schedules {role: {bag: kind}}, kills {bag: [(role, event)]}).

    LaunchError on a malformed item; the kinds of node faults are checked by the node itself
    (it refuses to start naming its ``faults`` parameter).
    """
    node: dict[str, dict[int, str]] = {}
    kills: dict[int, list[tuple[str, str]]] = {}
    for item in (part.strip() for part in spec.split(",")):
        if not item:
            continue
        parts = item.split(":")
        if len(parts) != 3 or not parts[1].isdigit() or int(parts[1]) < 1:
            raise LaunchError(f"--faults item {item!r} must be ROLE:BAG:KIND with BAG >= 1")
        role, bag, kind = parts[0], int(parts[1]), parts[2]
        if role == "kill":
            target, _, event = kind.partition("@")
            event = event or "picked"
            if target not in KILLABLE or event not in ("picked", "pickup"):
                raise LaunchError(f"--faults item {item!r}: kill:BAG:ROLE[@pickup] with ROLE "
                                  f"one of {list(KILLABLE)}")
            kills.setdefault(bag, []).append((target, event))
        elif role in FAULT_ROLES:
            if bag in node.setdefault(role, {}):
                raise LaunchError(f"--faults: bag {bag} has two {role} faults")
            node[role][bag] = kind
        else:
            raise LaunchError(f"--faults item {item!r}: ROLE must be one of "
                              f"{[*FAULT_ROLES, 'kill']}")
    return node, kills


def _schedule_text(schedule: dict[int, str], shift: int = 0) -> str:
    return ",".join(f"{b - shift}:{k}" for b, k in sorted(schedule.items()) if b > shift)


def _rss_mb(pid: int) -> float | None:
    try:
        import psutil

        return psutil.Process(pid).memory_info().rss / 2**20
    except Exception:  # noqa: BLE001 - gone, or psutil missing
        return None


METHOD_NAMES = {0: "ORDER0", 1: "ORDER1", 2: "SOLVE", 3: "FALLBACK_KEEP_PREVIOUS",
                4: "FALLBACK_REFERENCE", 5: "NEIGHBOUR", 6: "APPROXIMATE_IN_SINGULARITY",
                7: "CACHED_SOLVE"}


class LaunchError(Exception):
    """The cell cannot be started (missing executable, bad option); one-line reason."""


@dataclass(frozen=True)
class Options:
    scenario: int
    bags: int
    record: Path | None = None
    sim_time: bool = False
    seed: int | None = None
    lockstep: bool = False
    json_out: Path | None = None
    timeout_s: float | None = None
    require_databases: bool = True
    quiet: bool = False
    faults: str = ""
    respawn: bool = False


@dataclass(frozen=True)
class NodeSpec:
    role: str
    module: str


#: role -> module whose console script starts it, in start order.
NODE_NAMES = {"recorder": "aostp_recorder", "planner": "aostp_planner",
              "estimator": "aostp_estimator", "vision": "aostp_vision"}
"""ROS node names of the roles that listen to /cell/bag_event (the controller waits for them)."""

NODES = (
    NodeSpec("recorder", "baggage_cell_sim.recorder_node"),
    NodeSpec("planner", "aostp_planner.planner_node"),
    NodeSpec("estimator", "aostp_estimator.estimator_node"),
    NodeSpec("vision", "baggage_cell_sim.vision_node"),
    NodeSpec("checkin", "baggage_cell_sim.checkin_node"),
    NodeSpec("controller", "baggage_cell_sim.controller_node"),
)


def console_script(module: str) -> Path:
    """The venv executable of the console script whose entry point is ``module:...``."""
    bindir = Path(sys.executable).parent
    for ep in entry_points(group="console_scripts"):
        if ep.value.split(":", 1)[0].strip() == module:
            path = bindir / ep.name
            if path.exists():
                return path
    raise LaunchError(f"no console script for {module} in {bindir} (run make bootstrap)")


def _pdeathsig() -> None:  # pragma: no cover - runs in the child between fork and exec
    try:
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except OSError:
        pass


@dataclass
class Child:
    role: str
    proc: subprocess.Popen
    log: Path | None
    expected_exit: bool = False   # e.g. check-in may finish after announcing the flight
    killed: bool = False          # SIGKILLed by an injected fault (restarted)
    replaced: bool = False        # a restarted process took its place
    rss_first_mb: float | None = None
    rss_last_mb: float | None = None
    rss_max_mb: float | None = None
    rss_bags: int = 0             # bags finished while it was sampled
    rss_series_mb: list[float] = field(default_factory=list)   # one sample per finished bag


@dataclass
class BagLine:
    tag: str
    report: Any | None = None
    manual_reason: str = ""
    reports: int = 0              # CycleReports received (exactly one expected)
    manual_events: int = 0
    verdicts: list[str] = field(default_factory=list)   # planner per-tag status verdicts


@dataclass
class Monitor:
    """What the launcher saw on the cell's topics."""

    bsm_tags: list[str] = field(default_factory=list)
    bags: dict[str, BagLine] = field(default_factory=dict)
    order: list[str] = field(default_factory=list)
    status: Any | None = None
    planner_ready: bool = False
    bsms_planned: int = 0
    first_pickup_s: float | None = None
    last_end_s: float | None = None
    picked: int = 0
    latencies: dict[str, list[float]] = field(default_factory=dict)   # method -> ms
    no_correction: set[str] = field(default_factory=set)

    @property
    def finished(self) -> list[str]:
        return [t for t in self.order if self.bags[t].report is not None
                or self.bags[t].manual_reason]


def _stamp(t: Any) -> float:
    return float(t.sec) + 1e-9 * float(t.nanosec)


class CellLauncher:
    """Run one cell; :meth:`run` returns the exit code, :attr:`summary` the figures."""

    def __init__(self, options: Options) -> None:
        if options.scenario not in range(1, 8):
            raise LaunchError(f"--scenario must be 1..7, got {options.scenario}")
        if options.seed is not None and not 0 <= options.seed < 2**31:
            raise LaunchError(f"--seed must lie in [0, 2^31), got {options.seed}")
        if options.bags < 1:
            raise LaunchError(f"--bags must be >= 1, got {options.bags}")
        self.o = options
        self.roles: list[str] = []
        domain = os.environ.get("ROS_DOMAIN_ID", "").strip()
        self.domain = int(domain) if domain.isdigit() else random.randint(1, 200)
        self.env = child_env({"ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST",
                              "ROS_DOMAIN_ID": str(self.domain)})
        self.children: list[Child] = []
        self.monitor = Monitor()
        self.summary: dict[str, Any] = {}
        self.died: list[str] = []
        self.log_dir = Path(tempfile.mkdtemp(prefix="aostp_cell_logs_"))
        self.node_faults, self.kills = parse_faults(options.faults)
        self.faults_injected: Counter[str] = Counter()
        self.restarts: Counter[str] = Counter()
        self.respawn = set(RESPAWNABLE) if options.respawn else set()
        self.stopping = False
        self.sigkilled = False
        from baggage_cell_sim.cycle import load_cell_config

        self.cell = load_cell_config()
        self.timeout_s = options.timeout_s or 60.0 + 30.0 * options.bags

    # -- processes ------------------------------------------------------------------------------
    def _ros_args(self, role: str, shift: int = 0) -> list[str]:
        o = self.o
        params: dict[str, Any] = {"scenario": o.scenario}
        if role != "controller" and role != "recorder":
            params["use_sim_time"] = o.sim_time
        if role == "planner":
            params.update(pickup_dwell_s=float(self.cell.cycle.pickup_dwell_s),
                          t_1=float(self.cell.cycle.t_1_s),
                          require_databases=o.require_databases)
        if role == "estimator":
            params["t_1"] = float(self.cell.cycle.t_1_s)
        if role == "checkin":
            params["bags"] = o.bags
        if role == "controller":
            params.update(sim_time=o.sim_time, lockstep=o.lockstep, bags=o.bags,
                          wait_for_nodes=",".join(
                              NODE_NAMES[r] for r in self.roles if r in NODE_NAMES))
        if o.seed is not None and role in ("checkin", "controller", "vision", "estimator"):
            params["seed"] = int(o.seed)
        if self.node_faults.get(role):
            text = _schedule_text(self.node_faults[role], shift)
            if text:
                params["faults"] = text
        out = ["--ros-args"]
        for k, v in params.items():
            text = ("true" if v else "false") if isinstance(v, bool) else str(v)
            out += ["-p", f"{k}:={text}"]
        return out

    def _start(self, spec: NodeSpec, shift: int = 0) -> Child:
        exe = console_script(spec.module)
        cmd = [str(exe)]
        if spec.role == "recorder":
            cmd += ["-o", str(self.o.record)]
            if self.restarts[spec.role]:
                cmd[-1] = str(self.o.record / f"restart{self.restarts[spec.role]}")
        cmd += self._ros_args(spec.role, shift)
        n = self.restarts[spec.role]
        log = self.log_dir / (f"{spec.role}.log" if not n else f"{spec.role}.{n}.log")
        stderr = open(log, "w", encoding="utf-8")  # noqa: SIM115 - closed after the fork
        proc = subprocess.Popen(cmd, env=self.env, stdin=subprocess.DEVNULL, stdout=stderr,
                                stderr=subprocess.STDOUT, start_new_session=True,
                                preexec_fn=_pdeathsig)
        stderr.close()
        child = Child(spec.role, proc, log, expected_exit=spec.role == "checkin")
        self.children.append(child)
        return child

    def _stop_all(self) -> None:
        """SIGINT in reverse start order, then SIGTERM, then SIGKILL (no orphans)."""
        live = [c for c in reversed(self.children) if c.proc.poll() is None]
        for sig, grace in ((signal.SIGINT, 8.0), (signal.SIGTERM, 3.0), (signal.SIGKILL, 3.0)):
            for c in live:
                if c.proc.poll() is None:
                    try:
                        c.proc.send_signal(sig)
                    except ProcessLookupError:
                        pass
                    if c.role == "controller" and sig == signal.SIGINT:
                        # the controller stops /clock and the bags first
                        _wait(c.proc, 3.0)
            deadline = time.monotonic() + grace
            for c in live:
                _wait(c.proc, max(0.0, deadline - time.monotonic()))
            live = [c for c in live if c.proc.poll() is None]
            if not live:
                break

    def _tail(self, child: Child, lines: int = 5) -> str:
        if child.log is None or not child.log.exists():
            return ""
        text = child.log.read_text(encoding="utf-8", errors="replace").strip().splitlines()
        return " | ".join(text[-lines:])

    # -- monitoring -----------------------------------------------------------------------------
    def _make_node(self, context: Any) -> Any:
        from rclpy.node import Node

        from aostp_msgs.msg import BagEvent, BaggageSourceMessage, CycleReport, PlannerStatus
        from aostp_planner import topics
        from aostp_planner.planner_service import parse_status

        node = Node("aostp_cell_launcher", context=context)
        m = self.monitor

        def on_bsm(msg: Any) -> None:
            if msg.tag_number and msg.tag_number not in m.bsm_tags:
                m.bsm_tags.append(msg.tag_number)

        def bag(tag: str) -> BagLine:
            if tag not in m.bags:
                m.bags[tag] = BagLine(tag)
                m.order.append(tag)
            return m.bags[tag]

        def on_event(msg: Any) -> None:
            b = bag(msg.tag_number)
            if msg.event == BagEvent.AT_PICKUP and m.first_pickup_s is None:
                m.first_pickup_s = _stamp(msg.stamp)
            if msg.event == BagEvent.AT_PICKUP:
                for role, when in self.kills.get(len(m.order), []):
                    if when == "pickup":
                        self._kill(role, msg.tag_number, "AT_PICKUP")
            if msg.event == BagEvent.PICKED:
                m.picked += 1
                for role, when in self.kills.get(m.order.index(msg.tag_number) + 1, []):
                    if when == "picked":
                        self._kill(role, msg.tag_number, "PICKED")
            if msg.event == BagEvent.MANUAL_HANDLING:
                b.manual_events += 1
            if msg.event == BagEvent.MANUAL_HANDLING and b.report is None:
                b.manual_reason = msg.reason or "manual handling"
                m.last_end_s = _stamp(msg.stamp)
                if not self.o.quiet:
                    print(f"bag {len(m.finished):3d}/{self.o.bags} {msg.tag_number}: MANUAL "
                          f"HANDLING - {b.manual_reason}", flush=True)

        def on_report(msg: Any) -> None:
            b = bag(msg.tag_number)
            first = b.report is None and not b.manual_reason
            b.report = msg
            b.reports += 1
            m.last_end_s = _stamp(msg.header.stamp)
            self._sample_rss()
            if first and not self.o.quiet:
                print(self._live_line(msg, len(m.finished)), flush=True)

        def on_status(msg: Any) -> None:
            m.status = msg
            m.planner_ready = m.planner_ready or msg.mode != "starting"
            planned = re.search(r"bsms planned (\d+)", msg.message)
            if planned:
                m.bsms_planned = max(m.bsms_planned, int(planned.group(1)))
            parsed = parse_status(msg.message)
            if parsed is None:
                return
            tag, verdict, detail = parsed
            if tag in m.bags:
                m.bags[tag].verdicts.append(verdict)
            if verdict == "no correction":
                m.no_correction.add(tag)
            hit = _status_detail().search(detail)
            if hit:
                m.latencies.setdefault(hit[2], []).append(float(hit[3]))

        node.create_subscription(BaggageSourceMessage, topics.BSM, on_bsm, topics.bsm_qos())
        node.create_subscription(BagEvent, topics.BAG_EVENT, on_event, topics.bag_event_qos())
        node.create_subscription(CycleReport, topics.CYCLE_REPORT, on_report,
                                 topics.cycle_report_qos())
        node.create_subscription(PlannerStatus, topics.PLANNER_STATUS, on_status,
                                 topics.planner_status_qos())
        return node

    def _live_line(self, r: Any, n: int) -> str:
        flags = []
        if r.manual_handling:
            flags.append("MANUAL")
        if r.protective_stop:
            flags.append("STOP")
        if r.late_correction:
            flags.append("late")
        flags += list(r.anomalies)
        return (f"bag {n:3d}/{self.o.bags} {r.tag_number}: m {r.true_mass_kg:6.2f} kg, "
                f"knew {r.knowledge or '?'} ({r.known_mass_mean_kg:.2f}/"
                f"{r.known_mass_stddev_kg:.2f} kg), {METHOD_NAMES.get(r.method, r.method)}, "
                f"motion {r.motion_time_s:.3f} s, cycle {r.cycle_time_s:.3f} s, effort "
                f"{r.control_effort_total:.3g} V^2 s" + (f" [{'; '.join(flags)}]" if flags else ""))

    def _check_children(self, done: bool) -> None:
        for c in list(self.children):
            rc = c.proc.poll()
            if rc is None or c.replaced or (c.role in self.died and not c.killed
                                            and c.role not in self.respawn):
                continue
            if c.expected_exit and rc == 0:
                continue
            if not c.killed:
                if c.role not in self.died:
                    self.died.append(c.role)
                print(f"cell: node {c.role} exited with code {rc}: {self._tail(c)}",
                      file=sys.stderr, flush=True)
            if (c.killed or c.role in self.respawn) and not self.stopping and not done:
                self._restart(c)

    def _restart(self, child: Child) -> None:
        """Start a new process for a dead ``child`` (the rest of its fault schedule)."""
        child.replaced = True
        self.restarts[child.role] += 1
        spec = {s.role: s for s in NODES}[child.role]
        new = self._start(spec, shift=len(self.monitor.order))
        if not self.o.quiet:
            print(f"cell: restarted {child.role} (pid {new.proc.pid}, restart "
                  f"{self.restarts[child.role]})", flush=True)

    def _kill(self, role: str, tag: str, event: str) -> None:
        """Injected fault: SIGKILL the live process of ``role``."""
        for c in self.children:
            if c.role == role and not c.replaced and c.proc.poll() is None:
                c.killed = True
                self.sigkilled = True
                c.proc.kill()
                self.faults_injected[f"kill {role}"] += 1
                if not self.o.quiet:
                    print(f"cell: fault: SIGKILL {role} (pid {c.proc.pid}) at {event} of "
                          f"{tag}", flush=True)
                return

    def _sample_rss(self) -> None:
        for c in self.children:
            if c.replaced or c.proc.poll() is not None:
                continue
            rss = _rss_mb(c.proc.pid)
            if rss is None:
                continue
            if c.rss_first_mb is None:
                c.rss_first_mb = rss
            c.rss_last_mb = rss
            c.rss_max_mb = max(rss, c.rss_max_mb or 0.0)
            c.rss_bags += 1
            c.rss_series_mb.append(round(rss, 2))

    def _check_shutdown_codes(self) -> None:
        """After the stop: a node that crashed on the way out (not 0 / SIGINT / SIGTERM)."""
        for c in self.children:
            rc = c.proc.returncode
            if c.role in self.died or c.killed or rc in (0, -signal.SIGINT, -signal.SIGTERM,
                                                         130, 143):
                continue
            self.died.append(c.role)
            print(f"cell: node {c.role} ended with code {rc} on shutdown: {self._tail(c)}",
                  file=sys.stderr, flush=True)

    # -- the run --------------------------------------------------------------------------------
    def run(self) -> int:
        import rclpy
        from rclpy.context import Context
        from rclpy.executors import SingleThreadedExecutor

        o = self.o
        specs = {s.role: s for s in NODES}
        roles = ["planner", "estimator"]
        if o.record is not None:
            roles.insert(0, "recorder")
        if o.scenario in (6, 7):
            roles.append("vision")
        roles += ["checkin", "controller"]
        self.roles = roles
        for role in roles:  # fail early, before anything starts
            console_script(specs[role].module)
        for role, schedule in self.node_faults.items():
            if role not in roles:
                raise LaunchError(f"--faults: no {role} node runs in scenario {o.scenario}")
            for kind in schedule.values():
                self.faults_injected[f"{role} {kind}"] += 1
        if not o.quiet:
            print(f"cell: scenario {o.scenario}, {o.bags} bag(s), "
                  f"{'sim' if o.sim_time else 'real'} time{', lockstep' if o.lockstep else ''}, "
                  f"ROS_DOMAIN_ID={self.domain}" + (f", recording to {o.record}"
                                                    if o.record else ""), flush=True)
        context = Context()
        rclpy.init(context=context, domain_id=self.domain)
        executor = SingleThreadedExecutor(context=context)
        node = self._make_node(context)
        executor.add_node(node)
        started = time.monotonic()
        code = 1
        reason = ""
        previous = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
        signal.signal(signal.SIGTERM, _raise_interrupt)
        signal.signal(signal.SIGINT, _raise_interrupt)
        try:
            for role in roles:
                child = self._start(specs[role])
                if role == "recorder":
                    self._spin(executor, 1.5, lambda: False)
                if role == "checkin" and o.scenario in EARLY_KNOWLEDGE:
                    # Scenarios 1 and 3 know the flight early (Table 2.1): the planner gets
                    # the BSMs planned before the first bag reaches the pickup.
                    self._spin(executor, 30.0 + 5.0 * o.bags,
                               lambda: self.monitor.bsms_planned >= o.bags)
                if role == "planner":
                    ok = self._spin(executor, 90.0, lambda c=child: self.monitor.planner_ready
                                    or c.proc.poll() is not None)
                    if child.proc.poll() is not None or not ok:
                        self._check_children(False)
                        reason = ("planner did not start: " + self._tail(child, 3))
                        raise _Abort
            deadline = started + self.timeout_s
            while True:
                executor.spin_once(timeout_sec=0.1)
                self._check_children(False)
                if any(r not in self.respawn for r in self.died):
                    reason = f"node(s) died: {', '.join(self.died)}"
                    break
                if len(self.monitor.finished) >= o.bags:
                    code = 0
                    break
                if time.monotonic() > deadline:
                    reason = f"timed out after {self.timeout_s:g} s"
                    break
            # late reports (transient local) and the planner's last status
            self._spin(executor, 1.0, lambda: False)
        except _Abort:
            pass
        except KeyboardInterrupt:
            reason = "interrupted"
            code = 130
        finally:
            signal.signal(signal.SIGINT, signal.SIG_IGN)
            self.stopping = True
            self._sample_rss()
            self._stop_all()
            for s, h in previous.items():
                signal.signal(s, h)
            self._check_shutdown_codes()
            if self.sigkilled or any(c.proc.returncode == -signal.SIGKILL
                                     for c in self.children):
                _shm_clean()
            executor.shutdown(timeout_sec=1.0)
            node.destroy_node()
            context.try_shutdown()
        lost = self._lost()
        if code == 0 and (lost or self.died):
            code = 1
            reason = reason or (f"lost bag(s): {', '.join(lost)}" if lost else
                                f"node(s) died: {', '.join(self.died)}")
        # a node that died during the shutdown after a complete run still fails the run
        self.summary = self._summary(code, reason, lost, time.monotonic() - started)
        self._keep_logs()
        self._write_summary()
        if not o.quiet:
            self._print_summary()
        return code

    def _spin(self, executor: Any, seconds: float, until) -> bool:
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            if until():
                return True
            executor.spin_once(timeout_sec=0.05)
        return until()

    def _lost(self) -> list[str]:
        m = self.monitor
        done = set(m.finished)
        announced = m.bsm_tags[: self.o.bags] if m.bsm_tags else []
        lost = [t for t in announced if t not in done]
        lost += [t for t in m.order if t not in done and t not in lost]
        return lost

    # -- summary --------------------------------------------------------------------------------
    def _summary(self, code: int, reason: str, lost: list[str], wall_s: float) -> dict[str, Any]:
        m = self.monitor
        reports = [m.bags[t].report for t in m.order if m.bags[t].report is not None]
        manual = [t for t in m.order if m.bags[t].manual_reason or (
            m.bags[t].report is not None and m.bags[t].report.manual_handling)]
        moved = [r for r in reports if not r.manual_handling]

        def mean(values: list[float]) -> float | None:
            vals = [v for v in values if math.isfinite(v)]
            return sum(vals) / len(vals) if vals else None

        span = None
        if m.first_pickup_s is not None and m.last_end_s is not None:
            span = m.last_end_s - m.first_pickup_s
        finished = len(m.finished)
        st = m.status
        anomalies = [f"{r.tag_number}: {a}" for r in reports for a in r.anomalies]
        return {
            "scenario": self.o.scenario, "bags_requested": self.o.bags,
            "bags_finished": finished, "sim_time": self.o.sim_time, "lockstep": self.o.lockstep,
            "seed": self.o.seed, "ros_domain_id": self.domain,
            "exit_code": code, "failure": reason, "lost_bags": lost,
            "nodes_died": list(self.died), "wall_time_s": wall_s,
            "cell_time_s": span,
            "bags_per_hour": (3600.0 * finished / span) if span and span > 0 else None,
            "mean_cycle_time_s": mean([r.cycle_time_s for r in moved]),
            "mean_motion_time_s": mean([r.motion_time_s for r in moved]),
            "mean_control_effort_V2s": mean([r.control_effort_total for r in moved]),
            "planner_methods": dict(Counter(METHOD_NAMES.get(r.method, str(r.method))
                                            for r in moved)),
            "knowledge": dict(Counter(r.knowledge for r in moved)),
            "planner": None if st is None else {
                "mode": st.mode, "database_loaded": st.database_loaded,
                "lookups": st.lookups, "solves": st.solves, "fallbacks": st.fallbacks,
                "latency_p50_s": st.latency_p50_s, "latency_p99_s": st.latency_p99_s},
            "late_corrections": sum(bool(r.late_correction) for r in reports),
            "protective_stops": sum(bool(r.protective_stop) for r in reports),
            "manual_handling": len(manual),
            "anomalies": anomalies,
            "faults": {"spec": self.o.faults, "injected": dict(self.faults_injected),
                       "total": sum(self.faults_injected.values())},
            "restarts": dict(self.restarts),
            "no_correction": len(m.no_correction),
            "stage1_applied": sum(r.knowledge in ("estimate at t_1", "vision correction at t_1")
                                  for r in moved),
            "duplicate_records": [t for t in m.order
                                  if m.bags[t].reports + (m.bags[t].manual_events
                                                          if m.bags[t].reports == 0 else 0)
                                  > 1],
            "rss_mb": [{"role": c.role, "pid": c.proc.pid, "first": c.rss_first_mb,
                        "last": c.rss_last_mb, "max": c.rss_max_mb, "samples": c.rss_bags,
                        "series": c.rss_series_mb,
                        "killed": c.killed}
                       for c in self.children if c.rss_first_mb is not None],
            "planner_latency_by_method_ms": {
                k: {"n": len(v), "p50": _percentile(v, 50), "p99": _percentile(v, 99),
                    "max": max(v), "samples": list(v)} for k, v in sorted(m.latencies.items())},
            "bags": [_report_dict(m.bags[t]) for t in m.order],
            "record": str(self.o.record) if self.o.record else None,
        }

    def _keep_logs(self) -> None:
        """Node logs: into DIR/logs when recording, else left in the temporary folder."""
        if self.o.record is not None and self.o.record.is_dir():
            target = self.o.record / "logs"
            shutil.copytree(self.log_dir, target, dirs_exist_ok=True)
            shutil.rmtree(self.log_dir, ignore_errors=True)
            self.log_dir = target
        self.summary["logs"] = str(self.log_dir)

    def _write_summary(self) -> None:
        """To --json and, when recording, to DIR/summary.json."""
        paths = [self.o.json_out] if self.o.json_out else []
        if self.o.record is not None and self.o.record.is_dir():
            paths.append(self.o.record / "summary.json")
        text = json.dumps(_clean(self.summary), indent=2) + "\n"
        for path in paths:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text, encoding="utf-8")

    def _print_summary(self) -> None:
        s = self.summary

        def fmt(v: Any, unit: str = "", digits: int = 3) -> str:
            return "-" if v is None else f"{v:.{digits}f}{unit}"

        p = s["planner"] or {}
        rows = [
            ("scenario", str(s["scenario"])),
            ("bags finished", f"{s['bags_finished']}/{s['bags_requested']}"),
            ("bags/h", fmt(s["bags_per_hour"], "", 0)),
            ("mean cycle time", fmt(s["mean_cycle_time_s"], " s")),
            ("mean motion time", fmt(s["mean_motion_time_s"], " s")),
            ("mean control effort", fmt(s["mean_control_effort_V2s"], " V^2 s")),
            ("planner methods", ", ".join(f"{k} {v}" for k, v in s["planner_methods"].items())
             or "-"),
            ("planner latency p50/p99",
             f"{fmt(p.get('latency_p50_s') and 1e3 * p['latency_p50_s'], ' ms', 2)} / "
             f"{fmt(p.get('latency_p99_s') and 1e3 * p['latency_p99_s'], ' ms', 2)}"),
            ("planner lookups/solves/fallbacks",
             f"{p.get('lookups', '-')}/{p.get('solves', '-')}/{p.get('fallbacks', '-')}"),
            ("late corrections", str(s["late_corrections"])),
            ("no correction (principle 2)", str(s["no_correction"])),
            ("stage-1 corrections applied", str(s["stage1_applied"])),
            ("faults injected", str(s["faults"]["total"])),
            ("restarts", ", ".join(f"{k} {v}" for k, v in s["restarts"].items()) or "0"),
            ("protective stops", str(s["protective_stops"])),
            ("manual handling", str(s["manual_handling"])),
            ("anomalies", str(len(s["anomalies"]))),
            ("lost bags", ", ".join(s["lost_bags"]) or "0"),
            ("nodes died", ", ".join(s["nodes_died"]) or "0"),
            ("wall time", fmt(s["wall_time_s"], " s", 1)),
        ]
        width = max(len(k) for k, _ in rows)
        print("-" * (width + 40))
        for k, v in rows:
            print(f"{k:<{width}}  {v}")
        print("-" * (width + 40))
        verdict = "OK" if s["exit_code"] == 0 else f"FAILED ({s['failure']})"
        print(f"cell: {verdict}", flush=True)


class _Abort(Exception):
    pass


def _status_detail():
    global _STATUS_DETAIL
    if _STATUS_DETAIL is None:
        import re

        _STATUS_DETAIL = re.compile(r"stage (\d) ([A-Z_0-9]+) \(.*, ([0-9.]+) ms\)")
    return _STATUS_DETAIL


def _percentile(values: list[float], q: float) -> float | None:
    if not values:
        return None
    import numpy as np

    return float(np.percentile(values, q))


def _shm_clean() -> None:
    """Remove the shared-memory segments SIGKILLed Fast DDS participants left behind."""
    exe = Path(sys.executable).parent / "fastdds"
    if exe.exists():
        subprocess.run([str(exe), "shm", "clean"], stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL, timeout=30, check=False)


def _raise_interrupt(signum: int, frame: Any) -> None:
    raise KeyboardInterrupt


def _wait(proc: subprocess.Popen, timeout: float) -> None:
    try:
        proc.wait(timeout=max(0.0, timeout))
    except subprocess.TimeoutExpired:
        pass


def _report_dict(b: BagLine) -> dict[str, Any]:
    r = b.report
    if r is None:
        return {"tag": b.tag, "manual_handling": bool(b.manual_reason),
                "manual_reason": b.manual_reason, "report": False}
    return {
        "tag": b.tag, "report": True, "true_mass_kg": r.true_mass_kg,
        "known_mass_mean_kg": r.known_mass_mean_kg,
        "known_mass_stddev_kg": r.known_mass_stddev_kg, "knowledge": r.knowledge,
        "method": METHOD_NAMES.get(r.method, r.method), "motion_time_s": r.motion_time_s,
        "cycle_time_s": r.cycle_time_s, "control_effort": list(r.control_effort),
        "control_effort_total": r.control_effort_total,
        "final_position_error_rad": list(r.final_position_error_rad),
        "peak_torque_ratio": r.peak_torque_ratio, "late_correction": r.late_correction,
        "protective_stop": r.protective_stop, "manual_handling": r.manual_handling,
        "anomalies": list(r.anomalies),
    }


def _clean(v: Any) -> Any:
    """JSON-safe copy: NaN/inf -> None."""
    if isinstance(v, float):
        return v if math.isfinite(v) else None
    if isinstance(v, dict):
        return {str(k): _clean(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_clean(x) for x in v]
    return v
