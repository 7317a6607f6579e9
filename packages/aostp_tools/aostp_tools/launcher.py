"""The cell launcher: every node as its own OS process, one monitor, a summary, clean shutdown.

Start order: recorder (``--record``), planner (waits until it publishes /planner/status or
announces READY on /cell/node_ready, i.e. theta_0R is ready and its subscriptions exist),
estimator, vision (scenarios 6 and 7), check-in, controller last (it owns /clock in sim-time
mode and starts the bags). Each node runs from its console script in the venv's bin folder,
found through the ``console_scripts`` entry point that names its module. Children run in their
own session (a Ctrl-C on the terminal reaches only the launcher, which then stops them in
reverse order: SIGINT, then SIGTERM, then SIGKILL after timeouts) and get SIGTERM from the
kernel if the launcher itself dies (PR_SET_PDEATHSIG), so no orphans are left.

DDS scope: ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST and the caller's ROS_DOMAIN_ID, or a random
one (1..200) when none is set.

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
cell time span from the first AT_PICKUP to the last finished bag.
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
from enum import IntEnum
from importlib.metadata import entry_points
from pathlib import Path
from typing import Any

from aostp_common.node_params import TEARDOWN_HUNG_SIGNAL
from aostp_common.scenarios import SCENARIO_TEXT, SCENARIOS
from aostp_common.stamps import stamp_to_s
from aostp_common.verdicts import (
    LATE_MANUAL_CAUSES,
    LATE_STAGE1_OUTCOMES,
    Cause,
    ManualCause,
    NodeState,
    Stage1Outcome,
    Verdict,
    method_name,
)
from aostp_tools.processes import child_env

FAULT_ROLES = ("checkin", "estimator", "vision")
KILLABLE = ("planner", "estimator", "vision")
RESPAWNABLE = ("planner", "estimator", "vision", "recorder")
#: ``SplineTrajectory.STAGE_0`` / ``STAGE_1`` (packages/aostp_msgs_py/msg/SplineTrajectory.msg).
STAGE_0, STAGE_1 = 0, 1
#: ``BagEvent`` constants (packages/aostp_msgs_py/msg/BagEvent.msg), without importing ROS.
AT_PICKUP, PICKED, MANUAL_HANDLING = 0, 1, 3
#: Cause name of a bag that went to manual handling by a BagEvent without a CycleReport.
UNKNOWN_CAUSE = "UNKNOWN"
#: Prefix of a late stage-1 outcome's name in ``late_bags`` (the CycleReport constant's).
STAGE1_PREFIX = "STAGE1_"
#: Late bags named in the one-line failure reason; the summary lists all of them.
LATE_LISTED = 5
MS_PER_S = 1e3
S_PER_H = 3600.0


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


def fault_barriers(kills: dict[int, list[tuple[str, str]]]) -> str:
    """The controller's ``fault_barriers`` parameter: ``"BAG:NODE_NAME@EVENT,..."``, one item
    per kill fault (``kill:2:planner`` -> ``"2:aostp_planner@picked"``); docs/lockstep.md."""
    return ",".join(f"{bag}:{NODE_NAMES[role]}@{event}"
                    for bag in sorted(kills) for role, event in kills[bag])


def enum_name(enum: type[IntEnum], value: int) -> str:
    """Name of ``value`` in ``enum`` (aostp_planner/verdicts.py); the number itself if unknown."""
    try:
        return enum(int(value)).name
    except ValueError:
        return str(value)


class LaunchError(Exception):
    """The cell cannot be started (missing executable, bad option); one-line reason."""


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
    enforce_wall_deadlines: bool = False

    def __post_init__(self) -> None:
        lockstep = self.sim_time and (self.lockstep is None or bool(self.lockstep))
        object.__setattr__(self, "lockstep", lockstep)


@dataclass(frozen=True)
class NodeSpec:
    role: str
    module: str


#: role -> module whose console script starts it, in start order.
NODE_NAMES = {"recorder": "aostp_recorder", "planner": "aostp_planner",
              "estimator": "aostp_estimator", "vision": "aostp_vision"}
"""ROS node names of the roles that listen to /cell/bag_event (the controller waits for them)."""

NODES = (
    NodeSpec("recorder", "aostp_tools.recorder_node"),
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


@dataclass(frozen=True)
class VerdictLine:
    """One planner decision (a ``PlannerVerdict``): typed fields, wall times in ms."""

    stage: int
    verdict: str                  # Verdict name
    cause: str                    # Cause name
    method: str                   # Method name (method_name)
    wall_latency_ms: float | None
    wall_budget_ms: float | None  # None: the decision had no real-time budget
    deadline_missed: bool

    def as_dict(self) -> dict[str, Any]:
        return {"stage": self.stage, "verdict": self.verdict, "cause": self.cause,
                "method": self.method, "wall_latency_ms": self.wall_latency_ms,
                "wall_budget_ms": self.wall_budget_ms, "deadline_missed": self.deadline_missed}


@dataclass
class BagLine:
    tag: str
    report: Any | None = None
    manual_reason: str = ""
    reports: int = 0              # CycleReports received (exactly one expected)
    manual_events: int = 0


def _finite_ms(seconds: float) -> float | None:
    value = float(seconds)
    return MS_PER_S * value if math.isfinite(value) else None


@dataclass
class Monitor:
    """What the launcher saw on the cell's topics (typed fields only; the ``take_*`` methods
    are the subscriptions' pure halves, so tests feed them plain objects)."""

    bsm_tags: list[str] = field(default_factory=list)
    bags: dict[str, BagLine] = field(default_factory=dict)
    order: list[str] = field(default_factory=list)
    status: Any | None = None
    planner_ready: bool = False
    bsms_planned: int = 0
    first_pickup_s: float | None = None
    last_end_s: float | None = None
    picked: int = 0
    latencies: dict[str, list[float]] = field(default_factory=dict)   # method -> wall ms
    deadline_misses: Counter[tuple[str, int]] = field(default_factory=Counter)  # (method, stage)
    missed: list[dict[str, Any]] = field(default_factory=list)   # one item per missed decision
    no_correction: set[str] = field(default_factory=set)   # tags with a stage-1 NO_CORRECTION
    verdicts: dict[str, list[VerdictLine]] = field(default_factory=dict)  # tag -> decisions
    verdict_keys: set[tuple] = field(default_factory=set)  # seen decisions (re-sends ignored)

    @property
    def finished(self) -> list[str]:
        return [t for t in self.order if self.bags[t].report is not None
                or self.bags[t].manual_reason]

    def bag(self, tag: str) -> BagLine:
        """The line of ``tag`` (created in order of first appearance)."""
        if tag not in self.bags:
            self.bags[tag] = BagLine(tag)
            self.order.append(tag)
        return self.bags[tag]

    def take_bsm(self, msg: Any) -> None:
        if msg.tag_number and msg.tag_number not in self.bsm_tags:
            self.bsm_tags.append(msg.tag_number)

    def take_event(self, msg: Any) -> bool:
        """One BagEvent; True if it finished its bag (MANUAL_HANDLING before any report)."""
        b = self.bag(msg.tag_number)
        if msg.event == AT_PICKUP and self.first_pickup_s is None:
            self.first_pickup_s = stamp_to_s(msg.stamp)
        if msg.event == PICKED:
            self.picked += 1
        if msg.event != MANUAL_HANDLING:
            return False
        b.manual_events += 1
        if b.report is not None or b.manual_reason:
            return False
        b.manual_reason = msg.reason or "manual handling"
        self.last_end_s = stamp_to_s(msg.stamp)
        return True

    def take_report(self, msg: Any) -> bool:
        """One CycleReport; True if it is the first record of its bag."""
        b = self.bag(msg.tag_number)
        first = b.report is None and not b.manual_reason
        b.report = msg
        b.reports += 1
        self.last_end_s = stamp_to_s(msg.header.stamp)
        return first

    def take_status(self, msg: Any) -> None:
        self.status = msg
        self.planner_ready = self.planner_ready or msg.mode != "starting"
        self.bsms_planned = max(self.bsms_planned, int(msg.bsms_planned))

    def take_ready(self, msg: Any, planner_name: str) -> None:
        """One NodeReady: the planner is ready once it announced READY."""
        if msg.node_name == planner_name and msg.state == NodeState.READY:
            self.planner_ready = True

    def take_verdict(self, msg: Any) -> bool:
        """One PlannerVerdict; True if it is a new decision (a re-sent one is ignored).

        A refused /planner/plan request (empty tag) is no bag's decision and is not counted.
        A verdict does not make a bag line (bag numbers follow the BagEvents: scenarios 1 and
        3 plan a bag before it reaches the pick-up).
        """
        if not msg.tag_number:
            return False
        key = (msg.tag_number, int(msg.stage), int(msg.verdict), int(msg.cause),
               int(msg.method), int(msg.trajectory_id), float(msg.wall_latency_s),
               bool(msg.deadline_missed))
        if key in self.verdict_keys:
            return False
        self.verdict_keys.add(key)
        line = VerdictLine(int(msg.stage), enum_name(Verdict, msg.verdict),
                           enum_name(Cause, msg.cause), method_name(msg.method),
                           _finite_ms(msg.wall_latency_s), _finite_ms(msg.wall_budget_s),
                           bool(msg.deadline_missed))
        self.verdicts.setdefault(msg.tag_number, []).append(line)
        if line.stage == STAGE_1 and msg.verdict == Verdict.NO_CORRECTION:
            self.no_correction.add(msg.tag_number)
        if int(msg.cause) == Cause.INPUT_MISSING:
            # its wall time is the wait for an input that never came (a fault), not planning
            return True
        if line.wall_latency_ms is not None:
            self.latencies.setdefault(line.method, []).append(line.wall_latency_ms)
        if line.deadline_missed:
            self.deadline_misses[(line.method, line.stage)] += 1
            self.missed.append({"tag": msg.tag_number, **line.as_dict()})
        return True


