"""The cell launcher: every node as its own OS process, one monitor, a summary, clean shutdown.

Start order: recorder (``--record``), planner (waits until it publishes /planner/status or
announces READY on /cell/node_ready, i.e. theta_0R is ready and its subscriptions exist),
estimator, vision (scenarios 6, 7 and 8), check-in, controller last (it owns /clock in sim-time
mode and starts the bags). In scenarios with ``wait_for_all_bsms`` the launcher waits after
starting check-in until the planner has read (``PlannerStatus.bsms_planned``) every BSM
published at the start: the flight's size, in the mixed flight (8) its EARLY and NEVER bags
(:func:`awaited_bsms`; a LATE bag's BSM comes at its pick-up, so there the controller also
waits for the check-in node to hear the bag events). Each node runs from its console script in
the venv's bin folder, found through the ``console_scripts`` entry point that names its module.
Children run in their own session (a Ctrl-C on the terminal reaches only the launcher, which
then stops them in reverse order: SIGINT, then SIGTERM, then SIGKILL after timeouts) and get
SIGTERM from the kernel if the launcher itself dies (PR_SET_PDEATHSIG), so no orphans are left.

DDS scope: ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST and the caller's ROS_DOMAIN_ID, or a random
one (1..200) when none is set. Which nodes run with which parameters and remappings is the node
table :func:`aostp_common.cell_nodes.cell_node_specs` (the launch file
``baggage_cell_sim/launch/cell.launch.py`` starts the same). ``Options.namespace``
(``--namespace``): every node, the launcher's own monitoring node and the recorder run in that
namespace with the clock remapping (``-r __ns:=/NS -r /clock:=clock``), so several cells share
one domain; the summary names it (``namespace``), and the tools that read a recording take it
from there (:func:`aostp_tools.recording.reader.recording_namespace`).

Clock (docs/lockstep.md): in sim time the run is *lockstep* by default (``Options.lockstep``;
controller and planner parameter ``lockstep``): sim time never passes a moment at which a node
must act until it has acted, so the outcome is a function of the inputs and the seed, not of
the machine's load. ``lockstep=False`` (``--no-lockstep``) restores the free-running sim clock
for experiments; real time is never lockstep. ``enforce_wall_deadlines`` (controller
parameter) gives a decision that missed its real-time deadline its real consequence (stage 0:
manual handling, stage 1: keep stage 0).

The monitor reads typed fields only, never prose (``reason``, ``PlannerStatus.message``): the
per-tag ``PlannerVerdict`` on /planner/verdict (verdict, cause, method, wall latency and
budget, ``deadline_missed``), ``PlannerStatus.bsms_planned``, ``NodeReady`` and the
``CycleReport`` with ``manual_cause`` and ``stage1_outcome``; method names come from
:func:`aostp_common.verdicts.method_name` (one table for the cell).

A bag is *finished* by its CycleReport, or by a MANUAL_HANDLING event (a bag that never moves).
A bag is *lost* if check-in announced it (BSM) and it is not finished when the run ends. A bag
is *late (system)* if its CycleReport says ``manual_cause`` in ``LATE_MANUAL_CAUSES`` (no
stage-0 reference in time) or ``stage1_outcome`` in ``LATE_STAGE1_OUTCOMES`` (no stage-1
decision by t_1), or it has a MANUAL_HANDLING event but no report (cause unknown): the system
was late, not the inputs. The run fails (exit 1) on a lost bag, a node that died, the timeout,
or a late bag; late bags of a run that injected a kill fault or in which a node died are
reported but do not fail it on their own (:func:`judge_run`). Outcomes the inputs call for (a
BSM above the payload limit, a protective stop, a planner NO_CORRECTION for a bad estimate, a
deadline consequence under ``enforce_wall_deadlines``) are not failures.

Faults and respawn (tests, scripts/soak.py): ``faults`` is ``"ROLE:BAG:KIND,..."``. For the
roles checkin, estimator and vision the items become that node's ``faults`` parameter (see the
nodes; BAG is the cell's bag number: the n-th BSM, the n-th AT_PICKUP); ``kill:BAG:ROLE``
SIGKILLs ROLE (planner, estimator, vision) when bag BAG is PICKED (in motion),
``kill:BAG:ROLE@pickup`` at its AT_PICKUP, and the launcher restarts it (the restarted node
gets the rest of its fault schedule, renumbered). Every kill also becomes an item
``BAG:NODE_NAME@EVENT`` of the controller's ``fault_barriers`` parameter, at which the
controller holds sim time until the killed node's new instance is READY. With ``respawn`` any
planner/estimator/vision/recorder process that dies unexpectedly is restarted as well, but
still counted in ``nodes_died`` (the run fails).

The summary counts the faults injected, the restarts, the late bags (``late_bags``), the
planner's decisions that would have missed their real-time deadline (``deadline_misses``, per
method and stage, with their enforced consequences), the stage-1 NO_CORRECTION verdicts
(fallback at t_1: principle 2), the stage-1 corrections applied, per-tag CycleReports (exactly
one expected), the RSS of every node process (psutil; first sample after the first finished
bag, last, max) and the planner's wall latency per method
(``planner_wall_latency_by_method_ms``; ``planner_latency_by_method_ms`` is the same figure
under its old name). Throughput (``bags_per_hour``) counts the bags the robot moved, over the
cell time span from the first AT_PICKUP to the last finished bag. ``information_cases``
groups the bags by the typed CycleReport fields stage-0 mass information x the final target
information (bags, methods, mean motion time and effort, stage-0 latency p50/max, stage-1
outcomes); the printed summary shows that table in a per-bag scenario (8).
"""

