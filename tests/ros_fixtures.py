"""Reusable rclpy fixtures and helpers for tests (imported by tests/conftest.py).

Follows the pitfalls of the PyPI rclpy: one ``Context`` per test with an explicit domain,
``spin_once`` loops up to a deadline (never ``spin_until_future_complete`` in a loop), and
teardown in the order executor -> nodes -> context.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import TYPE_CHECKING

import pytest

if TYPE_CHECKING:
    from rclpy.context import Context
    from rclpy.executors import Executor
    from rclpy.node import Node

TESTS_DIR = Path(__file__).resolve().parent


@pytest.fixture
def ros_context() -> Iterator[Context]:
    """A fresh, initialised rclpy context on this run's ``ROS_DOMAIN_ID``."""
    import rclpy
    from rclpy.context import Context

    context = Context()
    rclpy.init(context=context, domain_id=int(os.environ["ROS_DOMAIN_ID"]))
    try:
        yield context
    finally:
        context.try_shutdown()


@pytest.fixture
def ros_executor(ros_context: Context) -> Iterator[Executor]:
    """A ``SingleThreadedExecutor`` on ``ros_context``; shut down after the test."""
    from rclpy.executors import SingleThreadedExecutor

    executor = SingleThreadedExecutor(context=ros_context)
    try:
        yield executor
    finally:
        executor.shutdown(timeout_sec=1.0)


@pytest.fixture
def make_node(ros_context: Context, ros_executor: Executor) -> Iterator[Callable[[str], Node]]:
    """Factory ``make_node(name)``: a node on ``ros_context``, added to ``ros_executor``."""
    from rclpy.node import Node

    nodes: list[Node] = []

    def factory(name: str) -> Node:
        node = Node(name, context=ros_context)
        ros_executor.add_node(node)
        nodes.append(node)
        return node

    try:
        yield factory
    finally:
        ros_executor.shutdown(timeout_sec=1.0)
        for node in nodes:
            node.destroy_node()


def spin_until(executor: Executor, predicate: Callable[[], bool], timeout_s: float) -> bool:
    """Spin ``executor`` with ``spin_once`` until ``predicate()`` or ``timeout_s``; its value."""
    deadline = time.monotonic() + timeout_s
    while not predicate():
        remaining = deadline - time.monotonic()
        if remaining <= 0:
            return predicate()
        executor.spin_once(timeout_sec=min(0.05, remaining))
    return True


def child_env() -> dict[str, str]:
    """Environment for a helper process: ours (same DDS scope), tests/ importable, unbuffered.

    The ROS wheels' bootstrap guard is dropped so the child's .pth hook sets its library path.
    """
    env = dict(os.environ)
    env.pop("_ROS_WHEELS_BOOTSTRAP_COMPLETE", None)
    env["PYTHONUNBUFFERED"] = "1"
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(TESTS_DIR), env.get("PYTHONPATH")]))
    return env


def start_helper(script: Path, *args: str) -> subprocess.Popen[str]:
    """Start ``script`` with this interpreter (the venv's) as a separate OS process."""
    return subprocess.Popen(
        [sys.executable, str(script), *args],
        env=child_env(),
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def finish_helper(proc: subprocess.Popen[str], grace_s: float = 10.0) -> tuple[int, str, str]:
    """Let ``proc`` finish (SIGINT if it is still running, SIGKILL after ``grace_s``).

    Returns (exit code, stdout, stderr); reads the pipes while waiting, so it cannot deadlock.
    """
    import signal

    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
    try:
        out, err = proc.communicate(timeout=grace_s)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, err = proc.communicate()
    return proc.returncode, out or "", err or ""


def node_ready_log(probe: Node, node_name: str) -> Callable[[], list]:
    """Subscribe ``probe`` to /cell/node_ready; returns a function giving the NodeReady
    messages of ``node_name`` heard so far (oldest first)."""
    from aostp_common import topics
    from aostp_msgs.msg import NodeReady

    heard: list = []
    probe.create_subscription(NodeReady, topics.NODE_READY, heard.append,
                              topics.node_ready_reader_qos())
    return lambda: [m for m in heard if m.node_name == node_name]