def late_cause(b: BagLine) -> str | None:
    """Why bag ``b`` went wrong because the *system* was late (a cause name), else None.

    A CycleReport with ``manual_cause`` in LATE_MANUAL_CAUSES or ``stage1_outcome`` in
    LATE_STAGE1_OUTCOMES (aostp_planner/verdicts.py); a MANUAL_HANDLING event without a
    report (cause unknown). Outcomes the inputs call for (OVER_LIMIT, PROTECTIVE_STOP,
    NO_CORRECTION, enforced DEADLINE_MISSED ...) are not late.
    """
    r = b.report
    if r is None:
        return UNKNOWN_CAUSE if b.manual_reason else None
    if int(r.manual_cause) in LATE_MANUAL_CAUSES:
        return enum_name(ManualCause, r.manual_cause)
    if int(r.stage1_outcome) in LATE_STAGE1_OUTCOMES:
        return STAGE1_PREFIX + enum_name(Stage1Outcome, r.stage1_outcome)
    return None


def outcome_flags(r: Any) -> list[str]:
    """``manual_cause`` and ``stage1_outcome`` names of a CycleReport when they say more than
    NONE / APPLIED (for the live line)."""
    flags = []
    if int(r.manual_cause) != ManualCause.NONE:
        flags.append(f"manual_cause {enum_name(ManualCause, r.manual_cause)}")
    if int(r.stage1_outcome) not in (Stage1Outcome.NONE, Stage1Outcome.APPLIED):
        flags.append(f"stage1_outcome {enum_name(Stage1Outcome, r.stage1_outcome)}")
    return flags


