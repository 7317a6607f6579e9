"""Starting and stopping the cell's node processes (no ROS imports)."""

from __future__ import annotations

import os

BOOTSTRAP_GUARD = "_ROS_WHEELS_BOOTSTRAP_COMPLETE"
"""Set by the ROS wheels' .pth hook after it re-exec'd Python with LD_LIBRARY_PATH."""


def child_env(extra: dict[str, str] | None = None) -> dict[str, str]:
    """Environment for a child Python process: ours, unbuffered, without the bootstrap guard.

    Dropping the guard lets the child's own .pth hook set its library path, so a child that
    runs another interpreter than ours still finds the ROS libraries.
    """
    env = dict(os.environ)
    env.pop(BOOTSTRAP_GUARD, None)
    env["PYTHONUNBUFFERED"] = "1"
    if extra:
        env.update(extra)
    return env