from __future__ import annotations

import ctypes
import json
import math
import os
import random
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

from aostp_common import topics
from aostp_common.cell_nodes import (
    CHECKIN_DEFAULT_SEED,
    NODES,
    SPECS,
    CellNode,
    CellRun,
    NodeSpec,
    cell_node_specs,
    cell_roles,
)
from aostp_common.cell_nodes import controller_waits_for as controller_waits_for  # re-export
from aostp_common.node_params import TEARDOWN_HUNG_SIGNAL
from aostp_common.scenarios import SCENARIO_TEXT, SCENARIOS
from aostp_common.verdicts import (
    Stage1Outcome,
    method_name,
)
from aostp_tools.cell_monitor import (
    AT_PICKUP,
    PICKED,
    Monitor,
    _clean,
    _report_dict,
    bags_per_hour,
    cycle_budget,
    deadline_summary,
    information_cases,
    judge_run,
    late_bags,
    latency_table,
    live_line,
    summary_lines,
)
from aostp_tools.errors import LaunchError
from aostp_tools.faults import (
    NODE_NAMES,
    RESPAWNABLE,
    _schedule_text,
    fault_barriers,
    parse_faults,
)
from aostp_tools.processes import child_env


def _rss_mb(pid: int) -> float | None:
    try:
        import psutil

        return psutil.Process(pid).memory_info().rss / 2**20
    except Exception:  # noqa: BLE001 - gone, or psutil missing
        return None




@dataclass(frozen=True)
class Options:
    """One cell run. ``lockstep``: lockstep sim time (docs/lockstep.md); None (the default)
    means on whenever ``sim_time``; always False in real time (set so by ``__post_init__``).
    ``enforce_wall_deadlines``: a decision that missed its real-time deadline takes its real
    consequence (stage 0 -> manual handling, stage 1 -> keep stage 0)."""

    scenario: int
    bags: int
    record: Path | None = None
    sim_time: bool = False
    seed: int | None = None
    lockstep: bool | None = None
    json_out: Path | None = None
    timeout_s: float | None = None
    require_databases: bool = True
    quiet: bool = False
    faults: str = ""
    respawn: bool = False
    # the controller's cell.yaml (e.g. other gains); None: the packaged one
    cell_config: Path | None = None
    # the planner's stage1_start ("measured" / "reference"); None: config/measured_state.yaml
    stage1_start: str | None = None
    enforce_wall_deadlines: bool = False
    # scenario 8: the mixed flight's shares 'EARLY,LATE,NEVER/NONE,BEFORE_T0,MID_MOTION'
    # (check-in and vision parameter mixed_shares; "": checkin.yaml's mixed_flight)
    mixed_shares: str = ""
    # the planner reads a BSM weight as uniform within the scale's resolution (planner
    # parameters bsm_weight_*; None: the planner's config/planner.yaml)
    bsm_weight_uniform: bool = False
    bsm_weight_resolution_kg: float | None = None
    bsm_weight_tolerance_kg: float | None = None
    # the planner's time_mode ("energy_weighted" / "pure_time"); None: its default
    time_mode: str | None = None
    # ROS namespace of every node of the cell, the launcher's own and the recorder ("/": none)
    namespace: str = "/"

    def __post_init__(self) -> None:
        lockstep = self.sim_time and (self.lockstep is None or bool(self.lockstep))
        object.__setattr__(self, "lockstep", lockstep)


