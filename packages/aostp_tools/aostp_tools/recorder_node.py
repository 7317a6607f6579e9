"""The recorder node: every topic of the cell to a rosbag2-compatible MCAP bag directory.

``aostp_recorder -o DIR`` (or ``python -m aostp_tools.recorder_node``) discovers topics
every ``discovery_period`` s, subscribes to each one *raw* (CDR bytes, no deserialization)
with a QoS adapted to its publishers' offered QoS (as rosbag2 does: reliable if every
publisher is reliable, transient-local if every one is, so latched messages are received),
and writes every message to ``DIR/<basename of DIR>_0.mcap`` with ``log_time`` = reception
time and ``publish_time`` = the publisher's source timestamp. ``DIR/metadata.yaml`` (rosbag2
version 9) is rewritten after each chunk flush and at the end, so it always matches the data
that is on disk. SIGINT/SIGTERM finish the file (summary and footer); after SIGKILL the file is
readable up to its last flushed chunk (see :mod:`aostp_tools.recording.writer`).

Shutdown (:func:`main`): rclpy's own signal handlers are not installed. Theirs wake the executor
and shut the context down from a C++ thread of rclpy, which races with the main thread: the
executor's SIGINT guard condition, destroyed by ``Executor.shutdown()``, could still be
triggered by that thread (rclpy 7.1 frees the list and the guard condition without waiting for
it), a segmentation fault while the bag was being closed (exit code -11, 3 runs in 40 of the
recorder test on a busy machine). Here SIGINT/SIGTERM only set a flag, checked by the spin loop
at least every :data:`STOP_POLL_S`; then, all on the main thread and in this order: the executor
stops, the subscriptions are destroyed (no message arrives any more), the bag is closed (pure
Python: no rclpy object is touched), STOPPING is announced while the context is still valid,
the node is destroyed, and rclpy is shut down last.

Readiness (/cell/node_ready, :class:`aostp_common.readiness.ReadinessAnnouncer`): the recorder
discovers topics as they appear, so READY means "every cell topic (:data:`CELL_TOPICS`, from
:mod:`aostp_common.topics`) that is wanted and has a publisher now is subscribed"; STARTING
names those it has not subscribed yet (at most one discovery period) or cannot record. It says
nothing about topics outside the cell's table, nor about messages already lost.

Namespace: a recorder in the root namespace records every topic it discovers (as always); one
started in a cell's namespace (``-r __ns:=/cellA``, ``aostp cell --namespace cellA``) records
only the topics below that namespace and the table's absolute ones
(:data:`aostp_common.topics.ABSOLUTE_NAMES`: /diagnostics, whose statuses name their node's
namespace), so two cells in one domain do not record each other. Names are kept fully
qualified as discovered (``/cellA/cell/bsm``); relative ``topics`` resolve in the namespace.

Progress (/recorder/progress, rosgraph_msgs/Clock, every :data:`PROGRESS_PERIOD_S` of wall time):
the header stamp of the newest message written on ``progress_topic`` (default /r3/joint_states;
0 until the first; read from the CDR bytes, :mod:`aostp_tools.recording.cdr`). A lockstep
controller started with ``pace_on_recorder`` keeps sim time within ``recorder_lag_s`` of it, so
on a loaded machine the recorder's 1000-deep queue cannot overflow (docs/lockstep.md). The
progress topic itself is not recorded.

ROS parameters (the command-line options override them): ``output`` (str), ``topics``
(str[]; empty = all), ``exclude`` (str[], regular expressions matched against the full topic
name), ``include_hidden`` (bool), ``discovery_period`` (s), ``flush_period`` (s),
``chunk_size`` (bytes), ``compression`` (zstd | lz4 | none), ``progress_topic`` (str; empty:
no progress).
"""

from __future__ import annotations

import argparse
import importlib
import re
import sys
import time
from collections.abc import Sequence
from datetime import datetime
from pathlib import Path
from typing import Any

import rclpy
from rclpy.duration import Duration
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import (
    DurabilityPolicy,
    HistoryPolicy,
    LivelinessPolicy,
    QoSProfile,
    ReliabilityPolicy,
)
from rclpy.signals import SignalHandlerOptions
from rosgraph_msgs.msg import Clock as ClockMsg

