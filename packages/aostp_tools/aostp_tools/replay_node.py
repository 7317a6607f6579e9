"""The replayer of ``aostp bag replay-check``: a recorded run's planner inputs into a fresh
planner process, and the fresh planner's decisions back (compared by
:mod:`aostp_tools.replay_check`).

What is replayed: the planner's inputs (:func:`input_topics`: /cell/bsm, /cell/bag_event,
/cell/flight_stats, /estimator/mass, /vision/end_position, /r3/joint_states) and /clock, as the
recorded CDR bytes, on publishers with the cell's QoS (:mod:`aostp_common.topics`); the stamps
inside the messages are the recorded ones. The order is the log order except where
:func:`aostp_tools.replay_check.replay_schedule` publishes an input early (logged after a
decision it was stamped and sent before). The fresh planner runs in sim time on that /clock.
Nothing the planner publishes is fed back: the run is open loop, the controller's, estimator's
and vision node's messages are those of the recording (a changed planner is asked "what would
you have decided on exactly these inputs").

Names: the topic names are :mod:`aostp_common.topics`'s (relative). A recording of a cell in a
namespace (``summary.json`` field ``namespace``, default the root) holds them qualified in that
namespace (:func:`aostp_common.topics.qualified`; read with
:func:`aostp_tools.recording.reader.iter_cell_messages`); the replay runs the fresh planner and
its own publishers in the root namespace, on ``ROS_DOMAIN_ID`` (random in 1..200 when unset).
That domain must be free of other cells: their messages would reach the fresh planner.

Barriers (docs/lockstep.md, the same moments the controller and the launcher wait at):

- before the first message: the planner is READY (``NodeReady`` of ``aostp_planner``);
- at each recorded ``PlannerVerdict`` of a (tag, stage) not seen before - at its log place,
  or earlier: before /clock passes the verdict's stamp (the decision's sim time), before a
  message sent after the verdict - the replay publishes the inputs stamped and sent by then
  that are logged later, and waits (wall time, at most ``decision_timeout_s``)
  until the fresh planner has decided the same (tag, stage) - its verdict and, for a
  REFERENCE, its reference (:func:`aostp_tools.replay_check.replay_schedule`). This is the
  lockstep rule itself (sim time does not pass a moment at which the planner must act until it
  has acted), so before every decision the planner has seen the inputs the recorded one had,
  on any machine, whatever order the recorder logged them in. While it waits the last /clock
  is re-sent every :data:`CLOCK_RESEND_S` (rclpy's /clock subscription is best effort, depth
  1);
- before each /cell/bag_event: the fresh planner has read (``PlannerStatus.bsms_planned``) as
  many BSMs as the recorded one had by then (the launcher's wait before the first bag).

Messages are not paced between the barriers: the planner's reader queues (reliable, keep last
100 bag events, 1000 joint states, :mod:`aostp_common.topics`) hold more than one bag's worth,
and in lockstep a decision depends only on the inputs it waits for (a DDS acknowledgement per
message would cost a heartbeat period, about 3 s, each).

A recording that lost samples of /r3/joint_states (the recorder's reader queue overflowed, or
it subscribed after the stream began) cannot replay a decision that waited for a lost one:
such decisions are named (:func:`aostp_tools.replay_check.recording_gaps`, in the notes) and
compared as any other (the fresh planner ends them with its input timeout).

The planner's command line is the recorded one (``summary.json``: ``planner_ros_args``,
written by ``aostp cell``); for a run recorded before that field existed it is rebuilt from
the summary's scenario, seed and clock with the launcher's defaults for the rest (said on
stderr). ``--param NAME:=VALUE`` overrides or adds a parameter.
"""

from __future__ import annotations

import json
import os
import random
import signal
import subprocess
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from aostp_tools.replay_check import (
    Decision,
    RecordingGap,
    RecordKind,
    ReplayRecord,
    StepAction,
    first_per_key,
    recording_gaps,
    replay_schedule,
)

