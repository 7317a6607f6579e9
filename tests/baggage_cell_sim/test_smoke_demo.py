"""The smoke demo and the ``aostp`` dispatcher, run as a user would run them."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

from ros_fixtures import child_env

from baggage_cell_sim.smoke_data import demo_bag, raw_bsm

AOSTP = [str(Path(sys.executable).parent / "aostp")]  # the console script, as a user runs it


def _aostp(*args: str, timeout: float = 60.0) -> subprocess.CompletedProcess[str]:
    return subprocess.run([*AOSTP, *args], env=child_env(), capture_output=True, text=True,
                          timeout=timeout)


def _gone(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    return Path(f"/proc/{pid}/stat").read_text().split()[2] == "Z"


def test_smoke_exchanges_every_message() -> None:
    result = _aostp("smoke", "--count", "3", "--period", "0.05")
    assert result.returncode == 0, result.stdout + result.stderr
    lines = result.stdout.splitlines()
    assert len([line for line in lines if re.search(r"\] received \d/3: tag ", line)]) == 3
    assert re.match(r"smoke demo: OK, 3/3 message\(s\) received over DDS", lines[-1])


def test_no_command_prints_help() -> None:
    result = _aostp()
    assert result.returncode == 0
    assert "smoke" in result.stdout and "usage: aostp" in result.stdout


def test_usage_error_is_one_line_and_exit_2() -> None:
    result = _aostp("smoke", "--count", "0")
    assert result.returncode == 2
    assert result.stderr.strip().splitlines() == [
        "aostp: error: --count must be >= 1, --period and --timeout > 0"
    ]


def test_ctrl_c_leaves_no_orphans() -> None:
    proc = subprocess.Popen([*AOSTP, "smoke", "--count", "1000", "--period", "0.1"],
                            env=child_env(), stdout=subprocess.PIPE, text=True)
    pids: list[int] = []
    try:
        for line in proc.stdout:
            if m := re.search(r"listener pid (\d+), publisher pid (\d+)", line):
                pids = [int(m[1]), int(m[2])]
            if " received 1/" in line:
                break
        assert len(pids) == 2
        proc.send_signal(signal.SIGINT)
        proc.communicate(timeout=20)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 130
    deadline = time.monotonic() + 5
    while not all(_gone(pid) for pid in pids) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert all(_gone(pid) for pid in pids)


def test_demo_bsm_text() -> None:
    bag = demo_bag(0)
    text = raw_bsm(bag)
    assert text.splitlines()[0] == "BSM" and text.splitlines()[-1] == "ENDBSM"
    assert f".N/{bag.tag_number}001" in text and len(bag.tag_number) == 10
    assert not demo_bag(2).weight_known and ".W/" not in raw_bsm(demo_bag(2))
