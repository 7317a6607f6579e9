"""``aostp bag info|play|replay-check``: ``ros2 bag`` equivalents for the recorder's MCAP bags,
and a regression check of the planner on a recorded run.

- ``aostp bag info DIR|FILE``: files, size, duration, start/end, message count, and per topic
  its type, count and offered QoS; from the MCAP summary, or by scanning a file that has none
  (then it says ``no summary (recorder killed?)``).
- ``aostp bag play DIR|FILE [--rate R] [--topics T ...] [--loop] [--wait-subscribers N]``:
  republishes the recorded CDR bytes (no deserialization) with the original inter-message
  timing (log times) divided by ``R``, on publishers created with the recorded offered QoS
  (reliable/transient-local only if every recorded publisher was; see
  :func:`aostp_tools.recording.qos.playback_qos`).

- ``aostp bag replay-check RUN_DIR [--param NAME:=VALUE ...] [--json OUT]``: replays a
  recorded run's planner inputs into a fresh planner process (the recorded parameters, or
  changed ones) and compares its decisions per tag and stage with the recorded ones
  (:mod:`aostp_tools.replay_node`, :mod:`aostp_tools.replay_check`); exit 0 identical, 1
  differences, 2 unreadable run or bad option.

Exit codes: 0 ok; 1 runtime failure (e.g. ``--wait-subscribers`` timed out); 2 bad input
(missing path, not an MCAP file, bad option) with one line on stderr; 130 on Ctrl-C.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from pathlib import Path
from typing import Any, TextIO

from aostp_tools.recording.qos import parse_qos_profiles, playback_qos
from aostp_tools.recording.reader import (
    BagError,
    BagInfo,
    format_time_ns,
    iter_bag_messages,
    read_bag_info,
)
from aostp_tools.replay_check import DEFAULT_ABS_TOL, DEFAULT_REL_TOL


def _usage_error(message: str) -> Exception:
    try:
        from aostp_planner.cli.main import UsageError
    except ImportError:  # pragma: no cover - aostp_planner is a dependency
        return SystemExit(f"aostp: error: {message}")
    return UsageError(message)


def _size(n: int) -> str:
    size = float(n)
    for unit in ("B", "KiB", "MiB", "GiB"):
        if size < 1024 or unit == "GiB":
            return f"{size:.1f} {unit}" if unit != "B" else f"{n} B"
        size /= 1024
    return f"{n} B"  # unreachable


def format_info(info: BagInfo) -> str:
    """The text ``aostp bag info`` prints (layout after ``ros2 bag info``)."""
    label = 19
    lines = [
        f"{'Files:':<{label}}" + ("\n" + " " * label).join(str(f) for f in info.files),
        f"{'Bag size:':<{label}}{_size(info.size_bytes)}",
        f"{'Storage id:':<{label}}mcap (profile {info.profile or '?'}, {info.library or '?'})",
    ]
    if info.has_summary:
        lines.append(f"{'Summary:':<{label}}yes ({info.chunk_count} chunk(s))")
    else:
        tail = "" if info.complete else "; file ends in an incomplete record"
        lines.append(f"{'Summary:':<{label}}no summary (recorder killed?); scanned "
                     f"{info.chunk_count} complete chunk(s){tail}")
    lines.append(f"{'Duration:':<{label}}{info.duration_ns / 1e9:.9f}s")
    if info.message_count:
        lines.append(f"{'Start:':<{label}}{format_time_ns(info.start_ns)}")
        lines.append(f"{'End:':<{label}}{format_time_ns(info.end_ns)}")
    lines.append(f"{'Messages:':<{label}}{info.message_count}")
    topics = sorted(info.topics.values(), key=lambda t: t.name)
    width = max((len(t.name) for t in topics), default=0)
    type_width = max((len(t.type) for t in topics), default=0)
    rows = []
    for t in topics:
        profiles = parse_qos_profiles(t.offered_qos_profiles) if t.offered_qos_profiles else []
        qos = ", ".join(sorted({f"{p.reliability}/{p.durability}" for p in profiles})) or "-"
        rows.append(f"Topic: {t.name:<{width}} | Type: {t.type:<{type_width}} | "
                    f"Count: {t.message_count} | Serialization Format: {t.serialization_format}"
                    f" | QoS: {qos}")
    first = f"{'Topic information:':<{label}}"
    lines.append(first + ("\n" + " " * label).join(rows) if rows else first + "(none)")
    return "\n".join(lines)


def run_info(args: argparse.Namespace, stdout: TextIO | None = None) -> int:
    """``aostp bag info``: print the summary of a bag."""
    try:
        info = read_bag_info(args.path)
    except BagError as exc:
        raise _usage_error(f"bag info: {exc}") from None
    if getattr(args, "json", False):
        data = dataclasses.asdict(info)
        data["files"] = [str(f) for f in info.files]
        data["duration_ns"] = info.duration_ns
        print(json.dumps(data, default=str), file=stdout or sys.stdout)
    else:
        print(format_info(info), file=stdout or sys.stdout)
    return 0


def _playback(args: argparse.Namespace) -> int:
    import rclpy
    from rclpy.context import Context
    from rclpy.duration import Duration
    from rclpy.node import Node
    from rclpy.signals import SignalHandlerOptions

    from aostp_tools.recorder_node import import_message_class, qos_profile_from_spec

    info = read_bag_info(args.path)
    wanted = set(info.topics)
    if args.topics:
        requested = {t if t.startswith("/") else f"/{t}" for t in args.topics}
        missing = sorted(requested - wanted)
        if missing == sorted(requested):
            raise _usage_error(f"bag play: none of the topics {', '.join(missing)} is in the bag")
        for topic in missing:
            print(f"aostp bag play: warning: {topic} is not in the bag", file=sys.stderr)
        wanted &= requested
    context = Context()
    rclpy.init(context=context, signal_handler_options=SignalHandlerOptions.NO)
    node: Any = None
    try:
        node = Node("aostp_bag_player", context=context)
        publishers: dict[str, Any] = {}
        for name in sorted(wanted):
            topic = info.topics[name]
            try:
                msg_class = import_message_class(topic.type)
            except (ImportError, AttributeError):
                print(f"aostp bag play: warning: skipping {name}: no Python type {topic.type}",
                      file=sys.stderr)
                continue
            qos = qos_profile_from_spec(playback_qos(parse_qos_profiles(
                topic.offered_qos_profiles)))
            publishers[name] = node.create_publisher(msg_class, name, qos)
        if not publishers:
            raise _usage_error("bag play: no topic of the bag can be published")
        if args.wait_subscribers > 0:
            deadline = time.monotonic() + args.wait_timeout
            while sum(p.get_subscription_count() for p in publishers.values()) \
                    < args.wait_subscribers:
                if time.monotonic() > deadline:
                    print(f"aostp bag play: timed out after {args.wait_timeout:g} s waiting for "
                          f"{args.wait_subscribers} subscriber(s)", file=sys.stderr)
                    return 1
                time.sleep(0.02)
            time.sleep(0.2)  # let the subscribers' side of the match settle too
        print(f"aostp bag play: playing {info.message_count} message(s) on {len(publishers)} "
              f"topic(s) at rate {args.rate:g}", file=sys.stderr, flush=True)
        sent = 0
        while True:
            start_wall: float | None = None
            first_log = 0
            for message in iter_bag_messages(args.path, publishers):
                if start_wall is None:
                    start_wall, first_log = time.monotonic(), message.log_time
                target = start_wall + (message.log_time - first_log) / 1e9 / args.rate
                delay = target - time.monotonic()
                if delay > 0:
                    time.sleep(delay)
                publishers[message.topic].publish(message.data)
                sent += 1
            if not args.loop:
                break
        for pub in publishers.values():
            pub.wait_for_all_acked(Duration(seconds=1.0))
        print(f"aostp bag play: published {sent} message(s)", file=sys.stderr)
        return 0
    finally:
        if node is not None:
            node.destroy_node()
        context.try_shutdown()


def run_play(args: argparse.Namespace) -> int:
    """``aostp bag play``: republish a bag with its original timing."""
    if not args.rate > 0:
        raise _usage_error(f"bag play: --rate must be > 0, got {args.rate:g}")
    if args.wait_subscribers < 0 or args.wait_timeout <= 0:
        raise _usage_error("bag play: --wait-subscribers must be >= 0 and --wait-timeout > 0")
    try:
        return _playback(args)
    except BagError as exc:
        raise _usage_error(f"bag play: {exc}") from None


def run_replay_check(args: argparse.Namespace, stdout: TextIO | None = None) -> int:
    """``aostp bag replay-check``: replay a run into a fresh planner; compare the decisions."""
    from aostp_tools.replay_check import Tolerance, compare_decisions, format_table, summary_line
    from aostp_tools.replay_node import ReplayError, parse_param, replay

    out = stdout or sys.stdout
    try:
        overrides = [parse_param(p) for p in args.param or []]
        tol = Tolerance(args.abs_tol, args.rel_tol)
    except ValueError as exc:
        raise _usage_error(f"bag replay-check: {exc}") from None
    if not args.decision_timeout > 0:
        raise _usage_error("bag replay-check: --decision-timeout must be > 0")
    try:
        result = replay(Path(args.run_dir), overrides, decision_timeout_s=args.decision_timeout,
                        log=lambda text: print(text, file=sys.stderr, flush=True))
    except ReplayError as exc:
        raise _usage_error(f"bag replay-check: {exc}") from None
    for note in result.notes:
        print(f"aostp bag replay-check: note: {note}", file=sys.stderr)
    if result.timeouts:
        print(f"aostp bag replay-check: note: {len(result.timeouts)} decision(s) not made "
              f"within --decision-timeout {args.decision_timeout:g} s: "
              + ", ".join(f"{t}/{s}" for t, s in result.timeouts), file=sys.stderr)
    comparison = compare_decisions(result.recorded, result.replayed, tol)
    for line in format_table(comparison):
        print(line, file=out)
    print(summary_line(comparison, result.wall_s), file=out)
    if args.json:
        data = {"run_dir": str(args.run_dir), "planner_parameters": result.parameters,
                "overrides": dict(overrides), "abs_tol": tol.abs_tol, "rel_tol": tol.rel_tol,
                "wall_time_s": result.wall_s, "messages_published": result.messages_published,
                "messages_published_early": result.published_early,
                "recording_gaps": [dataclasses.asdict(g) for g in result.gaps],
                "timeouts": [{"tag": t, "stage": s} for t, s in result.timeouts],
                "planner_exit_code": result.planner_exit, "planner_log": str(result.planner_log),
                "notes": result.notes, **comparison.to_dict()}
        path = Path(args.json)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(data, indent=2) + "\n", encoding="utf-8")
    return 0 if comparison.identical else 1


def register(subparsers: Any) -> None:
    """Add ``aostp bag`` (entry point of the ``aostp.commands`` group)."""
    parser = subparsers.add_parser("bag", help="inspect and replay MCAP recordings",
                                   description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(title="bag commands", metavar="VERB")
    info = sub.add_parser("info", help="topics, types, counts, duration of a recording")
    info.add_argument("path", metavar="DIR|FILE", help="bag directory or .mcap file")
    info.add_argument("--json", action="store_true", help="print the summary as one JSON object")
    info.set_defaults(func=run_info)
    play = sub.add_parser("play", help="republish a recording with its original timing")
    play.add_argument("path", metavar="DIR|FILE", help="bag directory or .mcap file")
    play.add_argument("--rate", type=float, default=1.0, help="speed factor (default 1)")
    play.add_argument("--topics", nargs="+", metavar="TOPIC", help="only these topics")
    play.add_argument("--loop", action="store_true", help="play again and again (until Ctrl-C)")
    play.add_argument("--wait-subscribers", type=int, default=0, metavar="N",
                      help="before playing, wait until N subscribers (summed over the "
                           "played topics) are matched")
    play.add_argument("--wait-timeout", type=float, default=10.0, metavar="S",
                      help="give up waiting for subscribers after S s (exit 1; default 10)")
    play.set_defaults(func=run_play)
    check = sub.add_parser(
        "replay-check", help="replay a run's inputs into a fresh planner and compare its "
                             "decisions with the recorded ones (exit 0 identical, 1 differ)")
    check.add_argument("run_dir", metavar="RUN_DIR",
                       help="run directory of aostp cell --sim-time --record DIR")
    check.add_argument("--param", action="append", metavar="NAME:=VALUE",
                       help="override (or add) a planner parameter; repeatable")
    check.add_argument("--json", metavar="OUT", help="write the comparison as JSON here")
    check.add_argument("--abs-tol", type=float, default=DEFAULT_ABS_TOL,
                       help=f"absolute tolerance of compared numbers (default "
                            f"{DEFAULT_ABS_TOL:g})")
    check.add_argument("--rel-tol", type=float, default=DEFAULT_REL_TOL,
                       help=f"relative tolerance of compared numbers (default "
                            f"{DEFAULT_REL_TOL:g})")
    check.add_argument("--decision-timeout", type=float, default=30.0, metavar="S",
                       help="wall time to wait for each decision of the fresh planner "
                            "(default 30 s)")
    check.set_defaults(func=run_replay_check)
    parser.set_defaults(func=lambda _args: (parser.print_help(), 0)[1])