CLOCK_RESEND_S = 0.2
"""Wall period [s] at which the last /clock is re-sent while the replay waits."""
PLANNER_NODE = "aostp_planner"
"""ROS node name of the planner."""
SPIN_EVERY = 16
"""The replayer takes the planner's answers every this many published messages (and while it
waits); its verdict queue (depth 100) holds far more."""
SUMMARY_FILE = "summary.json"
"""The run summary ``aostp cell --record DIR`` writes into DIR."""


class ReplayError(Exception):
    """The run cannot be replayed (unreadable, no sim time, planner did not start): exit 2."""


def input_topics() -> dict[str, tuple[Any, Callable[[], Any]]]:
    """Topic -> (message class, QoS factory) of every planner input that is replayed."""
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import JointState

    from aostp_common import topics
    from aostp_msgs.msg import (
        BagEvent,
        BaggageSourceMessage,
        EndPositionCorrection,
        MassDistribution,
        MassEstimate,
    )

    return {topics.BSM: (BaggageSourceMessage, topics.bsm_qos),
            topics.BAG_EVENT: (BagEvent, topics.bag_event_qos),
            topics.FLIGHT_STATS: (MassDistribution, topics.flight_stats_qos),
            topics.MASS_ESTIMATE: (MassEstimate, topics.mass_estimate_qos),
            topics.END_POSITION: (EndPositionCorrection, topics.end_position_qos),
            topics.JOINT_STATES: (JointState, topics.joint_states_qos),
            topics.CLOCK: (Clock, topics.clock_qos)}


def parse_param(text: str) -> tuple[str, str]:
    """``NAME:=VALUE`` -> (NAME, VALUE); ValueError otherwise."""
    name, sep, value = text.partition(":=")
    if not sep or not name.strip() or not value.strip():
        raise ValueError(f"--param must be NAME:=VALUE, got {text!r}")
    return name.strip(), value.strip()


def ros_args_params(args: Sequence[str]) -> dict[str, str]:
    """The ``-p NAME:=VALUE`` pairs of a ``--ros-args`` list, in order."""
    out: dict[str, str] = {}
    items = list(args)
    for i, item in enumerate(items):
        if item == "-p" and i + 1 < len(items):
            name, _, value = items[i + 1].partition(":=")
            out[name] = value
    return out


def planner_parameters(summary: dict[str, Any],
                       overrides: Sequence[tuple[str, str]] = ()) -> tuple[dict[str, str], str]:
    """The planner's parameters for the replay (recorded ones, then ``overrides``), and a note
    ("" if they are the recorded ones). ``use_sim_time`` is always true.

    Raises :class:`ReplayError` for a real-time run or a summary without a scenario.
    """
    if not summary.get("sim_time", False):
        raise ReplayError("the run was not recorded in sim time (--sim-time): its decisions "
                          "depend on the machine's timing and cannot be replayed")
    note = ""
    recorded = summary.get("planner_ros_args")
    if recorded:
        params = ros_args_params(recorded)
    else:
        if "scenario" not in summary:
            raise ReplayError(f"{SUMMARY_FILE} names no scenario")
        import shutil

        from aostp_tools.launcher import CellLauncher, Options

        launcher = CellLauncher(Options(
            scenario=int(summary["scenario"]), bags=int(summary.get("bags_requested") or 1),
            sim_time=True, seed=summary.get("seed"), lockstep=summary.get("lockstep"),
            quiet=True))
        try:
            params = ros_args_params(launcher._ros_args("planner"))
        finally:
            shutil.rmtree(launcher.log_dir, ignore_errors=True)
        note = (f"{SUMMARY_FILE} has no planner_ros_args: planner parameters rebuilt from its "
                "scenario and clock, the launcher's defaults for the rest")
    params["use_sim_time"] = "true"
    params.update(dict(overrides))
    return params, note


def load_summary(run_dir: Path) -> dict[str, Any]:
    """``run_dir/summary.json``; ReplayError if missing or unreadable."""
    path = Path(run_dir) / SUMMARY_FILE
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ReplayError(f"{path}: no such file (a run directory of aostp cell --record)"
                          ) from None
    except (OSError, ValueError) as exc:
        raise ReplayError(f"{path}: {exc}") from None
    if not isinstance(data, dict):
        raise ReplayError(f"{path}: not a JSON object")
    return data


