"""Session-wide test isolation: one random DDS domain per run, localhost-only discovery.

The variables are set at import time, before any test module imports rclpy, and are inherited
by every node process a test starts.
"""

from __future__ import annotations

import os
import random
import subprocess
from collections.abc import Iterator

import pytest

if not os.environ.get("ROS_DOMAIN_ID"):
    os.environ["ROS_DOMAIN_ID"] = str(random.randint(1, 200))
os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"

from ros_fixtures import make_node, ros_context, ros_executor  # noqa: E402, F401


def pytest_report_header() -> str:
    """Show the DDS scope of this run in pytest's header."""
    return (f"ROS_DOMAIN_ID={os.environ['ROS_DOMAIN_ID']} "
            f"ROS_AUTOMATIC_DISCOVERY_RANGE={os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE']}")


@pytest.fixture
def procs() -> Iterator[list[subprocess.Popen[str]]]:
    """Processes started by a test; any still running at teardown is killed (no orphans)."""
    started: list[subprocess.Popen[str]] = []
    yield started
    for proc in started:
        if proc.poll() is None:
            proc.kill()
        try:
            proc.communicate(timeout=5)
        except (subprocess.TimeoutExpired, ValueError):
            pass