def live_line(r: Any, n: int, bags: int) -> str:
    """The line printed for the n-th finished of ``bags`` bags from its CycleReport ``r``."""
    flags = []
    if r.manual_handling:
        flags.append("MANUAL")
    if r.protective_stop:
        flags.append("STOP")
    if r.late_correction:
        flags.append("late")
    flags += outcome_flags(r)
    flags += list(r.anomalies)
    return (f"bag {n:3d}/{bags} {r.tag_number}: m {r.true_mass_kg:6.2f} kg, "
            f"knew {r.knowledge or '?'} ({r.known_mass_mean_kg:.2f}/"
            f"{r.known_mass_stddev_kg:.2f} kg), {method_name(r.method)}, "
            f"motion {r.motion_time_s:.3f} s, cycle {r.cycle_time_s:.3f} s, effort "
            f"{r.control_effort_total:.3g} V^2 s" + (f" [{'; '.join(flags)}]" if flags else ""))


def late_bags(m: Monitor) -> list[dict[str, str]]:
    """``[{"tag", "cause"}]`` of the bags that were late because of the system, in order."""
    out = []
    for tag in m.order:
        cause = late_cause(m.bags[tag])
        if cause is not None:
            out.append({"tag": tag, "cause": cause})
    return out


def judge_run(code: int, reason: str, late: list[dict[str, str]], excuse: str
              ) -> tuple[int, str]:
    """(exit code, failure) of a run: late bags fail an otherwise good run, unless ``excuse``
    (an injected kill fault, a node that died) explains them. An earlier failure stands."""
    if code != 0 or not late or excuse:
        return code, reason
    named = ", ".join(f"{b['tag']} {b['cause']}" for b in late[:LATE_LISTED])
    more = f", +{len(late) - LATE_LISTED} more" if len(late) > LATE_LISTED else ""
    return 1, f"{len(late)} bag(s) late: {named}{more}"