def awaited_bsms(scenario: int, bags: int, seed: int | None, mixed_shares: str = "") -> int:
    """How many BSMs the planner must have read before the first bag (scenarios with
    ``wait_for_all_bsms``): those check-in publishes at the start - every bag's, except in a
    per-bag scenario (8, the mixed flight) where a LATE bag's BSM comes at its pick-up
    (:func:`baggage_cell_sim.mixed_flight.bsms_at_start`, the check-in node's draw, with
    ``mixed_shares`` or, if empty, checkin.yaml's shares)."""
    if not SCENARIOS[scenario].per_bag:
        return bags
    from baggage_cell_sim.flights import default_checkin_config
    from baggage_cell_sim.mixed_flight import bsms_at_start, parse_shares

    shares = parse_shares(mixed_shares) if mixed_shares else \
        default_checkin_config().mixed_flight
    return bsms_at_start(CHECKIN_DEFAULT_SEED if seed is None else seed, bags, shares)


def console_script(module: str) -> Path:
    """The venv executable of the console script whose entry point is ``module:...``."""
    bindir = Path(sys.executable).parent
    for ep in entry_points(group="console_scripts"):
        if ep.value.split(":", 1)[0].strip() == module:
            path = bindir / ep.name
            if path.exists():
                return path
    raise LaunchError(f"no console script for {module} in {bindir} (run make bootstrap)")


def die_with_parent() -> None:  # pragma: no cover - runs in the child between fork and exec
    """preexec_fn of a child process: SIGTERM when its parent dies (PR_SET_PDEATHSIG)."""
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