from aostp_common import topics
from aostp_common.diagnostics import DiagnosticsPublisher
from aostp_common.node_cli import handle_node_cli
from aostp_common.node_params import STOP_POLL_S, StopRequest
from aostp_common.readiness import ReadinessAnnouncer
from aostp_tools.recording.cdr import header_stamp_ns
from aostp_tools.recording.metadata import write_metadata_yaml
from aostp_tools.recording.qos import INFINITE_NS, QosSpec
from aostp_tools.recording.schemas import message_definition
from aostp_tools.recording.writer import DEFAULT_CHUNK_SIZE, DEFAULT_FLUSH_PERIOD_S, BagWriter

NODE_NAME = "aostp_recorder"
"""Default node name of the recorder."""
CELL_TOPICS = (topics.BSM, topics.BAG_TRUTH, topics.BAG_EVENT, topics.FLIGHT_STATS,
               topics.END_POSITION, topics.JOINT_STATES, topics.MASS_ESTIMATE, topics.REFERENCE,
               topics.JOINT_TRAJECTORY, topics.PLANNER_STATUS, topics.PLANNER_VERDICT,
               topics.NODE_READY, topics.CYCLE_REPORT, topics.CLOCK, topics.DIAGNOSTICS)
"""The cell's topics (aostp_planner/topics.py; not the /planner/plan service) whose recording
the recorder's readiness covers."""
PROGRESS_PERIOD_S = 0.1
"""Wall time between two /recorder/progress messages, s (also while the clock stands still)."""
"""Longest wait of one executor turn, s: how soon a SIGINT/SIGTERM is seen (see :func:`main`)."""


# --- QoS and type helpers (also used by aostp bag play / topic echo|hz) ----------------------

def qos_spec_from_profile(profile: QoSProfile) -> QosSpec:
    """An rclpy ``QoSProfile`` (e.g. a publisher's offered QoS) as a :class:`QosSpec`."""
    return QosSpec(
        history=HistoryPolicy(profile.history).name.lower(),
        depth=int(profile.depth),
        reliability=ReliabilityPolicy(profile.reliability).name.lower(),
        durability=DurabilityPolicy(profile.durability).name.lower(),
        deadline_ns=int(profile.deadline.nanoseconds),
        lifespan_ns=int(profile.lifespan.nanoseconds),
        liveliness=LivelinessPolicy(profile.liveliness).name.lower(),
        liveliness_lease_duration_ns=int(profile.liveliness_lease_duration.nanoseconds),
        avoid_ros_namespace_conventions=bool(profile.avoid_ros_namespace_conventions),
    )


def _enum(enum_type: Any, name: str, default: Any) -> Any:
    try:
        return enum_type[name.upper()]
    except KeyError:
        return default


def qos_profile_from_spec(spec: QosSpec) -> QoSProfile:
    """A :class:`QosSpec` as an rclpy ``QoSProfile`` (unknown policies -> keep-last 10 etc.)."""
    history = _enum(HistoryPolicy, spec.history, HistoryPolicy.KEEP_LAST)
    if history in (HistoryPolicy.UNKNOWN, HistoryPolicy.SYSTEM_DEFAULT):
        history = HistoryPolicy.KEEP_LAST
    depth = spec.depth if spec.depth > 0 else 10
    kwargs: dict[str, Any] = {
        "history": history,
        "depth": depth,
        "reliability": _enum(ReliabilityPolicy, spec.reliability, ReliabilityPolicy.RELIABLE),
        "durability": _enum(DurabilityPolicy, spec.durability, DurabilityPolicy.VOLATILE),
    }
    for key, ns in (("deadline", spec.deadline_ns), ("lifespan", spec.lifespan_ns),
                    ("liveliness_lease_duration", spec.liveliness_lease_duration_ns)):
        if 0 < ns < INFINITE_NS:
            kwargs[key] = Duration(nanoseconds=ns)
    return QoSProfile(**kwargs)


def subscription_qos(offered: Sequence[QoSProfile], depth: int = 1000) -> QoSProfile:
    """The QoS to subscribe with, adapted to the publishers' ``offered`` profiles (rosbag2 rule).

    Keep the last ``depth`` messages: 1000 lets a busy recorder catch up on the 250 Hz joint
    states (4 s of them) instead of losing them (100 lost about a third in a sim-time run).

    Reliable only if every publisher is reliable (a reliable reader does not match a
    best-effort writer); transient-local only if every publisher is (to get latched data).
    """
    reliable = bool(offered) and all(
        p.reliability == ReliabilityPolicy.RELIABLE for p in offered)
    latched = bool(offered) and all(
        p.durability == DurabilityPolicy.TRANSIENT_LOCAL for p in offered)
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST, depth=depth,
        reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE)