def deadline_summary(m: Monitor, enforced: bool) -> dict[str, Any]:
    """Decisions that would have missed their real-time deadline: total, per method, per
    stage; with ``enforced`` also their consequences counted from the CycleReports."""
    reports = [m.bags[t].report for t in m.order if m.bags[t].report is not None]
    by_method: Counter[str] = Counter()
    by_stage: Counter[str] = Counter()
    for (method, stage), n in m.deadline_misses.items():
        by_method[method] += n
        by_stage[f"stage {stage}"] += n
    return {
        "total": sum(m.deadline_misses.values()),
        "by_method": dict(sorted(by_method.items())),
        "by_stage": dict(sorted(by_stage.items())),
        "missed": list(m.missed),
        "enforced": enforced,
        "manual_handling": sum(int(r.manual_cause) == ManualCause.DEADLINE_MISSED
                               for r in reports),
        "kept_stage0": sum(int(r.stage1_outcome) == Stage1Outcome.DEADLINE_MISSED
                           for r in reports),
    }


def bags_per_hour(moved: int, span_s: float | None) -> float | None:
    """Throughput [bags/h]: ``moved`` bags over the cell time span ``span_s`` [s]."""
    return S_PER_H * moved / span_s if span_s and span_s > 0 else None


def latency_table(latencies: dict[str, list[float]]) -> dict[str, dict[str, Any]]:
    """Per method: n, p50, p99, max and the samples [ms]."""
    return {k: {"n": len(v), "p50": _percentile(v, 50), "p99": _percentile(v, 99),
                "max": max(v), "samples": list(v)} for k, v in sorted(latencies.items()) if v}


