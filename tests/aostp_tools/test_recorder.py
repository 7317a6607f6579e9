"""The MCAP recorder, run as its own OS process over real DDS, read back independently.

The publisher is an in-process node of the test; the recorder is ``python -m
aostp_tools.recorder_node`` in a child process. The bag is read with the ``mcap`` library
(``make_reader`` + ``mcap_ros2``'s ``DecoderFactory``) and with ``rosbags`` (an independent
rosbag2 implementation), never with the recorder's own reader, except where that reader is the
thing tested (the truncated-file cases at the end). Its readiness (/cell/node_ready) is tested
in-process, with discovery run by the test.
"""

from __future__ import annotations

import itertools
import random
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from mcap.exceptions import EndOfFile, McapError
from mcap.reader import NonSeekingReader, make_reader
from mcap_ros2.decoder import DecoderFactory
from msg_samples import differences, filled
from ros_fixtures import child_env, spin_until

from aostp_tools.recording.qos import QosSpec
from aostp_tools.recording.reader import iter_bag_messages, read_bag_info
from aostp_tools.recording.schemas import message_definition, msg_dependencies
from aostp_tools.recording.writer import BagWriter

CYCLE_TOPIC = "/probe/cycle_report"
JOINT_TOPIC = "/probe/joint_states"
LATCHED_TOPIC = "/probe/latched_config"