def import_message_class(type_name: str) -> type:
    """The Python class of ``pkg/msg/Type`` via importlib (ImportError/AttributeError if absent)."""
    parts = type_name.split("/")
    if len(parts) == 2:
        parts = [parts[0], "msg", parts[1]]
    if len(parts) != 3 or not all(parts):
        raise ImportError(f"not a ROS 2 message type name: {type_name!r}")
    module = importlib.import_module(f"{parts[0]}.{parts[1]}")
    return getattr(module, parts[2])


def is_hidden(topic: str) -> bool:
    """True for a hidden topic (a name token that starts with ``_``)."""
    return any(token.startswith("_") for token in topic.split("/"))


def _type_hash(infos: Sequence[Any]) -> str:
    for info in infos:
        text = str(getattr(info, "topic_type_hash", "") or "")
        if text.startswith("RIHS"):
            return text
    return ""


# --- the node ------------------------------------------------------------------------------

class Recorder(Node):
    """Records topics raw into one MCAP file + ``metadata.yaml`` (see the module docstring)."""

    def __init__(self, node_name: str = NODE_NAME, **kwargs: Any) -> None:
        super().__init__(node_name, **kwargs)
        self.declare_parameter("output", "")
        self.declare_parameter("topics", Parameter.Type.STRING_ARRAY)
        self.declare_parameter("exclude", Parameter.Type.STRING_ARRAY)
        self.declare_parameter("include_hidden", False)
        self.declare_parameter("discovery_period", 0.5)
        self.declare_parameter("flush_period", DEFAULT_FLUSH_PERIOD_S)
        self.declare_parameter("chunk_size", DEFAULT_CHUNK_SIZE)
        self.declare_parameter("compression", "zstd")
        self.declare_parameter("progress_topic", topics.JOINT_STATES)

        output = str(self.get_parameter("output").value) or datetime.now().strftime(
            "rosbag2_%Y_%m_%d-%H_%M_%S")
        self.output_dir = Path(output).expanduser().resolve()
        self.only_topics = {self._full_name(t) for t in self._string_array("topics") if t}
        self.exclude = [re.compile(p) for p in self._string_array("exclude") if p]
        self.include_hidden = bool(self.get_parameter("include_hidden").value)
        discovery_period = float(self.get_parameter("discovery_period").value)
        flush_period = float(self.get_parameter("flush_period").value)
        if discovery_period <= 0 or flush_period <= 0:
            raise ValueError("parameters discovery_period and flush_period must be > 0")

        if self.output_dir.exists() and (not self.output_dir.is_dir()
                                         or any(self.output_dir.iterdir())):
            raise FileExistsError(f"output {self.output_dir} exists and is not an empty directory")
        self.output_dir.mkdir(parents=True, exist_ok=True)
        self.bag = BagWriter(self.output_dir / f"{self.output_dir.name}_0.mcap",
                             chunk_size=int(self.get_parameter("chunk_size").value),
                             compression=str(self.get_parameter("compression").value))
        self._use_sim_time = bool(self.get_parameter("use_sim_time").value)
        self._recorded: dict[str, Any] = {}
        progress = str(self.get_parameter("progress_topic").value)
        self._progress_topic = self._full_name(progress) if progress else ""
        self._progress_name = self._full_name(topics.RECORDER_PROGRESS)
        self._progress_channel: int | None = None
        self._progress_ns = 0
        self._skipped: set[str] = set()
        self.announcer: ReadinessAnnouncer | None = None
        self._write_metadata()
        self.get_logger().info(f"recording to {self.output_dir}")
        self.create_timer(discovery_period, self.discover)
        self.create_timer(flush_period, self.flush)
        if self._progress_topic:
            self._progress_pub = self.create_publisher(
                ClockMsg, topics.RECORDER_PROGRESS, topics.recorder_progress_qos())
            self.create_timer(PROGRESS_PERIOD_S, self.publish_progress)
        self.discover()
        self.announcer = ReadinessAnnouncer(self, self._readiness)
        self.diagnostics = DiagnosticsPublisher(self, NODE_NAME, "recorder")
        self.diagnostics.start_periodic(self._periodic_status)

    def _periodic_status(self) -> tuple[int, str, dict[str, object]]:
        """The periodic /diagnostics status (DiagnosticsPublisher.start_periodic):
        (level, message, key values)."""
        messages = self.bag.stats.message_count
        return 0, f"recording {len(self._recorded)} topics", {
            "topics_recorded": len(self._recorded), "messages": messages,
            "output": str(self.output_dir)}

    def _string_array(self, name: str) -> list[str]:
        try:
            return [str(v) for v in (self.get_parameter(name).value or [])]
        except rclpy.exceptions.ParameterUninitializedException:
            return []

    def _full_name(self, topic: str) -> str:
        return topics.qualified(topic, self.get_namespace())

    def wanted(self, topic: str) -> bool:
        """True if ``topic`` passes the topic list, the namespace rule (module docstring), the
        exclude patterns and the hidden rule."""
        if self.only_topics and topic not in self.only_topics:
            return False
        ns = self.get_namespace()
        if (not self.only_topics and ns != "/" and not topic.startswith(ns + "/")
                and topic not in topics.ABSOLUTE_NAMES):
            return False
        if not self.include_hidden and is_hidden(topic) and topic not in self.only_topics:
            return False
        if topic == self._progress_name:
            return False   # the recorder's own bookkeeping (module docstring)
        return not any(p.fullmatch(topic) for p in self.exclude)

    @property
    def recorded_topics(self) -> list[str]:
        """The topics subscribed so far."""
        return sorted(self._recorded)

    def _readiness(self) -> str:
        """'' when every wanted cell topic with a publisher is subscribed, else which are not."""
        cell = [self._full_name(t) for t in CELL_TOPICS]
        waiting = [t for t in cell if self.wanted(t) and t not in self._recorded
                   and self.count_publishers(t) > 0]
        pending = [t for t in waiting if t not in self._skipped]
        unknown = [t for t in waiting if t in self._skipped]
        parts = []
        if pending:
            parts.append(f"not yet subscribed to {', '.join(pending)}")
        if unknown:
            parts.append(f"cannot record {', '.join(unknown)} (no Python message type)")
        return "; ".join(parts)

    def discover(self) -> None:
        """Subscribe to every new wanted topic that has at least one publisher (and say so on
        /cell/node_ready at once)."""
        subscribed = len(self._recorded)
        self._discover_topics()
        if self.announcer is not None and len(self._recorded) > subscribed:
            self.announcer.announce()

    def _discover_topics(self) -> None:
        for topic, types in self.get_topic_names_and_types():
            if topic in self._recorded or topic in self._skipped or not self.wanted(topic):
                continue
            infos = self.get_publishers_info_by_topic(topic)
            if not infos:
                continue  # only subscribers so far: no offered QoS to match yet
            type_name = types[0]
            if len(types) > 1:
                self.get_logger().warning(f"{topic} has several types {types}; using {type_name}")
            try:
                msg_class = import_message_class(type_name)
            except (ImportError, AttributeError) as exc:
                self.get_logger().error(
                    f"not recording {topic}: no Python type {type_name} ({exc})")
                self._skipped.add(topic)
                continue
            try:
                definition = message_definition(type_name)
            except (OSError, ValueError) as exc:
                self.get_logger().warning(f"{topic}: incomplete definition of {type_name}: {exc}")
                definition = ("", "")
            offered = [info.qos_profile for info in infos]
            channel = self.bag.add_topic(topic, type_name,
                                         [qos_spec_from_profile(q) for q in offered],
                                         _type_hash(infos), definition)
            qos = subscription_qos(offered)

            if topic == self._progress_topic:
                self._progress_channel = channel

            def callback(data: bytes, info: dict[str, Any], channel: int = channel) -> None:
                self._on_message(channel, data, info)

            self._recorded[topic] = self.create_subscription(
                msg_class, topic, callback, qos, raw=True)
            self.get_logger().info(
                f"subscribed to {topic} [{type_name}] ({qos.reliability.name.lower()}, "
                f"{qos.durability.name.lower()})")

    def _on_message(self, channel: int, data: bytes, info: dict[str, Any]) -> None:
        if self.bag.closed:
            return
        source = int(info.get("source_timestamp") or 0)
        if self._use_sim_time:
            received = self.get_clock().now().nanoseconds
        else:
            received = int(info.get("received_timestamp") or 0) or time.time_ns()
        if self.bag.write(channel, bytes(data), log_time=received,
                          publish_time=source or received):
            self._write_metadata()
        if channel == self._progress_channel:
            stamp = header_stamp_ns(data)
            if stamp is not None and stamp > self._progress_ns:
                self._progress_ns = stamp

    def publish_progress(self) -> None:
        """/recorder/progress: the stamp of the newest ``progress_topic`` message written."""
        sec, nanosec = divmod(self._progress_ns, 1_000_000_000)
        msg = ClockMsg()
        msg.clock.sec, msg.clock.nanosec = int(sec), int(nanosec)
        self._progress_pub.publish(msg)

    def flush(self) -> None:
        """Write the open chunk (if any) and then ``metadata.yaml`` matching it."""
        if self.bag.flush():
            self._write_metadata()

    def _write_metadata(self) -> None:
        write_metadata_yaml(self.output_dir, [self.bag.stats], list(self.bag.topics.values()))

    def close(self) -> None:
        """Finish the MCAP file (summary, footer) and write the final ``metadata.yaml``."""
        if self.bag.closed:
            return
        self.bag.close()
        self._write_metadata()
        text = (f"recorded {self.bag.stats.message_count} message(s) on "
                f"{len(self.bag.topics)} topic(s) in {self.bag.chunks_written} chunk(s) to "
                f"{self.bag.path}")
        if self.context.ok():
            self.get_logger().info(text)
        else:  # the context was shut down before the node was destroyed: /rosout is gone
            print(f"[{self.get_name()}] {text}", file=sys.stderr, flush=True)

    def stop_recording(self) -> None:
        """Destroy the topic subscriptions: no callback writes to the bag any more."""
        for sub in list(getattr(self, "_recorded", {}).values()):
            self.destroy_subscription(sub)

    def destroy_node(self) -> None:
        """Stop recording, close the bag, say STOPPING (once, if the context is up), destroy
        the node. Call it with the executor stopped (or not spinning this node)."""
        try:
            self.stop_recording()
        finally:
            if getattr(self, "bag", None) is not None:
                self.close()
        if getattr(self, "announcer", None) is not None:
            self.announcer.stopping()
        super().destroy_node()