class CellLauncher:
    """Run one cell; :meth:`run` returns the exit code, :attr:`summary` the figures."""

    def __init__(self, options: Options) -> None:
        if options.scenario not in tuple(SCENARIOS):
            raise LaunchError(f"--scenario must be {SCENARIO_TEXT}, got {options.scenario}")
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
        self.teardown_hangs: list[str] = []   # roles ended by their shutdown watchdog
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
                          require_databases=o.require_databases, lockstep=bool(o.lockstep))
        if role == "estimator":
            params["t_1"] = float(self.cell.cycle.t_1_s)
        if role == "checkin":
            params["bags"] = o.bags
        if role == "controller":
            params.update(sim_time=o.sim_time, lockstep=bool(o.lockstep), bags=o.bags,
                          enforce_wall_deadlines=o.enforce_wall_deadlines,
                          wait_for_nodes=",".join(
                              NODE_NAMES[r] for r in self.roles if r in NODE_NAMES))
            barriers = fault_barriers(self.kills)
            if barriers:  # an empty string is no valid -p value
                params["fault_barriers"] = barriers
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

        from aostp_common import topics
        from aostp_msgs.msg import (
            BagEvent,
            BaggageSourceMessage,
            CycleReport,
            NodeReady,
            PlannerStatus,
            PlannerVerdict,
        )

        node = Node("aostp_cell_launcher", context=context)
        m = self.monitor

        def on_event(msg: Any) -> None:
            finished = m.take_event(msg)
            if msg.event == BagEvent.AT_PICKUP:
                for role, when in self.kills.get(len(m.order), []):
                    if when == "pickup":
                        self._kill(role, msg.tag_number, "AT_PICKUP")
            if msg.event == BagEvent.PICKED:
                for role, when in self.kills.get(m.order.index(msg.tag_number) + 1, []):
                    if when == "picked":
                        self._kill(role, msg.tag_number, "PICKED")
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
        specs = {s.role: s for s in NODES}
        roles = ["planner", "estimator"]
        if o.record is not None:
            roles.insert(0, "recorder")
        spec = SCENARIOS[o.scenario]
        if spec.needs_vision:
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
            clock = ("real time" if not o.sim_time else
                     "sim time, lockstep" if o.lockstep else "sim time, free-running")
            print(f"cell: scenario {o.scenario}, {o.bags} bag(s), {clock}"
                  + (", wall deadlines enforced" if o.enforce_wall_deadlines else "")
                  + f", ROS_DOMAIN_ID={self.domain}" + (f", recording to {o.record}"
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
                    if not self._spin(executor, 60.0 + 30.0 * o.bags,
                                      lambda: self.monitor.bsms_planned >= o.bags):
                        print(f"cell: warning: the planner planned {self.monitor.bsms_planned} "
                              f"of {o.bags} BSMs before the first bag", file=sys.stderr,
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
        return {
            "scenario": self.o.scenario, "bags_requested": self.o.bags,
            "bags_finished": finished, "sim_time": self.o.sim_time, "lockstep": self.o.lockstep,
            "enforce_wall_deadlines": self.o.enforce_wall_deadlines,
            "seed": self.o.seed, "ros_domain_id": self.domain,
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
            "bags": [_report_dict(m.bags[t], m.verdicts.get(t, [])) for t in m.order],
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
        for line in summary_lines(self.summary):
            print(line)
        sys.stdout.flush()


class _Abort(Exception):
    pass


def summary_lines(s: dict[str, Any]) -> list[str]:
    """The printed table of a run's summary; the last line is ``cell: OK`` or
    ``cell: FAILED (<failure>)``."""

    def fmt(v: Any, unit: str = "", digits: int = 3) -> str:
        return "-" if v is None else f"{v:.{digits}f}{unit}"

    def counts(d: dict[str, int]) -> str:
        return ", ".join(f"{k} {v}" for k, v in d.items())

    p = s["planner"] or {}
    late = s["late_bags"]
    dm = s["deadline_misses"]
    rows = [
        ("scenario", str(s["scenario"])),
        ("bags finished", f"{s['bags_finished']}/{s['bags_requested']}"),
        ("bags/h (moved bags, cell time span)", fmt(s["bags_per_hour"], "", 0)),
        ("mean cycle time", fmt(s["mean_cycle_time_s"], " s")),
        ("mean motion time", fmt(s["mean_motion_time_s"], " s")),
        ("mean control effort", fmt(s["mean_control_effort_V2s"], " V^2 s")),
        ("planner methods", counts(s["planner_methods"]) or "-"),
        ("planner latency p50/p99",
         f"{fmt(p.get('latency_p50_s') and MS_PER_S * p['latency_p50_s'], ' ms', 2)} / "
         f"{fmt(p.get('latency_p99_s') and MS_PER_S * p['latency_p99_s'], ' ms', 2)}"),
        *((f"planner wall latency {k}",
           f"p50 {fmt(v['p50'], ' ms', 2)}, p99 {fmt(v['p99'], ' ms', 2)}, max "
           f"{fmt(v['max'], ' ms', 2)} (n {v['n']})")
          for k, v in s["planner_wall_latency_by_method_ms"].items()),
        ("planner lookups/solves/fallbacks",
         f"{p.get('lookups', '-')}/{p.get('solves', '-')}/{p.get('fallbacks', '-')}"),
        ("deadline misses (would have missed the real-time deadline)",
         f"{dm['total']}" + (f" ({counts(dm['by_method'])})" if dm["total"] else "")),
    ]
    if dm["enforced"]:
        rows.append(("deadline consequences (enforced)",
                     f"manual handling {dm['manual_handling']}, kept stage 0 "
                     f"{dm['kept_stage0']}"))
    rows += [
        ("late corrections", str(s["late_corrections"])),
        ("no correction (principle 2)", str(s["no_correction"])),
        ("stage-1 corrections applied", str(s["stage1_applied"])),
        ("faults injected", str(s["faults"]["total"])),
        ("restarts", counts(s["restarts"]) or "0"),
        ("protective stops", str(s["protective_stops"])),
        ("manual handling", str(s["manual_handling"])),
        ("late (system)", (f"{len(late)}: " + ", ".join(f"{b['tag']} {b['cause']}"
                                                          for b in late)
                           + (f" (excused: {s['late_excused_by']})"
                              if s.get("late_excused_by") else "")) if late else "0"),
        ("anomalies", str(len(s["anomalies"]))),
        ("lost bags", ", ".join(s["lost_bags"]) or "0"),
        ("nodes died", ", ".join(s["nodes_died"]) or "0"),
        ("teardown hangs at shutdown", ", ".join(s.get("teardown_hangs", [])) or "0"),
        ("wall time", fmt(s["wall_time_s"], " s", 1)),
    ]
    width = max(len(k) for k, _ in rows)
    rule = "-" * (width + 40)
    verdict = "OK" if s["exit_code"] == 0 else f"FAILED ({s['failure']})"
    return [rule, *(f"{k:<{width}}  {v}" for k, v in rows), rule, f"cell: {verdict}"]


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


def _report_dict(b: BagLine, verdicts: list[VerdictLine]) -> dict[str, Any]:
    """The per-bag record of the summary JSON: its CycleReport (cause and stage-1 outcome by
    name), the planner's decisions for it and, if it was late, why."""
    r = b.report
    typed = {"late_cause": late_cause(b), "verdicts": [v.as_dict() for v in verdicts]}
    if r is None:
        return {"tag": b.tag, "manual_handling": bool(b.manual_reason),
                "manual_reason": b.manual_reason, "report": False, "manual_cause": None,
                "stage1_outcome": None, **typed}
    return {
        "tag": b.tag, "report": True, "true_mass_kg": r.true_mass_kg,
        "known_mass_mean_kg": r.known_mass_mean_kg,
        "known_mass_stddev_kg": r.known_mass_stddev_kg, "knowledge": r.knowledge,
        "method": method_name(r.method), "motion_time_s": r.motion_time_s,
        "cycle_time_s": r.cycle_time_s, "control_effort": list(r.control_effort),
        "control_effort_total": r.control_effort_total,
        "final_position_error_rad": list(r.final_position_error_rad),
        "peak_torque_ratio": r.peak_torque_ratio, "late_correction": r.late_correction,
        "protective_stop": r.protective_stop, "manual_handling": r.manual_handling,
        "manual_cause": enum_name(ManualCause, r.manual_cause),
        "stage1_outcome": enum_name(Stage1Outcome, r.stage1_outcome),
        "anomalies": list(r.anomalies), **typed,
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
