"""``aostp smoke``: two nodes in separate OS processes exchange BaggageSourceMessages over DDS.

The listener process prints one line per message; this process forwards those lines, prints a
summary and stops both processes on every path out (success, failure, timeout, Ctrl-C).
"""

from __future__ import annotations

import argparse
import os
import queue
import re
import signal
import subprocess
import sys
import threading
import time
from types import FrameType
from typing import Any

from baggage_cell_sim.processes import child_env, stop_process

_RECEIVED = re.compile(r"^listener\[\d+\] received \d+/\d+: ")
"""A line of the listener node that reports one received message."""


class _Terminated(Exception):
    """SIGTERM arrived; unwind through the ``finally`` that stops the children."""


def register(subparsers: Any) -> None:
    """Add the ``smoke`` subcommand to the ``aostp`` command."""
    parser = subparsers.add_parser(
        "smoke",
        help="smoke demo: two node processes exchange aostp_msgs/BaggageSourceMessage",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--count", type=int, default=5, help="messages to exchange (default 5)")
    parser.add_argument("--period", type=float, default=0.2, help="publish period, s")
    parser.add_argument("--timeout", type=float, default=60.0, help="give up after this, s")
    parser.set_defaults(func=run)


def _node_command(module: str, count: int, period_s: float | None = None) -> list[str]:
    cmd = [sys.executable, "-m", module, "--ros-args", "-p", f"count:={count}"]
    if period_s is not None:
        cmd += ["-p", f"period_s:={period_s}"]
    return cmd


def _forward_lines(stream: Any, lines: queue.Queue[str | None]) -> None:
    for line in stream:
        lines.put(line.rstrip("\n"))
    lines.put(None)


def run(args: argparse.Namespace) -> int:
    """Run the demo; 0 if every message arrived in time."""
    from aostp_planner.cli.main import UsageError

    if args.count < 1 or args.period <= 0 or args.timeout <= 0:
        raise UsageError("--count must be >= 1, --period and --timeout > 0")
    domain = os.environ.get("ROS_DOMAIN_ID", "0")
    print(f"smoke demo: {args.count} BaggageSourceMessage(s) on /cell/bsm, "
          f"ROS_DOMAIN_ID={domain}, two processes", flush=True)
    previous_term = signal.signal(signal.SIGTERM, _raise_terminated)
    env = child_env()
    procs: list[subprocess.Popen[str]] = []
    received = 0
    start = time.monotonic()
    try:
        listener = subprocess.Popen(
            _node_command("baggage_cell_sim.smoke_bsm_listener", args.count),
            stdout=subprocess.PIPE, text=True, env=env,
        )
        procs.append(listener)
        publisher = subprocess.Popen(
            _node_command("baggage_cell_sim.smoke_bsm_publisher", args.count, args.period),
            env=env,
        )
        procs.append(publisher)
        print(f"smoke demo: listener pid {listener.pid}, publisher pid {publisher.pid}",
              flush=True)
        lines: queue.Queue[str | None] = queue.Queue()
        threading.Thread(target=_forward_lines, args=(listener.stdout, lines), daemon=True).start()
        deadline = start + args.timeout
        while True:
            try:
                line = lines.get(timeout=max(0.0, deadline - time.monotonic()))
            except queue.Empty:
                print(f"smoke demo: FAILED, timed out after {args.timeout:g} s with "
                      f"{received}/{args.count} message(s)", flush=True)
                return 1
            if line is None:
                break
            print(line, flush=True)
            received += bool(_RECEIVED.search(line))
        listener_rc = listener.wait()
        publisher_rc = publisher.wait(timeout=max(1.0, deadline - time.monotonic()))
    except KeyboardInterrupt:
        print("smoke demo: interrupted, stopping the nodes", flush=True)
        return 130
    except _Terminated:
        return 143
    except subprocess.TimeoutExpired:
        print("smoke demo: FAILED, the publisher did not finish", flush=True)
        return 1
    finally:
        for proc in reversed(procs):
            stop_process(proc)
        signal.signal(signal.SIGTERM, previous_term)
    elapsed = time.monotonic() - start
    ok = listener_rc == 0 and publisher_rc == 0 and received == args.count
    verdict = "OK" if ok else "FAILED"
    print(f"smoke demo: {verdict}, {received}/{args.count} message(s) received over DDS "
          f"in {elapsed:.1f} s (listener rc {listener_rc}, publisher rc {publisher_rc})",
          flush=True)
    return 0 if ok else 1


def _raise_terminated(signum: int, frame: FrameType | None) -> None:
    raise _Terminated