# --- executable ------------------------------------------------------------------------------

def _add_options(parser: argparse.ArgumentParser) -> None:
    """The recorder's own options (they override its ROS parameters)."""
    parser.add_argument("-o", "--output", help="bag directory (default rosbag2_<timestamp>)")
    parser.add_argument("--topics", nargs="+", metavar="TOPIC",
                        help="record only these topics (default: all)")
    parser.add_argument("--exclude", nargs="+", metavar="REGEX",
                        help="do not record topics that fully match one of these patterns")
    parser.add_argument("--include-hidden", action="store_true", help="record hidden topics")
    parser.add_argument("--chunk-size", type=int, help=f"bytes (default {DEFAULT_CHUNK_SIZE})")
    parser.add_argument("--flush-period", type=float,
                        help=f"s (default {DEFAULT_FLUSH_PERIOD_S})")
    parser.add_argument("--discovery-period", type=float, help="s (default 0.5)")
    parser.add_argument("--compression", choices=["zstd", "lz4", "none"])


def _overrides(opts: argparse.Namespace) -> list[Parameter]:
    pairs = {"output": opts.output, "topics": opts.topics, "exclude": opts.exclude,
             "include_hidden": True if opts.include_hidden else None,
             "chunk_size": opts.chunk_size, "flush_period": opts.flush_period,
             "discovery_period": opts.discovery_period, "compression": opts.compression}
    return [Parameter(name, value=value) for name, value in pairs.items() if value is not None]


