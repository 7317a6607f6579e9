"""``aostp topic list|echo|hz``: minimal ``ros2 topic`` equivalents (no ros2cli on PyPI).

- ``aostp topic list [-t] [--spin-time S]``: the topics of the graph (with types for ``-t``),
  after letting discovery run for S s (no daemon here, so every call discovers afresh).
- ``aostp topic echo TOPIC [--once] [--count N] [--timeout S]``: the type is found by graph
  introspection, the message class imported with importlib (any type, incl. ``aostp_msgs``),
  each message printed as YAML-like text followed by ``---``.
- ``aostp topic hz TOPIC [--window N] [--timeout S]``: the average rate over the last N
  messages and the min/max/std dev of their intervals, once per second; timestamps are the
  DDS reception times, the subscription is raw (no deserialization).

QoS: ``echo`` and ``hz`` subscribe with the QoS adapted to the publishers' offered QoS (so
latched transient-local data is shown, and best-effort publishers are matched).
Exit codes: 0 ok; 1 nothing received before ``--timeout``; 2 bad input; 130 on Ctrl-C.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from collections import deque
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any, TextIO

import yaml


def _usage_error(message: str) -> Exception:
    from aostp_planner.cli.main import UsageError

    return UsageError(message)


# --- YAML-like message text ------------------------------------------------------------------

def _scalar(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        if math.isnan(value):
            return ".nan"
        if math.isinf(value):
            return ".inf" if value > 0 else "-.inf"
        return repr(value)
    if isinstance(value, int):
        return str(value)
    if isinstance(value, bytes):
        return "[" + ", ".join(str(b) for b in value) + "]"
    text = yaml.safe_dump(value, default_flow_style=True, width=1 << 30, allow_unicode=True)
    return text.removesuffix("\n...\n").removesuffix("\n")


def _is_message(value: Any) -> bool:
    return hasattr(value, "get_fields_and_field_types")


def _as_list(value: Any) -> list[Any] | None:
    if isinstance(value, (list, tuple)):
        return list(value)
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):
        out = value.tolist()
        return out if isinstance(out, list) else None
    if type(value).__name__ == "array":  # array.array of a sequence field
        return list(value)
    return None


def message_to_yaml(msg: Any, indent: int = 0) -> str:
    """``msg`` (any rosidl Python message) as ``ros2 topic echo``-style YAML lines."""
    pad = " " * indent
    lines: list[str] = []
    for name in msg.get_fields_and_field_types():
        value = getattr(msg, name)
        if _is_message(value):
            lines.append(f"{pad}{name}:")
            lines.append(message_to_yaml(value, indent + 2))
            continue
        items = _as_list(value)
        if items is None:
            lines.append(f"{pad}{name}: {_scalar(value)}")
        elif not items:
            lines.append(f"{pad}{name}: []")
        elif _is_message(items[0]):
            lines.append(f"{pad}{name}:")
            for item in items:
                body = message_to_yaml(item, indent + 2).splitlines()
                body[0] = f"{pad}- {body[0][len(pad) + 2:]}"
                lines.extend(body)
        else:
            lines.append(f"{pad}{name}:")
            lines.extend(f"{pad}- {_scalar(item)}" for item in items)
    return "\n".join(line for line in lines if line)


# --- rclpy session helpers ---------------------------------------------------------------

@contextmanager
def _session(name: str) -> Iterator[Any]:
    """A node on a private context (no rclpy signal handlers: Ctrl-C is KeyboardInterrupt)."""
    import rclpy
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node
    from rclpy.signals import SignalHandlerOptions

    context = Context()
    rclpy.init(context=context, signal_handler_options=SignalHandlerOptions.NO)
    node = None
    executor = None
    try:
        node = Node(name, context=context, start_parameter_services=False)
        executor = SingleThreadedExecutor(context=context)
        executor.add_node(node)
        yield node, executor
    finally:
        if executor is not None:
            executor.shutdown(timeout_sec=1.0)
        if node is not None:
            node.destroy_node()
        context.try_shutdown()


def _full(topic: str) -> str:
    return topic if topic.startswith("/") else f"/{topic}"


def wait_for_topic(node: Any, topic: str, timeout_s: float) -> tuple[str, list[Any]] | None:
    """(type name, publisher infos) of ``topic`` once it has a publisher, or None at timeout."""
    deadline = time.monotonic() + timeout_s
    while True:
        types = dict(node.get_topic_names_and_types()).get(topic)
        if types:
            infos = node.get_publishers_info_by_topic(topic)
            if infos:
                return types[0], infos
        if time.monotonic() >= deadline:
            return None
        time.sleep(0.05)


# --- commands ------------------------------------------------------------------------------

def run_list(args: argparse.Namespace, stdout: TextIO | None = None) -> int:
    """``aostp topic list``."""
    out = stdout or sys.stdout
    if args.spin_time < 0:
        raise _usage_error("topic list: --spin-time must be >= 0")
    with _session("aostp_topic_list") as (node, _executor):
        time.sleep(args.spin_time)
        others = sorted(node.get_topic_names_and_types())
    if getattr(args, "json", False):
        print(json.dumps([{"topic": t, "types": list(ty)} for t, ty in others]), file=out)
        return 0
    for topic, types in others:
        print(f"{topic} [{', '.join(types)}]" if args.show_types else topic, file=out)
    return 0


def _resolve(node: Any, topic: str, timeout_s: float, verb: str) -> tuple[type, Any]:
    from aostp_tools.recorder_node import import_message_class, subscription_qos

    found = wait_for_topic(node, topic, timeout_s)
    if found is None:
        raise TimeoutError(f"topic {verb}: no publisher on {topic} within {timeout_s:g} s")
    type_name, infos = found
    try:
        msg_class = import_message_class(type_name)
    except (ImportError, AttributeError) as exc:
        raise _usage_error(f"topic {verb}: cannot import {type_name} for {topic}: {exc}") from None
    return msg_class, subscription_qos([i.qos_profile for i in infos], depth=100)


def run_echo(args: argparse.Namespace, stdout: TextIO | None = None) -> int:
    """``aostp topic echo``: print messages of a topic."""
    out = stdout or sys.stdout
    count = 1 if args.once else args.count
    if count is not None and count < 1:
        raise _usage_error("topic echo: --count must be >= 1")
    timeout = args.timeout if args.timeout is not None else math.inf
    if timeout <= 0:
        raise _usage_error("topic echo: --timeout must be > 0")
    topic = _full(args.topic)
    received = 0
    deadline = time.monotonic() + timeout
    with _session("aostp_topic_echo") as (node, executor):
        try:
            msg_class, qos = _resolve(node, topic, timeout, "echo")
        except TimeoutError as exc:
            print(f"aostp {exc}", file=sys.stderr)
            return 1

        def callback(msg: Any) -> None:
            nonlocal received
            if count is not None and received >= count:
                return
            received += 1
            print(message_to_yaml(msg), file=out)
            print("---", file=out, flush=True)

        node.create_subscription(msg_class, topic, callback, qos)
        while (count is None or received < count) and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=min(0.1, max(0.0, deadline - time.monotonic())))
    if count is not None and received < count:
        print(f"aostp topic echo: {received}/{count} message(s) on {topic} within {timeout:g} s",
              file=sys.stderr)
        return 1
    return 0


class RateMeter:
    """Rate statistics over the last ``window`` arrival times (ns), i.e. messages."""

    def __init__(self, window: int) -> None:
        self.stamps: deque[int] = deque(maxlen=max(2, window))
        self.total = 0

    def add(self, stamp_ns: int) -> None:
        """Record one arrival."""
        self.stamps.append(stamp_ns)
        self.total += 1

    def stats(self) -> tuple[float, float, float, float, int] | None:
        """(rate Hz, min s, max s, std dev s, messages in the window) or None (< 2 messages)."""
        stamps = list(self.stamps)
        if len(stamps) < 2:
            return None
        intervals = [(b - a) / 1e9 for a, b in zip(stamps, stamps[1:], strict=False)]
        mean = sum(intervals) / len(intervals)
        if mean <= 0:
            return None
        std = math.sqrt(sum((x - mean) ** 2 for x in intervals) / len(intervals))
        return 1.0 / mean, min(intervals), max(intervals), std, len(stamps)


def _print_rate(meter: RateMeter, out: TextIO) -> None:
    stats = meter.stats()
    if stats is None:
        return
    rate, lo, hi, std, window = stats
    print(f"average rate: {rate:.3f}\n\tmin: {lo:.3f}s max: {hi:.3f}s std dev: {std:.5f}s "
          f"window: {window}", file=out, flush=True)


def run_hz(args: argparse.Namespace, stdout: TextIO | None = None) -> int:
    """``aostp topic hz``: measure the publishing rate of a topic."""
    out = stdout or sys.stdout
    if args.window < 2:
        raise _usage_error("topic hz: --window must be >= 2")
    timeout = args.timeout if args.timeout is not None else math.inf
    if timeout <= 0:
        raise _usage_error("topic hz: --timeout must be > 0")
    topic = _full(args.topic)
    meter = RateMeter(args.window)
    deadline = time.monotonic() + timeout
    with _session("aostp_topic_hz") as (node, executor):
        try:
            msg_class, qos = _resolve(node, topic, timeout, "hz")
        except TimeoutError as exc:
            print(f"aostp {exc}", file=sys.stderr)
            return 1

        def callback(_data: bytes, info: dict[str, Any]) -> None:
            meter.add(int(info.get("received_timestamp") or 0) or time.time_ns())

        node.create_subscription(msg_class, topic, callback, qos, raw=True)
        next_report = time.monotonic() + 1.0
        try:
            while time.monotonic() < deadline:
                executor.spin_once(timeout_sec=0.05)
                if time.monotonic() >= next_report:
                    _print_rate(meter, out)
                    next_report += 1.0
        except KeyboardInterrupt:
            _print_rate(meter, out)
            raise
    _print_rate(meter, out)
    if meter.stats() is None:
        print(f"aostp topic hz: fewer than 2 messages on {topic} within {timeout:g} s",
              file=sys.stderr)
        return 1
    return 0


def register(subparsers: Any) -> None:
    """Add ``aostp topic`` (entry point of the ``aostp.commands`` group)."""
    parser = subparsers.add_parser("topic", help="list, echo and measure topics",
                                   description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(title="topic commands", metavar="VERB")
    lst = sub.add_parser("list", help="the topics of the ROS graph")
    lst.add_argument("-t", "--show-types", action="store_true", help="also print the types")
    lst.add_argument("--spin-time", type=float, default=2.0, metavar="S",
                     help="let discovery run for S s before listing (default 2)")
    lst.add_argument("--json", action="store_true", help="one JSON list of {topic, types}")
    lst.set_defaults(func=run_list)
    echo = sub.add_parser("echo", help="print the messages of a topic")
    echo.add_argument("topic")
    echo.add_argument("--once", action="store_true", help="print one message and exit")
    echo.add_argument("--count", type=int, metavar="N", help="print N messages and exit")
    echo.add_argument("--timeout", type=float, metavar="S",
                      help="give up after S s (exit 1 if fewer messages than asked)")
    echo.set_defaults(func=run_echo)
    hz = sub.add_parser("hz", help="measure the rate of a topic")
    hz.add_argument("topic")
    hz.add_argument("--window", type=int, default=10000, metavar="N",
                    help="number of messages the statistics cover (default 10000)")
    hz.add_argument("--timeout", type=float, metavar="S",
                    help="measure for S s, print the result and exit (default: until Ctrl-C)")
    hz.set_defaults(func=run_hz)
    parser.set_defaults(func=lambda _args: (parser.print_help(), 0)[1])