class CellLauncher:
    """Run one cell; :meth:`run` returns the exit code, :attr:`summary` the figures."""

    def __init__(self, options: Options) -> None:
        if options.scenario not in tuple(SCENARIOS):
            raise LaunchError(f"--scenario must be {SCENARIO_TEXT}, got {options.scenario}")
        if options.seed is not None and not 0 <= options.seed < 2**31:
            raise LaunchError(f"--seed must lie in [0, 2^31), got {options.seed}")
        if options.bags < 1:
            raise LaunchError(f"--bags must be >= 1, got {options.bags}")
        if options.mixed_shares:
            from baggage_cell_sim.mixed_flight import parse_shares

            if not SCENARIOS[options.scenario].per_bag:
                raise LaunchError(f"--mixed-shares: scenario {options.scenario} is no mixed "
                                  "flight (8)")
            try:
                parse_shares(options.mixed_shares)
            except ValueError as exc:
                raise LaunchError(f"--mixed-shares: {exc}") from exc
        try:
            self.namespace = topics.namespace(options.namespace)
        except ValueError as exc:
            raise LaunchError(f"--namespace: {exc}") from exc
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
        self.teardown_hangs: list[str] = []   # roles ended by their shutdown watchdog
        self.log_dir = Path(tempfile.mkdtemp(prefix="aostp_cell_logs_"))
        self.node_faults, self.kills = parse_faults(options.faults)
        self.kills_fired: set[tuple[int, str, str]] = set()   # (bag, role, event)
        self.faults_injected: Counter[str] = Counter()
        self.restarts: Counter[str] = Counter()
        self.respawn = set(RESPAWNABLE) if options.respawn else set()
        self.stopping = False
        self.sigkilled = False
        from aostp_common.config_schema import ConfigError
        from baggage_cell_sim.cycle import load_cell_config

        try:
            self.cell = load_cell_config(options.cell_config)
        except ConfigError as exc:
            raise LaunchError(f"--cell-config: {exc}") from exc
        self.timeout_s = options.timeout_s or 60.0 + 30.0 * options.bags

    # -- processes ------------------------------------------------------------------------------
    def _cell_run(self, shift: int = 0) -> CellRun:
        """The run as the node table (:mod:`aostp_common.cell_nodes`) takes it; ``shift``: bags
        already taken, for a restarted node's rest of its fault schedule."""
        o = self.o
        faults = {role: _schedule_text(schedule, shift)
                  for role, schedule in self.node_faults.items()}
        return CellRun(
            scenario=o.scenario, bags=o.bags,
            pickup_dwell_s=float(self.cell.cycle.pickup_dwell_s),
            t_1_s=float(self.cell.cycle.t_1_s), sim_time=o.sim_time, lockstep=bool(o.lockstep),
            seed=o.seed, namespace=self.namespace,
            record=str(o.record) if o.record is not None else None,
            require_databases=o.require_databases,
            enforce_wall_deadlines=o.enforce_wall_deadlines, stage1_start=o.stage1_start,
            cell_config=(str(Path(o.cell_config).resolve()) if o.cell_config is not None
                         else None),
            mixed_shares=o.mixed_shares, bsm_weight_uniform=o.bsm_weight_uniform,
            bsm_weight_resolution_kg=o.bsm_weight_resolution_kg,
            bsm_weight_tolerance_kg=o.bsm_weight_tolerance_kg, time_mode=o.time_mode,
            faults={r: t for r, t in faults.items() if t},
            fault_barriers=fault_barriers(self.kills))

    def _cell_node(self, role: str, shift: int = 0) -> CellNode:
        """``role``'s entry of the node table; LaunchError if ``role`` does not run."""
        for node in cell_node_specs(self._cell_run(shift)):
            if node.spec.role == role:
                return node
        raise LaunchError(f"no {role} node runs in scenario {self.o.scenario}")

    def _ros_args(self, role: str, shift: int = 0) -> list[str]:
        """``role``'s ``--ros-args`` (namespace, remappings, parameters)."""
        return self._cell_node(role, shift).ros_args()

    def _start(self, spec: NodeSpec, shift: int = 0) -> Child:
        exe = console_script(spec.module)
        node = self._cell_node(spec.role, shift)
        cmd = [str(exe), *node.arguments]
        if spec.role == "recorder" and self.restarts[spec.role]:
            cmd[-1] = str(self.o.record / f"restart{self.restarts[spec.role]}")
        cmd += node.ros_args()
        n = self.restarts[spec.role]
        log = self.log_dir / (f"{spec.role}.log" if not n else f"{spec.role}.{n}.log")
        stderr = open(log, "w", encoding="utf-8")  # noqa: SIM115 - closed after the fork
        proc = subprocess.Popen(cmd, env=self.env, stdin=subprocess.DEVNULL, stdout=stderr,
                                stderr=subprocess.STDOUT, start_new_session=True,
                                preexec_fn=die_with_parent)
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

        from aostp_msgs.msg import (
            BagEvent,
            BaggageSourceMessage,
            CycleReport,
            NodeReady,
            PlannerStatus,
            PlannerVerdict,
        )

        # in the cell's namespace, with the cell's clock remapping (as every node of the cell)
        remaps = [a for src, dst in self._cell_node("planner").remappings
                  for a in ("-r", f"{src}:={dst}")]
        node = Node("aostp_cell_launcher", context=context, namespace=self.namespace,
                    cli_args=["--ros-args", *remaps] if remaps else None)
        m = self.monitor

        def on_event(msg: Any) -> None:
            finished = m.take_event(msg)
            self._fire_kills(msg)
            if finished and not self.o.quiet:
                print(f"bag {len(m.finished):3d}/{self.o.bags} {msg.tag_number}: MANUAL "
                      f"HANDLING - {m.bags[msg.tag_number].manual_reason}", flush=True)

        def on_report(msg: Any) -> None:
            first = m.take_report(msg)
            self._sample_rss()
            if first and not self.o.quiet:
                print(live_line(msg, len(m.finished), self.o.bags), flush=True)

        def on_ready(msg: Any) -> None:
            m.take_ready(msg, NODE_NAMES["planner"])

        node.create_subscription(BaggageSourceMessage, topics.BSM, m.take_bsm, topics.bsm_qos())
        node.create_subscription(BagEvent, topics.BAG_EVENT, on_event, topics.bag_event_qos())
        node.create_subscription(CycleReport, topics.CYCLE_REPORT, on_report,
                                 topics.cycle_report_qos())
        node.create_subscription(PlannerStatus, topics.PLANNER_STATUS, m.take_status,
                                 topics.planner_status_qos())
        node.create_subscription(PlannerVerdict, topics.PLANNER_VERDICT, m.take_verdict,
                                 topics.planner_verdict_qos())
        node.create_subscription(NodeReady, topics.NODE_READY, on_ready,
                                 topics.node_ready_reader_qos())
        return node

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

    def _fire_kills(self, msg: Any) -> None:
        """The kill faults due at this BagEvent (AT_PICKUP / PICKED of bag number N, counted
        by the monitor), each once: the controller re-sends a waiting bag's AT_PICKUP, also to
        the killed node's new instance once it is READY - that must not kill it again."""
        event = {AT_PICKUP: "pickup", PICKED: "picked"}.get(int(msg.event))
        if event is None or msg.tag_number not in self.monitor.order:
            return
        number = self.monitor.order.index(msg.tag_number) + 1
        for role, when in self.kills.get(number, []):
            if when == event and (number, role, when) not in self.kills_fired:
                self.kills_fired.add((number, role, when))
                self._kill(role, msg.tag_number, "AT_PICKUP" if when == "pickup" else "PICKED")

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
        """After the stop: a node that crashed on the way out (not 0 / SIGINT / SIGTERM).

        A node ended by its shutdown watchdog (-TEARDOWN_HUNG_SIGNAL, aostp_common
        node_params) had finished its work and said STOPPING; only the middleware's teardown
        hung. It is counted in ``teardown_hangs`` and does not fail the run - except the
        recorder, whose bag may then be incomplete."""
        for c in self.children:
            rc = c.proc.returncode
            if c.role in self.died or c.killed or rc in (0, -signal.SIGINT, -signal.SIGTERM,
                                                         130, 143):
                continue
            if rc == -TEARDOWN_HUNG_SIGNAL and c.role != "recorder":
                self.teardown_hangs.append(c.role)
                print(f"cell: warning: node {c.role}: its middleware teardown hung at "
                      f"shutdown (stacks in its log): {self._tail(c)}",
                      file=sys.stderr, flush=True)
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
        specs = SPECS
        roles = cell_roles(o.scenario, o.record is not None)
        spec = SCENARIOS[o.scenario]
        self.roles = roles
        for role in roles:  # fail early, before anything starts
            console_script(specs[role].module)
        for role, schedule in self.node_faults.items():
            if role not in roles:
                raise LaunchError(f"--faults: no {role} node runs in scenario {o.scenario}")
            for kind in schedule.values():
                self.faults_injected[f"{role} {kind}"] += 1
        if not o.quiet:
            clock = ("real time" if not o.sim_time else
                     "sim time, lockstep" if o.lockstep else "sim time, free-running")
            print(f"cell: scenario {o.scenario}, {o.bags} bag(s), {clock}"
                  + (", wall deadlines enforced" if o.enforce_wall_deadlines else "")
                  + f", ROS_DOMAIN_ID={self.domain}"
                  + (f", namespace {self.namespace}" if self.namespace != "/" else "")
                  + (f", recording to {o.record}"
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
                if role == "checkin" and spec.wait_for_all_bsms:
                    # the planner gets the BSMs planned (read) before the first bag
                    # reaches the pickup, so what it knows at a pick-up does not depend on
                    # how fast the nodes started (docs/lockstep.md); a solve takes a few
                    # seconds on a busy machine
                    awaited = awaited_bsms(o.scenario, o.bags, o.seed, o.mixed_shares)
                    if not self._spin(executor, 60.0 + 30.0 * o.bags,
                                      lambda n=awaited: self.monitor.bsms_planned >= n):
                        print(f"cell: warning: the planner planned {self.monitor.bsms_planned} "
                              f"of {awaited} BSMs before the first bag", file=sys.stderr,
                              flush=True)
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
        code = self.finish(code, reason, time.monotonic() - started)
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

    def finish(self, code: int, reason: str, wall_s: float) -> int:
        """Judge the run from what the monitor saw and fill :attr:`summary`; the exit code.

        A lost bag or a node that died fails a complete run (a node that died during the
        shutdown too); then late bags (:func:`judge_run`) unless a fault explains them.
        """
        lost = self._lost()
        if code == 0 and (lost or self.died):
            code = 1
            reason = reason or (f"lost bag(s): {', '.join(lost)}" if lost else
                                f"node(s) died: {', '.join(self.died)}")
        code, reason = judge_run(code, reason, late_bags(self.monitor), self._late_excuse())
        self.summary = self._summary(code, reason, lost, wall_s)
        return code

    def _late_excuse(self) -> str:
        """What explains late bags: an injected kill fault, a node that died; "" if nothing."""
        kills = sum(n for k, n in self.faults_injected.items() if k.startswith("kill "))
        if kills:
            return f"{kills} kill fault(s) injected"
        if self.died:
            return f"node(s) died: {', '.join(self.died)}"
        return ""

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
        late = late_bags(m)
        wall_latency = latency_table(m.latencies)
        bag_dicts = [_report_dict(m.bags[t], m.verdicts.get(t, [])) for t in m.order]
        return {
            "scenario": self.o.scenario, "bags_requested": self.o.bags,
            "bags_finished": finished, "sim_time": self.o.sim_time, "lockstep": self.o.lockstep,
            "enforce_wall_deadlines": self.o.enforce_wall_deadlines,
            "seed": self.o.seed, "ros_domain_id": self.domain, "namespace": self.namespace,
            "exit_code": code, "failure": reason, "lost_bags": lost,
            "nodes_died": list(self.died), "teardown_hangs": list(self.teardown_hangs),
            "wall_time_s": wall_s,
            "cell_time_s": span,
            "bags_moved": len(moved),
            "bags_per_hour": bags_per_hour(len(moved), span),
            "late_bags": late,
            "late_excused_by": (self._late_excuse() or None) if late else None,
            "deadline_misses": deadline_summary(m, self.o.enforce_wall_deadlines),
            "mean_cycle_time_s": mean([r.cycle_time_s for r in moved]),
            "mean_motion_time_s": mean([r.motion_time_s for r in moved]),
            "mean_cycle_budget_s": cycle_budget(moved, span),
            "mean_control_effort_V2s": mean([r.control_effort_total for r in moved]),
            "planner_methods": dict(Counter(method_name(r.method) for r in moved)),
            "knowledge": dict(Counter(r.knowledge for r in moved)),
            "planner": None if st is None else {
                "mode": st.mode, "database_loaded": st.database_loaded,
                "lookups": st.lookups, "solves": st.solves, "fallbacks": st.fallbacks,
                "latency_p50_s": st.latency_p50_s, "latency_p99_s": st.latency_p99_s,
                "bsms_planned": m.bsms_planned},
            "late_corrections": sum(bool(r.late_correction) for r in reports),
            "protective_stops": sum(bool(r.protective_stop) for r in reports),
            "manual_handling": len(manual),
            "anomalies": anomalies,
            "faults": {"spec": self.o.faults, "injected": dict(self.faults_injected),
                       "total": sum(self.faults_injected.values())},
            "restarts": dict(self.restarts),
            "no_correction": len(m.no_correction),
            "nothing_new_at_t1": len(m.nothing_new),
            "stage1_applied": sum(r.stage1_outcome == Stage1Outcome.APPLIED for r in moved),
            "duplicate_records": [t for t in m.order
                                  if m.bags[t].reports + (m.bags[t].manual_events
                                                          if m.bags[t].reports == 0 else 0)
                                  > 1],
            "rss_mb": [{"role": c.role, "pid": c.proc.pid, "first": c.rss_first_mb,
                        "last": c.rss_last_mb, "max": c.rss_max_mb, "samples": c.rss_bags,
                        "series": c.rss_series_mb,
                        "killed": c.killed}
                       for c in self.children if c.rss_first_mb is not None],
            "planner_wall_latency_by_method_ms": wall_latency,
            "planner_latency_by_method_ms": wall_latency,   # old name of the same figure
            "bags": bag_dicts,
            "information_cases": information_cases(bag_dicts),
            "record": str(self.o.record) if self.o.record else None,
            # the planner's exact parameters, for aostp bag replay-check
            "planner_ros_args": self._ros_args("planner"),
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
        for line in summary_lines(self.summary):
            print(line)
        sys.stdout.flush()


class _Abort(Exception):
    pass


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