def main(args: Sequence[str] | None = None) -> int:
    """Run the recorder until SIGINT/SIGTERM; finish the bag; return the exit code."""
    argv = list(sys.argv if args is None else args)
    exit_now, opts = handle_node_cli("aostp_recorder", sys.modules[__name__], argv,
                                     add_options=_add_options)
    if exit_now is not None or opts is None:  # --help, --version, a bad option: no ROS
        return 2 if exit_now is None else exit_now
    stop = StopRequest()  # before rclpy.init: a signal during start-up is a clean stop too
    node: Recorder | None = None
    executor: SingleThreadedExecutor | None = None
    code = 0
    try:
        # No rclpy signal handlers (see the module docstring): SIGINT must not shut the
        # context down from rclpy's thread while this one still uses it.
        rclpy.init(args=argv, signal_handler_options=SignalHandlerOptions.NO)
        executor = SingleThreadedExecutor()
        node = Recorder(parameter_overrides=_overrides(opts))
        executor.add_node(node)
        while not stop.requested and executor.context.ok():
            executor.spin_once(timeout_sec=STOP_POLL_S)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except (FileExistsError, ValueError, OSError) as exc:
        print(f"aostp_recorder: error: {exc}", file=sys.stderr)
        code = 2
    finally:
        try:
            # 1. no callback runs any more; 2. unsubscribe, close the bag (pure Python),
            # STOPPING, destroy the node; 3. rclpy last.
            if executor is not None:
                executor.shutdown(timeout_sec=1.0)
            if node is not None:
                node.destroy_node()
        finally:
            rclpy.try_shutdown()
            stop.restore()
    return code


if __name__ == "__main__":
    sys.exit(main())
