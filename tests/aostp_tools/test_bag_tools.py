"""``aostp bag info|play``, run as a user runs them (the ``aostp`` console script).

The bags are written with :class:`aostp_tools.recording.writer.BagWriter` and known log
times, so the replay timing can be checked against exact recorded intervals; the subscriber is
an in-process node of the test, the player a separate process.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
from msg_samples import differences
from ros_fixtures import child_env

from aostp_tools.recording.metadata import write_metadata_yaml
from aostp_tools.recording.qos import QosSpec
from aostp_tools.recording.writer import BagWriter

AOSTP = str(Path(sys.executable).parent / "aostp")
STRING_TOPIC = "/probe/bag_string"
CYCLE_TOPIC = "/probe/bag_cycle"
T0 = 1_700_000_000 * 10**9
OFFSETS_S = [0.0, 0.25, 0.5, 1.0, 1.25]
"""Recorded log times of the string messages (intervals 0.25, 0.25, 0.5, 0.25 s)."""




def _aostp(*args: str, timeout: float = 30.0) -> subprocess.CompletedProcess[str]:
    return subprocess.run([AOSTP, *args], env=child_env(), capture_output=True, text=True,
                          timeout=timeout)


def _strings() -> list[Any]:
    from std_msgs.msg import String

    return [String(data=f"bag message {i}") for i in range(len(OFFSETS_S))]


def _cycles() -> list[Any]:
    from aostp_msgs.msg import CycleReport

    reports = []
    for i in range(2):
        msg = CycleReport(tag_number=f"022012345{i}", scenario=5, true_mass_kg=7.5 + i)
        msg.control_effort = [1.0, 2.0, 3.0 + i]
        reports.append(msg)
    return reports


def write_bag(directory: Path, *, finish: bool = True) -> Path:
    """A bag directory like the recorder's: 5 String + 2 CycleReport messages."""
    from rclpy.serialization import serialize_message

    directory.mkdir()
    writer = BagWriter(directory / f"{directory.name}_0.mcap")
    qos = [QosSpec(history="unknown", depth=0)]
    s = writer.add_topic(STRING_TOPIC, "std_msgs/msg/String", qos)
    c = writer.add_topic(CYCLE_TOPIC, "aostp_msgs/msg/CycleReport", qos)
    for offset, msg in zip(OFFSETS_S, _strings(), strict=True):
        t = T0 + int(offset * 1e9)
        writer.write(s, serialize_message(msg), log_time=t, publish_time=t - 1000)
        if offset in (0.25, 1.0):
            cyc = _cycles()[0 if offset == 0.25 else 1]
            writer.write(c, serialize_message(cyc), log_time=t + 10**6, publish_time=t)
    writer.flush()
    if finish:
        writer.close()
        write_metadata_yaml(directory, [writer.stats], list(writer.topics.values()))
    else:
        writer.abandon()
    return directory


def test_info_shows_topics_counts_and_duration(tmp_path: Path) -> None:
    bag = write_bag(tmp_path / "bag")
    result = _aostp("bag", "info", str(bag))
    assert result.returncode == 0, result.stderr
    out = result.stdout
    assert "Messages:          7" in out
    assert "Duration:          1.250000000s" in out
    assert "Summary:           yes" in out
    lines = {line.split("|")[0].split("Topic:")[1].strip(): line
             for line in out.splitlines() if "Topic:" in line}
    assert "Count: 5 " in lines[STRING_TOPIC] and "std_msgs/msg/String" in lines[STRING_TOPIC]
    assert "Count: 2 " in lines[CYCLE_TOPIC] and "aostp_msgs/msg/CycleReport" in lines[CYCLE_TOPIC]
    assert "reliable/volatile" in lines[CYCLE_TOPIC]
    # the single file works too
    single = _aostp("bag", "info", str(bag / "bag_0.mcap"))
    assert single.returncode == 0 and "Messages:          7" in single.stdout


def test_info_on_a_file_without_summary(tmp_path: Path) -> None:
    bag = write_bag(tmp_path / "killed", finish=False)
    result = _aostp("bag", "info", str(bag))
    assert result.returncode == 0, result.stderr
    assert "no summary (recorder killed?)" in result.stdout
    assert "Messages:          7" in result.stdout


@pytest.mark.parametrize("make_bad", [
    lambda tmp: tmp / "missing",
    lambda tmp: (tmp / "empty").mkdir() or tmp / "empty",
    lambda tmp: (tmp / "x.mcap").write_text("not an mcap file\n") and tmp / "x.mcap",
], ids=["missing", "empty-dir", "not-mcap"])
@pytest.mark.parametrize("verb", ["info", "play"])
def test_bad_input_exits_2_with_one_line(tmp_path: Path, verb: str,
                                         make_bad: Callable[[Path], Path]) -> None:
    result = _aostp("bag", verb, str(make_bad(tmp_path)))
    assert result.returncode == 2
    assert len(result.stderr.strip().splitlines()) == 1, result.stderr
    assert result.stderr.startswith(f"aostp: error: bag {verb}: ")