def start_recorder(procs: list[subprocess.Popen[str]], out: Path, *args: str
                   ) -> subprocess.Popen[str]:
    """The recorder as a separate process, recording into ``out``."""
    proc = subprocess.Popen(
        [sys.executable, "-m", "aostp_tools.recorder_node", "-o", str(out),
         "--discovery-period", "0.2", *args],
        env=child_env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    procs.append(proc)
    return proc


def stop(proc: subprocess.Popen[str], sig: int = signal.SIGINT, grace_s: float = 10.0
         ) -> tuple[int, str]:
    """Send ``sig``, wait; (exit code, stderr)."""
    proc.send_signal(sig)
    _out, err = proc.communicate(timeout=grace_s)
    return proc.returncode, err


def _cycle_report(cls: type, i: int) -> Any:
    msg = filled(cls, itertools.count(10 * i + 1))
    msg.tag_number = f"0220{123456 + i:06d}"
    return msg


def _joint_state(cls: type, i: int) -> Any:
    msg = cls()
    msg.header.stamp.sec = 1000 + i
    msg.header.frame_id = "base"
    msg.name = ["j1", "j2", "j3"]
    msg.position = [0.001 * i, -0.5, 2.0 + i]
    msg.velocity = [0.1, 0.2, float(i)]
    msg.effort = [float(-i), 0.0, 7.5]
    return msg


def _same(decoded: Any, expected: Any, path: str = "") -> list[str]:
    """Differences between an ``mcap_ros2``-decoded object and the rclpy message ``expected``."""
    if hasattr(expected, "get_fields_and_field_types"):
        out: list[str] = []
        for field in expected.get_fields_and_field_types():
            out += _same(getattr(decoded, field), getattr(expected, field), f"{path}.{field}")
        return out
    if isinstance(expected, (list, tuple, np.ndarray)) or type(expected).__name__ == "array":
        exp, got = list(expected), list(decoded)
        if len(exp) != len(got):
            return [f"{path}: length {len(got)} != {len(exp)}"]
        return [d for i, (g, e) in enumerate(zip(got, exp, strict=True))
                for d in _same(g, e, f"{path}[{i}]")]
    return [] if decoded == expected else [f"{path}: {decoded!r} != {expected!r}"]


def _wait_matched(executor: Any, publishers: list[Any], timeout_s: float = 20.0) -> None:
    assert spin_until(executor, lambda: all(p.get_subscription_count() > 0 for p in publishers),
                      timeout_s), "the recorder did not subscribe to every topic"


def test_records_every_message_as_rosbag2_does(make_node: Callable[[str], Any],
                                               ros_executor: Any, tmp_path: Path,
                                               procs: list[subprocess.Popen[str]]) -> None:
    from rclpy.qos import DurabilityPolicy, QoSProfile
    from rclpy.serialization import deserialize_message
    from sensor_msgs.msg import JointState
    from std_msgs.msg import String

    from aostp_msgs.msg import CycleReport

    node = make_node("recorder_probe_pub")
    latched = node.create_publisher(String, LATCHED_TOPIC, QoSProfile(
        depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL))
    latched_msg = String(data="cell config v1 (published before the recorder started)")
    latched.publish(latched_msg)
    cycle_pub = node.create_publisher(CycleReport, CYCLE_TOPIC, 10)
    joint_pub = node.create_publisher(JointState, JOINT_TOPIC, 10)

    bag_dir = tmp_path / "run1"
    recorder = start_recorder(procs, bag_dir)
    _wait_matched(ros_executor, [latched, cycle_pub, joint_pub])
    time.sleep(0.3)  # the recorder's side of the match
    cycles = [_cycle_report(CycleReport, i) for i in range(12)]
    joints = [_joint_state(JointState, i) for i in range(60)]
    for i, joint in enumerate(joints):
        joint_pub.publish(joint)
        if i % 5 == 0:
            cycle_pub.publish(cycles[i // 5])
        ros_executor.spin_once(timeout_sec=0.005)
    time.sleep(0.5)
    code, err = stop(recorder)
    assert code == 0, err

    # -- the folder: metadata.yaml (rosbag2 v9) + one .mcap
    mcap_file = bag_dir / "run1_0.mcap"
    assert sorted(p.name for p in bag_dir.iterdir()) == ["metadata.yaml", "run1_0.mcap"]
    meta = yaml.safe_load((bag_dir / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert meta["version"] == 9 and meta["storage_identifier"] == "mcap"
    assert meta["relative_file_paths"] == ["run1_0.mcap"]
    assert meta["ros_distro"] == "jazzy" and meta["custom_data"] == {}
    counts = {t["topic_metadata"]["name"]: t["message_count"]
              for t in meta["topics_with_message_count"]}
    assert counts[CYCLE_TOPIC] == 12 and counts[JOINT_TOPIC] == 60 and counts[LATCHED_TOPIC] == 1
    assert meta["message_count"] == sum(counts.values())
    for entry in meta["topics_with_message_count"]:
        tm = entry["topic_metadata"]
        assert tm["serialization_format"] == "cdr"
        assert tm["type_description_hash"].startswith("RIHS01_")
        assert isinstance(tm["offered_qos_profiles"], list) and tm["offered_qos_profiles"]

    # -- the MCAP, read by the mcap library with mcap_ros2's decoder
    with open(mcap_file, "rb") as stream:
        reader = make_reader(stream, decoder_factories=[DecoderFactory()])
        header = reader.get_header()
        summary = reader.get_summary()
        assert header.profile == "ros2"
        assert summary is not None and summary.statistics.message_count == meta["message_count"]
        assert summary.statistics.chunk_count >= 1
        for schema in summary.schemas.values():
            assert schema.encoding == "ros2msg" and schema.data, schema.name
        by_topic = {c.topic: c for c in summary.channels.values()}
        for channel in summary.channels.values():
            assert channel.message_encoding == "cdr"
            profiles = yaml.safe_load(channel.metadata["offered_qos_profiles"])
            assert isinstance(profiles, list) and profiles
            assert channel.metadata["topic_type_hash"].startswith("RIHS01_")
        latched_qos = yaml.safe_load(by_topic[LATCHED_TOPIC].metadata["offered_qos_profiles"])
        assert latched_qos[0]["durability"] == "transient_local"
        assert yaml.safe_load(by_topic[CYCLE_TOPIC].metadata["offered_qos_profiles"])[0][
            "durability"] == "volatile"
        assert summary.schemas[by_topic[CYCLE_TOPIC].schema_id].name == "aostp_msgs/msg/CycleReport"
        cycle_schema = summary.schemas[by_topic[CYCLE_TOPIC].schema_id].data.decode()
        assert "\nMSG: std_msgs/Header\n" in cycle_schema
        assert "\nMSG: builtin_interfaces/Time\n" in cycle_schema

        stream.seek(0)
        got: dict[str, list[Any]] = {CYCLE_TOPIC: [], JOINT_TOPIC: [], LATCHED_TOPIC: []}
        decoded_total = 0
        classes = {CYCLE_TOPIC: CycleReport, JOINT_TOPIC: JointState, LATCHED_TOPIC: String}
        for _schema, channel, message, decoded in make_reader(
                stream, decoder_factories=[DecoderFactory()]).iter_decoded_messages():
            decoded_total += 1  # every message, /rosout included, decodes with its schema
            assert message.publish_time > 0 and message.log_time >= message.publish_time - 10**8
            if channel.topic in got:
                as_rclpy = deserialize_message(message.data, classes[channel.topic])
                got[channel.topic].append((decoded, as_rclpy))
        assert decoded_total == summary.statistics.message_count
    for topic, expected in ((CYCLE_TOPIC, cycles), (JOINT_TOPIC, joints),
                            (LATCHED_TOPIC, [latched_msg])):
        assert len(got[topic]) == len(expected), topic
        for (decoded, as_rclpy), want in zip(got[topic], expected, strict=True):
            assert differences(want, as_rclpy) == [], topic
            assert _same(decoded, want) == [], topic

    # -- the folder, read by rosbags (independent rosbag2 implementation, empty typestore)
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    with AnyReader([bag_dir], default_typestore=get_typestore(Stores.EMPTY)) as any_reader:
        conns = {c.topic: c for c in any_reader.connections}
        assert conns[CYCLE_TOPIC].msgtype == "aostp_msgs/msg/CycleReport"
        assert conns[LATCHED_TOPIC].ext.offered_qos_profiles[0].durability.name.lower() \
            == "transient_local"
        tags = [any_reader.deserialize(raw, conn.msgtype).tag_number
                for conn, _t, raw in any_reader.messages(connections=[conns[CYCLE_TOPIC]])]
        assert tags == [c.tag_number for c in cycles]
        assert any_reader.message_count == meta["message_count"]


def test_sigkill_leaves_a_file_readable_up_to_its_last_chunk(
        make_node: Callable[[str], Any], ros_executor: Any, tmp_path: Path,
        procs: list[subprocess.Popen[str]]) -> None:
    from sensor_msgs.msg import JointState

    node = make_node("recorder_kill_pub")
    joint_pub = node.create_publisher(JointState, JOINT_TOPIC, 10)
    bag_dir = tmp_path / "killed"
    recorder = start_recorder(procs, bag_dir, "--topics", JOINT_TOPIC, "--flush-period", "0.2")
    _wait_matched(ros_executor, [joint_pub])
    time.sleep(0.3)
    published = 0
    t_end = time.monotonic() + 1.5  # 200 Hz for 1.5 s: about 7 time-based flushes
    while time.monotonic() < t_end:
        joint_pub.publish(_joint_state(JointState, published))
        published += 1
        ros_executor.spin_once(timeout_sec=0.005)
    recorder.send_signal(signal.SIGKILL)  # while the stream is still running
    recorder.communicate(timeout=10)
    assert recorder.returncode == -signal.SIGKILL
    _clean_stale_shm()

    mcap_file = bag_dir / "killed_0.mcap"
    size = mcap_file.stat().st_size
    with open(mcap_file, "rb") as stream:
        with pytest.raises(McapError):  # no footer: the seeking reader cannot find a summary
            make_reader(stream).get_summary()
    # The non-seeking stream reader reads linearly until the cut-off.
    stamps: list[int] = []
    with open(mcap_file, "rb") as stream:
        reader = NonSeekingReader(stream, validate_crcs=True,
                                  decoder_factories=[DecoderFactory()])
        try:
            for _schema, channel, _message, msg in reader.iter_decoded_messages(
                    log_time_order=False):
                assert channel.topic == JOINT_TOPIC
                i = msg.header.stamp.sec - 1000
                assert list(msg.name) == ["j1", "j2", "j3"]
                assert list(msg.position) == [0.001 * i, -0.5, 2.0 + i]
                assert list(msg.effort) == [float(-i), 0.0, 7.5]
                stamps.append(i)
        except EndOfFile:
            pass  # the file has no Footer (and may end in a cut-off record)
    assert stamps, "no complete chunk survived"
    assert stamps == list(range(stamps[0], stamps[0] + len(stamps)))  # in order, no gap

    info = read_bag_info(bag_dir)
    assert not info.has_summary and info.message_count == len(stamps)
    assert info.chunk_count >= 3
    meta = yaml.safe_load((bag_dir / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert 0 < meta["message_count"] <= len(stamps)  # written after each flushed chunk
    lost = published - len(stamps)
    print(f"\nSIGKILL after {published} published messages: file {size} B, "
          f"{info.chunk_count} complete chunk(s), {len(stamps)} messages readable, "
          f"{lost} lost (open chunk + in flight); metadata.yaml says {meta['message_count']}")
    assert lost <= 0.4 * 200 + 20  # at most ~one flush period (0.2 s at 200 Hz) plus slack


def test_ready_once_every_cell_topic_with_a_publisher_is_subscribed(
        make_node: Callable[[str], Any], ros_context: Any, ros_executor: Any,
        tmp_path: Path) -> None:
    from rclpy.parameter import Parameter

    from aostp_common import topics
    from aostp_msgs.msg import CycleReport, NodeReady
    from aostp_tools.recorder_node import NODE_NAME, Recorder

    probe = make_node("recorder_ready_probe")
    heard: list[Any] = []
    probe.create_subscription(NodeReady, topics.NODE_READY, heard.append,
                              topics.node_ready_reader_qos())
    # discovery only when the test calls it (once in __init__, before its own announcer)
    recorder = Recorder(context=ros_context, parameter_overrides=[
        Parameter("output", value=str(tmp_path / "ready")),
        Parameter("discovery_period", value=3600.0)])
    ros_executor.add_node(recorder)

    def mine() -> list[Any]:
        return [m for m in heard if m.node_name == NODE_NAME]

    def latest(state: int, text: str) -> bool:
        return bool(mine()) and mine()[-1].state == state and text in mine()[-1].reason

    try:
        # its own /cell/node_ready publisher appeared after the first discovery
        assert spin_until(ros_executor, lambda: latest(NodeReady.STARTING, topics.NODE_READY),
                          10.0)
        recorder.discover()
        assert spin_until(ros_executor, lambda: latest(NodeReady.READY, ""), 10.0)
        probe.create_publisher(CycleReport, topics.CYCLE_REPORT, topics.cycle_report_qos())
        assert spin_until(ros_executor, lambda: latest(NodeReady.STARTING, topics.CYCLE_REPORT),
                          10.0)                  # a new cell topic, not yet subscribed
        recorder.discover()
        assert spin_until(ros_executor, lambda: latest(NodeReady.READY, ""), 10.0)
        assert {topics.qualified(topics.NODE_READY), topics.qualified(topics.CYCLE_REPORT)} \
            <= set(recorder.recorded_topics)
        assert {m.instance_id for m in mine()} == {recorder.announcer.instance_id}
    finally:
        recorder.destroy_node()


def _clean_stale_shm() -> None:
    """Remove the Fast DDS shared-memory segments a SIGKILLed process leaves behind.

    ``fastdds shm clean`` only removes segments whose owner is gone, so it is safe while other
    DDS processes run.
    """
    tool = Path(sys.executable).parent / "fastdds"
    if tool.exists():
        subprocess.run([str(tool), "shm", "clean"], env=child_env(), capture_output=True,
                       timeout=30, check=False)


def test_sigterm_finishes_the_file(tmp_path: Path, procs: list[subprocess.Popen[str]]) -> None:
    bag_dir = tmp_path / "term"
    recorder = start_recorder(procs, bag_dir)
    deadline = time.monotonic() + 15
    while not (bag_dir / "metadata.yaml").exists() and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(0.5)  # /rosout of the recorder itself gets recorded meanwhile
    code, err = stop(recorder, signal.SIGTERM)
    assert code == 0, err
    with open(bag_dir / "term_0.mcap", "rb") as stream:
        summary = make_reader(stream).get_summary()
    assert summary is not None and summary.statistics is not None
    assert "recorded " in err and " message(s) on " in err


# --- the writer's crash safety without ROS: every cut of a file -------------------------------

def _write_bag(path: Path, n: int, per_chunk: int) -> list[bytes]:
    from rclpy.serialization import serialize_message
    from std_msgs.msg import String  # message class only, no rclpy node

    writer = BagWriter(path, chunk_size=1 << 20)
    channel = writer.add_topic("/t", "std_msgs/msg/String", [QosSpec()])
    payloads = []
    for i in range(n):
        data = serialize_message(String(data=f"message {i:04d} " + "x" * 50))
        payloads.append(data)
        writer.write(channel, data, log_time=10**9 + i * 10**6, publish_time=10**9 + i * 10**6)
        if (i + 1) % per_chunk == 0:
            assert writer.flush()
    writer.abandon()  # like a killed recorder: no summary, no footer
    return payloads


def test_truncated_file_reads_up_to_the_last_complete_chunk(tmp_path: Path) -> None:
    src = tmp_path / "partial.mcap"
    payloads = _write_bag(src, n=50, per_chunk=10)  # 5 flushed chunks, nothing open
    data = src.read_bytes()
    full = read_bag_info(src)
    assert not full.has_summary and full.message_count == 50 and full.chunk_count == 5
    chunk_ends = []
    with open(src, "rb") as stream:
        from mcap.records import MessageIndex
        from mcap.stream_reader import StreamReader

        try:
            for record in StreamReader(stream, emit_chunks=True).records:
                if isinstance(record, MessageIndex):
                    chunk_ends.append(stream.tell())
        except EndOfFile:
            pass
    cut_dir = tmp_path / "cuts"
    cut_dir.mkdir()
    for cut in range(len(data) - 1, 30, -13):  # cut everywhere, also inside chunks
        cut_file = cut_dir / "cut.mcap"
        cut_file.write_bytes(data[:cut])
        info = read_bag_info(cut_file)
        messages = list(iter_bag_messages(cut_file))
        whole_chunks = sum(1 for end in chunk_ends if end <= cut)
        assert info.message_count == len(messages)
        assert len(messages) in (10 * whole_chunks, 10 * (whole_chunks + 1)), cut
        assert [m.data for m in messages] == payloads[:len(messages)]
    shutil.rmtree(cut_dir)


def test_message_definition_text_follows_rosbag2() -> None:
    encoding, text = message_definition("sensor_msgs/msg/JointState")
    assert encoding == "ros2msg"
    sep = "\n" + "=" * 80 + "\n"
    parts = text.split(sep)
    assert [p.splitlines()[0] for p in parts[1:]] == ["MSG: std_msgs/Header",
                                                      "MSG: builtin_interfaces/Time"]
    share = Path(sys.prefix) / "share"
    assert parts[0] == (share / "sensor_msgs/msg/JointState.msg").read_text()
    assert parts[1].split("\n", 1)[1] == (share / "std_msgs/msg/Header.msg").read_text()
    assert msg_dependencies("# c\nuint8 A=1\nHeader h\nfoo/Bar[<=3] b\n", "pkg") \
        == ["foo/Bar", "pkg/Header"]
    assert message_definition("nope_msgs/msg/Nothing") == ("", "")


def test_writer_ends_a_chunk_every_chunk_size_bytes(tmp_path: Path) -> None:
    writer = BagWriter(tmp_path / "c.mcap", chunk_size=1000, compression="lz4")
    channel = writer.add_topic("/t", "std_msgs/msg/String", [])
    rng = random.Random(1)
    ended = [writer.write(channel, b"\x00\x01\x00\x00" + rng.randbytes(296),  # incompressible
                          log_time=i, publish_time=i) for i in range(12)]
    assert ended == [False, False, False, True] * 3  # 4 x 300 B >= 1000 B
    assert writer.chunks_written == 3 and writer.pending_messages == 0
    size_before_close = (tmp_path / "c.mcap").stat().st_size
    writer.close()
    info = read_bag_info(tmp_path / "c.mcap")
    assert info.has_summary and info.chunk_count == 3 and info.message_count == 12
    assert size_before_close > 12 * 300  # every chunk was on disk before close()


def test_progress_is_the_stamp_of_the_newest_joint_state_written(
        make_node: Callable[[str], Any], ros_context: Any, ros_executor: Any,
        tmp_path: Path) -> None:
    """/recorder/progress (what a lockstep controller paces on): the header stamp of the newest
    /r3/joint_states message the recorder wrote, 0 before the first; itself not recorded."""
    from rclpy.parameter import Parameter
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import JointState

    from aostp_common import topics
    from aostp_tools.recorder_node import Recorder

    probe = make_node("recorder_progress_probe")
    progress: list[float] = []
    probe.create_subscription(Clock, topics.RECORDER_PROGRESS,
                              lambda m: progress.append(m.clock.sec + 1e-9 * m.clock.nanosec),
                              topics.recorder_progress_qos())
    pub = probe.create_publisher(JointState, topics.JOINT_STATES, topics.joint_states_qos())
    recorder = Recorder(context=ros_context, parameter_overrides=[
        Parameter("output", value=str(tmp_path / "progress")),
        Parameter("discovery_period", value=3600.0)])
    ros_executor.add_node(recorder)
    try:
        assert spin_until(ros_executor, lambda: bool(progress), 10.0)
        assert progress[-1] == 0.0                      # nothing written yet
        recorder.discover()
        _wait_matched(ros_executor, [pub])
        stamps = [100.0 + 0.004 * i for i in range(50)]
        for t in stamps:
            msg = _joint_state(JointState, 0)
            msg.header.stamp.sec, msg.header.stamp.nanosec = int(t), round((t % 1) * 1e9)
            pub.publish(msg)
        assert spin_until(ros_executor,
                          lambda: bool(progress) and abs(progress[-1] - stamps[-1]) < 1e-6, 10.0)
        recorder.discover()                 # the progress topic has a publisher: not recorded
        assert topics.qualified(topics.JOINT_STATES) in recorder.recorded_topics
        assert topics.qualified(topics.RECORDER_PROGRESS) not in recorder.recorded_topics
    finally:
        recorder.destroy_node()