@dataclass
class ReplayResult:
    """What a replay produced: the recorded and replayed decisions (first per key, in order)."""

    recorded: dict[tuple[str, int], Decision]
    replayed: dict[tuple[str, int], Decision]
    parameters: dict[str, str]
    wall_s: float
    messages_published: int
    planner_log: Path
    timeouts: list[tuple[str, int]] = field(default_factory=list)
    planner_exit: int | None = None
    notes: list[str] = field(default_factory=list)
    published_early: int = 0
    gaps: list[RecordingGap] = field(default_factory=list)


def _verdict_key(msg: Any) -> tuple[str, int] | None:
    tag = str(msg.tag_number)
    return (tag, int(msg.stage)) if tag else None   # empty tag: a refused service request


def recorded_decisions(messages: Sequence[Any]) -> dict[tuple[str, int], Decision]:
    """The first decision per (tag, stage) of the recorded verdicts and references
    (``messages`` with the table's topic names, as
    :func:`aostp_tools.recording.reader.iter_cell_messages` gives them)."""
    from rclpy.serialization import deserialize_message

    from aostp_common import topics
    from aostp_msgs.msg import PlannerVerdict, SplineTrajectory

    references: dict[int, Any] = {}
    verdicts: list[Any] = []
    for m in messages:
        if m.topic == topics.REFERENCE:
            ref = deserialize_message(m.data, SplineTrajectory)
            references.setdefault(int(ref.trajectory_id), ref)
        elif m.topic == topics.PLANNER_VERDICT:
            verdicts.append(deserialize_message(m.data, PlannerVerdict))
    return first_per_key(_decision(v, references) for v in verdicts if _verdict_key(v))


def _decision(verdict: Any, references: dict[int, Any]) -> Decision:
    from aostp_common.verdicts import Verdict

    ref = references.get(int(verdict.trajectory_id)) \
        if int(verdict.verdict) == Verdict.REFERENCE else None
    return Decision.from_messages(verdict, ref)


def _time_ns(t: Any) -> int:
    return int(t.sec) * 1_000_000_000 + int(t.nanosec)


def input_stamp_ns(msg: Any) -> int | None:
    """The stamp the replay orders an input by (ns): ``header.stamp``, or a
    ``rosgraph_msgs/Clock``'s value; None for a message with neither."""
    header = getattr(msg, "header", None)
    if header is not None:
        return _time_ns(header.stamp)
    clock = getattr(msg, "clock", None)
    return _time_ns(clock) if clock is not None else None


def schedule_records(messages: Sequence[Any]
                     ) -> tuple[list[ReplayRecord], list[Any], list[int]]:
    """The :class:`ReplayRecord` of every replayed input, /clock and first verdict per (tag,
    stage) of ``messages`` (table names, log order), the message of each, and the recorded
    ``bsms_planned`` at each one's log place (the BSM barrier before a bag event)."""
    from rclpy.serialization import deserialize_message

    from aostp_common import topics
    from aostp_msgs.msg import PlannerStatus, PlannerVerdict

    spec = input_topics()
    records: list[ReplayRecord] = []
    sources: list[Any] = []
    bsms: list[int] = []
    seen: set[tuple[str, int]] = set()
    recorded_bsms = 0
    for m in messages:
        if m.topic == topics.PLANNER_STATUS:
            recorded_bsms = max(recorded_bsms, int(deserialize_message(
                m.data, PlannerStatus).bsms_planned))
            continue
        if m.topic == topics.PLANNER_VERDICT:
            verdict = deserialize_message(m.data, PlannerVerdict)
            key = _verdict_key(verdict)
            if key is None or key in seen:
                continue
            seen.add(key)
            record = ReplayRecord(RecordKind.DECISION, _time_ns(verdict.header.stamp),
                                  int(m.publish_time), key)
        elif m.topic in spec:
            record = ReplayRecord(
                RecordKind.CLOCK if m.topic == topics.CLOCK else RecordKind.INPUT,
                input_stamp_ns(deserialize_message(m.data, spec[m.topic][0])),
                int(m.publish_time))
        else:
            continue
        records.append(record)
        sources.append(m)
        bsms.append(recorded_bsms)
    return records, sources, bsms


