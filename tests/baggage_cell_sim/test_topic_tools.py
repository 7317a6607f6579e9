"""``aostp topic list|echo|hz`` against publishers of the test, over real DDS.

The publishers run on an in-process executor spun by a background thread; the three tools run
concurrently as separate processes (the ``aostp`` console script), so the module takes about
as long as the slowest of them.
"""

from __future__ import annotations

import re
import subprocess
import sys
import threading
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest
from ros_fixtures import child_env

AOSTP = str(Path(sys.executable).parent / "aostp")
CYCLE_TOPIC = "/probe/topic_cycle_report"
FAST_TOPIC = "/probe/topic_fast"
LATCHED_TOPIC = "/probe/topic_latched"
TAG = "0220123456"




@pytest.fixture
def publishers(make_node: Callable[[str], Any], ros_executor: Any) -> Iterator[None]:
    """CycleReport at 5 Hz, a 50 Hz JointState stream and a latched String, spun in a thread."""
    from rclpy.qos import DurabilityPolicy, QoSProfile
    from sensor_msgs.msg import JointState
    from std_msgs.msg import String

    from aostp_msgs.msg import CycleReport

    node = make_node("topic_tools_probe")
    cycle_pub = node.create_publisher(CycleReport, CYCLE_TOPIC, 10)
    fast_pub = node.create_publisher(JointState, FAST_TOPIC, 10)
    latched = node.create_publisher(String, LATCHED_TOPIC, QoSProfile(
        depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL))
    latched.publish(String(data="latched hello"))
    report = CycleReport(tag_number=TAG, scenario=5, true_mass_kg=7.25)
    report.control_effort = [1.5, 2.5, 3.5]
    report.anomalies = ["none: just a test"]
    joint = JointState(name=["j1", "j2", "j3"], position=[0.0, 1.0, 2.0])
    node.create_timer(0.2, lambda: cycle_pub.publish(report))
    node.create_timer(0.02, lambda: fast_pub.publish(joint))
    stop = threading.Event()

    def spin() -> None:
        while not stop.is_set():
            ros_executor.spin_once(timeout_sec=0.01)

    thread = threading.Thread(target=spin, name="probe-spin")
    thread.start()
    try:
        yield
    finally:
        stop.set()
        thread.join(timeout=5)


def _start(procs: list[subprocess.Popen[str]], *args: str) -> subprocess.Popen[str]:
    proc = subprocess.Popen([AOSTP, "topic", *args], env=child_env(), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    procs.append(proc)
    return proc


def test_list_echo_hz(publishers: None, procs: list[subprocess.Popen[str]]) -> None:
    lst = _start(procs, "list", "-t", "--spin-time", "3")
    echo = _start(procs, "echo", CYCLE_TOPIC, "--once", "--timeout", "15")
    latched = _start(procs, "echo", LATCHED_TOPIC, "--count", "1", "--timeout", "15")
    hz = _start(procs, "hz", FAST_TOPIC, "--window", "100", "--timeout", "6")
    results = {}
    for name, proc in (("list", lst), ("echo", echo), ("latched", latched), ("hz", hz)):
        out, err = proc.communicate(timeout=30)
        assert proc.returncode == 0, f"{name}: {err}"
        results[name] = out

    assert f"{CYCLE_TOPIC} [aostp_msgs/msg/CycleReport]" in results["list"].splitlines()
    assert f"{FAST_TOPIC} [sensor_msgs/msg/JointState]" in results["list"].splitlines()

    text = results["echo"]
    assert text.rstrip().endswith("---") and text.count("---") == 1
    assert f"tag_number: '{TAG}'" in text
    assert "scenario: 5" in text and "true_mass_kg: 7.25" in text
    assert "control_effort:\n- 1.5\n- 2.5\n- 3.5" in text
    assert "anomalies:\n- 'none: just a test'" in text
    assert "header:\n  stamp:\n    sec: 0\n    nanosec: 0\n  frame_id: ''" in text
    assert "data: latched hello" in results["latched"]

    rates = [float(m) for m in re.findall(r"average rate: ([0-9.]+)", results["hz"])]
    assert rates, results["hz"]
    assert rates[-1] == pytest.approx(50.0, rel=0.10), results["hz"]
    window = re.findall(r"window: (\d+)", results["hz"])[-1]
    assert int(window) == 100


def test_echo_times_out_without_publisher(ros_context: Any) -> None:
    result = subprocess.run([AOSTP, "topic", "echo", "/probe/nobody", "--once", "--timeout",
                             "1"], env=child_env(), capture_output=True, text=True, timeout=30)
    assert result.returncode == 1
    assert "no publisher on /probe/nobody" in result.stderr