def test_play_rejects_a_bad_rate(tmp_path: Path) -> None:
    bag = write_bag(tmp_path / "bag")
    result = _aostp("bag", "play", str(bag), "--rate", "0")
    assert result.returncode == 2 and "--rate must be > 0" in result.stderr


def _play_and_receive(make_node: Callable[[str], Any], executor: Any, bag: Path, rate: float,
                      procs: list[subprocess.Popen[str]]) -> list[tuple[float, Any]]:
    """Play the String topic of ``bag`` at ``rate``; (publish time in s, message) per message.

    The publish time is the DDS source timestamp, stamped by the player's writer when the player
    calls ``publish``: the player's own schedule, independent of the delivery to and the
    spinning of this test's subscriber.
    """
    from std_msgs.msg import String

    node = make_node(f"bag_play_probe_{int(rate * 10)}")
    got: list[tuple[float, Any]] = []
    node.create_subscription(
        String, STRING_TOPIC,
        lambda m, info: got.append((info["source_timestamp"] / 1e9, m)), 10)
    proc = subprocess.Popen(
        [AOSTP, "bag", "play", str(bag), "--topics", STRING_TOPIC, "--rate", str(rate),
         "--wait-subscribers", "1"],
        env=child_env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    procs.append(proc)
    deadline = time.monotonic() + 25
    while (len(got) < len(OFFSETS_S) or proc.poll() is None) and time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.002)
    _out, err = proc.communicate(timeout=10)
    assert proc.returncode == 0, err
    assert "published 5 message(s)" in err
    return got


EARLY_TOLERANCE_S = 0.05
"""How much earlier than its schedule a message may be published: the player stamps its start
just before publishing the first message, so a preemption of the player between the two makes
the later messages look early by that long. Far below the smallest scheduled interval (0.125 s
at rate 2), which a player publishing too fast or all at once misses by a multiple."""


def test_play_keeps_the_recorded_timing_and_rate_scales_it(
        make_node: Callable[[str], Any], ros_executor: Any, tmp_path: Path,
        procs: list[subprocess.Popen[str]]) -> None:
    """Each message is published at (recorded offset / rate) after the first, or later.

    Wall-clock based but load-independent: a loaded machine only makes the player late, so
    the tests are that no message is early (beyond ``EARLY_TOLERANCE_S``) and that the whole
    replay at rate 2 is clearly shorter than at rate 1 (a player ignoring the rate fails). How
    late a message may be is not asserted: that is the machine's speed.
    """
    bag = write_bag(tmp_path / "bag")
    spans: dict[float, float] = {}
    for rate in (1.0, 2.0):
        got = _play_and_receive(make_node, ros_executor, bag, rate, procs)
        assert len(got) == len(OFFSETS_S)
        for (_t, msg), want in zip(got, _strings(), strict=True):
            assert differences(want, msg) == []
        stamps = [t for t, _msg in got]
        assert all(t > 0 for t in stamps), f"no DDS source timestamps: {stamps}"
        # since the first message, actual vs scheduled (recorded offset / rate)
        actual = [t - stamps[0] for t in stamps]
        scheduled = [offset / rate for offset in OFFSETS_S]
        print(f"\nrate {rate:g}: scheduled {[round(x, 4) for x in scheduled]} s, published "
              f"{[round(x, 4) for x in actual]} s after the first")
        for i, (at, due) in enumerate(zip(actual, scheduled, strict=True)):
            assert at >= due - EARLY_TOLERANCE_S, \
                f"rate {rate:g}: message {i} published {due - at:.3f} s early: {actual}"
        spans[rate] = actual[-1]
    # Ideal 0.625 s vs 1.25 s; at rate 2 the player may be late by another 0.3 s and pass,
    # a player ignoring the rate (spans equal) or inverting it (twice as long) fails.
    assert spans[2.0] < 0.75 * spans[1.0], spans


def test_play_of_a_killed_recording(tmp_path: Path) -> None:
    """A file without summary plays too (scanned); no subscriber needed."""
    bag = write_bag(tmp_path / "killed", finish=False)
    shutil.copy(bag / "killed_0.mcap", tmp_path / "single.mcap")
    result = _aostp("bag", "play", str(tmp_path / "single.mcap"), "--rate", "10")
    assert result.returncode == 0, result.stderr
    assert "published 7 message(s)" in result.stderr
