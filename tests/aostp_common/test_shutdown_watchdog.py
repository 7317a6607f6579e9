"""The shutdown watchdog of aostp_common.node_params: a teardown that hangs is reported with its
stacks and ended by SIGALRM, which the launcher counts as a teardown hang, not a dead node."""

from __future__ import annotations

import signal
import subprocess
import sys
import textwrap
from types import SimpleNamespace

from aostp_common.node_params import TEARDOWN_HUNG_SIGNAL

HANG = textwrap.dedent("""
    import time
    from aostp_common.node_params import arm_shutdown_watchdog
    arm_shutdown_watchdog(1.0)
    time.sleep(30)            # stands in for a DDS entity deletion that never returns
    """)
DONE = textwrap.dedent("""
    import time
    from aostp_common.node_params import arm_shutdown_watchdog, disarm_shutdown_watchdog
    arm_shutdown_watchdog(1.0)
    disarm_shutdown_watchdog()
    time.sleep(3)             # past the alarm: it was cancelled
    """)


def test_a_hung_teardown_dumps_stacks_and_ends_by_sigalrm() -> None:
    proc = subprocess.run([sys.executable, "-c", HANG], capture_output=True, text=True,
                          timeout=20)
    assert proc.returncode == -TEARDOWN_HUNG_SIGNAL == -signal.SIGALRM
    assert "Timeout (0:00:01)!" in proc.stderr
    assert '"<string>", line 5' in proc.stderr        # where it hung


def test_a_finished_teardown_disarms_both() -> None:
    proc = subprocess.run([sys.executable, "-c", DONE], capture_output=True, text=True,
                          timeout=20)
    assert proc.returncode == 0, proc.stderr
    assert "Timeout" not in proc.stderr


def test_launcher_counts_a_teardown_hang_apart_from_a_death() -> None:
    from aostp_tools.launcher import CellLauncher

    def child(role: str, rc: int) -> SimpleNamespace:
        return SimpleNamespace(role=role, killed=False, proc=SimpleNamespace(returncode=rc))

    launcher = CellLauncher.__new__(CellLauncher)        # only the shutdown bookkeeping
    launcher.died, launcher.teardown_hangs = [], []
    launcher.children = [child("checkin", -signal.SIGALRM), child("recorder", -signal.SIGALRM),
                         child("planner", 0), child("vision", 1)]
    launcher._tail = lambda c: ""
    launcher._check_shutdown_codes()
    assert launcher.teardown_hangs == ["checkin"]
    assert launcher.died == ["recorder", "vision"]   # the recorder's bag may be incomplete
