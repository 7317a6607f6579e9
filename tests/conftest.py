"""Session-wide test isolation: one random DDS domain per run, localhost-only discovery.

The variables are set at import time, before any test module imports rclpy, and are inherited
by every node process a test starts.
"""

from __future__ import annotations

import os
import random

if not os.environ.get("ROS_DOMAIN_ID"):
    os.environ["ROS_DOMAIN_ID"] = str(random.randint(1, 200))
os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"

from ros_fixtures import make_node, ros_context, ros_executor  # noqa: E402, F401


def pytest_report_header() -> str:
    """Show the DDS scope of this run in pytest's header."""
    return (f"ROS_DOMAIN_ID={os.environ['ROS_DOMAIN_ID']} "
            f"ROS_AUTOMATIC_DISCOVERY_RANGE={os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE']}")