def _domain() -> int:
    domain = os.environ.get("ROS_DOMAIN_ID", "").strip()
    return int(domain) if domain.isdigit() else random.randint(1, 200)


def _stop(proc: subprocess.Popen) -> None:
    """SIGINT, then SIGTERM, then SIGKILL (the launcher's order and grace times)."""
    for sig, grace in ((signal.SIGINT, 8.0), (signal.SIGTERM, 3.0), (signal.SIGKILL, 3.0)):
        if proc.poll() is not None:
            return
        try:
            proc.send_signal(sig)
        except ProcessLookupError:
            return
        try:
            proc.wait(timeout=grace)
        except subprocess.TimeoutExpired:
            continue


def replay(run_dir: Path, overrides: Sequence[tuple[str, str]] = (), *,
           decision_timeout_s: float = 30.0, startup_timeout_s: float = 120.0,
           log: Callable[[str], None] | None = None) -> ReplayResult:
    """Replay ``run_dir`` into a fresh planner (see the module doc); ReplayError if it cannot."""
    import rclpy
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node
    from rclpy.signals import SignalHandlerOptions

    from aostp_common import topics
    from aostp_common.verdicts import NodeState, Verdict
    from aostp_msgs.msg import NodeReady, PlannerStatus, PlannerVerdict, SplineTrajectory
    from aostp_tools.errors import LaunchError
    from aostp_tools.launcher import console_script, die_with_parent
    from aostp_tools.processes import child_env
    from aostp_tools.recording.reader import (
        BagError,
        iter_cell_messages,
        read_bag_info,
        recording_namespace,
    )

    say = log or (lambda _text: None)
    run_dir = Path(run_dir)
    summary = load_summary(run_dir)
    params, note = planner_parameters(summary, overrides)
    notes = [note] if note else []
    pubs_spec = input_topics()
    wanted = set(pubs_spec) | {topics.PLANNER_VERDICT, topics.REFERENCE, topics.PLANNER_STATUS}
    try:
        info = read_bag_info(run_dir)
        namespace = recording_namespace(run_dir)   # names below it read as the root's
        messages = list(iter_cell_messages(run_dir, wanted, namespace))
    except BagError as exc:
        raise ReplayError(str(exc)) from None
    if topics.qualified(topics.CLOCK, namespace) not in info.topics:
        raise ReplayError(f"{run_dir}: no /clock recorded (not a sim-time run)")
    recorded = recorded_decisions(messages)
    if not recorded:
        raise ReplayError(f"{run_dir}: no planner decision (/planner/verdict) recorded")
    records, sources, recorded_bsms = schedule_records(messages)
    steps = replay_schedule(records)
    # a stage 1 from the measured arm state waits for a joint-state sample (the default)
    measured = params.get("stage1_start", "measured") != "reference"
    gaps = recording_gaps(records, [i for i, m in enumerate(sources)
                                    if m.topic == topics.JOINT_STATES],
                          topics.qualified(topics.JOINT_STATES, namespace),
                          (1,) if measured else ())
    notes += [gap.text() for gap in gaps]
    if not info.complete:
        notes.append("the recording ends in a cut-off record (recorder killed): replayed up "
                     "to its last complete chunk")
    try:
        exe = console_script("aostp_planner.planner_node")
    except LaunchError as exc:
        raise ReplayError(str(exc)) from None

    domain = _domain()
    log_path = Path(tempfile.mkdtemp(prefix="aostp_replay_")) / "planner.log"
    cmd = [str(exe), "--ros-args"]
    for name, value in params.items():
        cmd += ["-p", f"{name}:={value}"]
    context = Context()
    rclpy.init(args=[], context=context, domain_id=domain,
               signal_handler_options=SignalHandlerOptions.NO)
    node = Node("aostp_replay_check", context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    fresh_verdicts: list[Any] = []
    fresh_refs: dict[int, Any] = {}
    state: dict[str, Any] = {"ready": False, "bsms": 0}

    def on_ready(msg: Any) -> None:
        if msg.node_name == PLANNER_NODE:
            state["ready"] = int(msg.state) == NodeState.READY

    def on_status(msg: Any) -> None:
        state["bsms"] = max(state["bsms"], int(msg.bsms_planned))

    node.create_subscription(PlannerVerdict, topics.PLANNER_VERDICT, fresh_verdicts.append,
                             topics.planner_verdict_qos())
    node.create_subscription(SplineTrajectory, topics.REFERENCE,
                             lambda m: fresh_refs.setdefault(int(m.trajectory_id), m),
                             topics.reference_qos())
    node.create_subscription(PlannerStatus, topics.PLANNER_STATUS, on_status,
                             topics.planner_status_qos())
    node.create_subscription(NodeReady, topics.NODE_READY, on_ready,
                             topics.node_ready_reader_qos())
    publishers = {name: node.create_publisher(cls, name, qos())
                  for name, (cls, qos) in pubs_spec.items()}
    handle = open(log_path, "w", encoding="utf-8")  # noqa: SIM115 - closed after the fork
    proc = subprocess.Popen(cmd, env=child_env({"ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST",
                                                "ROS_DOMAIN_ID": str(domain)}),
                            stdin=subprocess.DEVNULL, stdout=handle, stderr=subprocess.STDOUT,
                            start_new_session=True, preexec_fn=die_with_parent)
    handle.close()
    started = time.monotonic()
    timeouts: list[tuple[str, int]] = []
    sent = 0
    last_clock: bytes | None = None

    def decided(key: tuple[str, int]) -> bool:
        for v in fresh_verdicts:
            if _verdict_key(v) == key:
                return (int(v.verdict) != Verdict.REFERENCE
                        or int(v.trajectory_id) in fresh_refs)
        return False

    def wait(until: Callable[[], bool], seconds: float) -> bool:
        deadline = time.monotonic() + seconds
        resend = time.monotonic() + CLOCK_RESEND_S
        while not until():
            if time.monotonic() > deadline or proc.poll() is not None:
                return until()
            executor.spin_once(timeout_sec=0.02)
            if last_clock is not None and time.monotonic() >= resend:
                publishers[topics.CLOCK].publish(last_clock)
                resend = time.monotonic() + CLOCK_RESEND_S
        return True

    try:
        if not wait(lambda: state["ready"], startup_timeout_s):
            tail = " | ".join(log_path.read_text(encoding="utf-8", errors="replace")
                              .strip().splitlines()[-3:])
            raise ReplayError(f"the planner did not become READY ({' '.join(cmd[1:])}): {tail}")
        say(f"replay-check: planner READY after {time.monotonic() - started:.1f} s; replaying "
            f"{len(messages)} message(s), {len(recorded)} recorded decision(s)")
        early = 0
        for n, step in enumerate(steps):
            if step.action == StepAction.AWAIT:
                key = records[step.index].key
                assert key is not None
                if not wait(lambda k=key: decided(k), decision_timeout_s):
                    timeouts.append(key)
                if proc.poll() is not None:
                    break
                continue
            m = sources[step.index]
            if m.topic == topics.BAG_EVENT and recorded_bsms[step.index] > state["bsms"]:
                wait(lambda b=recorded_bsms[step.index]: state["bsms"] >= b,
                     decision_timeout_s)
            if m.topic == topics.CLOCK:
                last_clock = m.data
            publishers[m.topic].publish(m.data)
            sent += 1
            early += step.early
            if n % SPIN_EVERY == 0:
                executor.spin_once(timeout_sec=0.0)
        wait(lambda: False, 1.0)   # late answers, e.g. extra decisions of a changed planner
    finally:
        _stop(proc)
        executor.shutdown(timeout_sec=1.0)
        node.destroy_node()
        context.try_shutdown()
    exit_code = proc.returncode
    if exit_code not in (0, -signal.SIGINT, 130, None) and timeouts:
        notes.append(f"the planner exited with code {exit_code} during the replay")
    replayed = first_per_key(_decision(v, fresh_refs) for v in fresh_verdicts
                             if _verdict_key(v))
    return ReplayResult(recorded, replayed, params, time.monotonic() - started, sent,
                        log_path, timeouts, exit_code, notes, early, gaps)
