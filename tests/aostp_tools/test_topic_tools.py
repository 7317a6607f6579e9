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
import time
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
def publishers(make_node: Callable[[str], Any], ros_executor: Any) -> Iterator[list[float]]:
    """CycleReport at 5 Hz, a 50 Hz JointState stream and a latched String, spun in a thread.

    Yields the list of the (monotonic) times at which the JointState messages were published:
    a loaded machine publishes them less regularly or less often than 50 Hz, and ``hz`` must
    report the rate actually published, not the nominal one.
    """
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
    fast_sent: list[float] = []

    def publish_fast() -> None:
        fast_sent.append(time.monotonic())
        fast_pub.publish(joint)

    node.create_timer(0.02, publish_fast)
    stop = threading.Event()

    def spin() -> None:
        while not stop.is_set():
            ros_executor.spin_once(timeout_sec=0.01)

    thread = threading.Thread(target=spin, name="probe-spin")
    thread.start()
    try:
        yield fast_sent
    finally:
        stop.set()
        thread.join(timeout=5)


def _start(procs: list[subprocess.Popen[str]], *args: str) -> subprocess.Popen[str]:
    proc = subprocess.Popen([AOSTP, "topic", *args], env=child_env(), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    procs.append(proc)
    return proc


HZ_WINDOW = 100
HZ_TOLERANCE = 0.15
"""Relative tolerance of ``hz``'s rate against the published one. ``hz`` times the reception,
this test the publication; they differ by the delivery latency of the window's first and last
message: over a 100-message window (about 2 s at 50 Hz) 15 % allows a 0.3 s difference, e.g. a
receiving process not scheduled for that long. A rate off by a factor still fails."""


def _published_rates(sent: list[float], window: int, start: float, end: float) -> list[float]:
    """Rates over every ``window`` consecutive publications within [start, end]."""
    inside = [t for t in sent if start <= t <= end]
    return [(window - 1) / (b - a)
            for a, b in zip(inside, inside[window - 1:], strict=False) if b > a]


def test_published_rates_of_the_windows() -> None:
    sent = [0.0, 0.1, 0.2, 0.4, 0.6, 5.0]
    assert _published_rates(sent, 3, 0.0, 1.0) == pytest.approx([10.0, 2 / 0.3, 5.0])
    assert _published_rates(sent, 3, 0.15, 10.0) == pytest.approx([5.0, 2 / 4.6])
    assert _published_rates(sent, 10, 0.0, 10.0) == []


def test_list_echo_hz(publishers: list[float], procs: list[subprocess.Popen[str]]) -> None:
    lst = _start(procs, "list", "-t", "--spin-time", "3")
    echo = _start(procs, "echo", CYCLE_TOPIC, "--once", "--timeout", "15")
    latched = _start(procs, "echo", LATCHED_TOPIC, "--count", "1", "--timeout", "15")
    hz_start = time.monotonic()
    hz = _start(procs, "hz", FAST_TOPIC, "--window", str(HZ_WINDOW), "--timeout", "6")
    results = {}
    for name, proc in (("list", lst), ("echo", echo), ("latched", latched), ("hz", hz)):
        out, err = proc.communicate(timeout=30)
        assert proc.returncode == 0, f"{name}: {err}"
        results[name] = out
    hz_end = time.monotonic()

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

    # hz's last report covers the last HZ_WINDOW messages it received; which ones exactly is
    # not known here, but they are HZ_WINDOW consecutive ones published while hz ran. Their
    # published rate is the truth (50 Hz on an idle machine, less or less regular on a busy
    # one), so the report must lie within the range of those windows' rates (+- tolerance).
    reports = re.findall(r"average rate: ([0-9.]+)\n\tmin: ([0-9.]+)s max: ([0-9.]+)s "
                         r"std dev: ([0-9.]+)s window: (\d+)", results["hz"])
    assert reports, results["hz"]
    rate, lo, hi, _std, window = reports[-1]
    assert int(window) == HZ_WINDOW, results["hz"]
    # the mean interval lies between the shortest and the longest one (printed to 1 ms)
    assert float(lo) - 0.0005 <= 1 / float(rate) <= float(hi) + 0.0005, results["hz"]
    published = _published_rates(publishers, HZ_WINDOW, hz_start, hz_end)
    assert published, f"fewer than {HZ_WINDOW} messages published while hz ran"
    low, high = min(published), max(published)
    print(f"\nhz reported {float(rate):.3f} Hz; published {low:.3f}..{high:.3f} Hz over "
          f"{len(published)} windows of {HZ_WINDOW} messages")
    assert low * (1 - HZ_TOLERANCE) <= float(rate) <= high * (1 + HZ_TOLERANCE), \
        (results["hz"], low, high)


def test_echo_times_out_without_publisher(ros_context: Any) -> None:
    result = subprocess.run([AOSTP, "topic", "echo", "/probe/nobody", "--once", "--timeout",
                             "1"], env=child_env(), capture_output=True, text=True, timeout=30)
    assert result.returncode == 1
    assert "no publisher on /probe/nobody" in result.stderr
