"""The header stamp read from raw CDR bytes (aostp_tools/recording/cdr.py)."""

import struct

from aostp_tools.recording.cdr import header_stamp_ns


def test_reads_the_stamp_rclpy_serialises() -> None:
    from rclpy.serialization import serialize_message
    from sensor_msgs.msg import JointState

    msg = JointState(name=["joint_1"], position=[0.5])
    msg.header.stamp.sec, msg.header.stamp.nanosec = 104, 123_456_789
    assert header_stamp_ns(serialize_message(msg)) == 104_123_456_789


def test_big_endian_and_what_it_does_not_read() -> None:
    big = bytes([0x00, 0x00, 0, 0]) + struct.pack(">iI", 7, 5) + b"\0" * 8
    assert header_stamp_ns(big) == 7_000_000_005
    assert header_stamp_ns(big[:11]) is None                       # too short
    param_list = bytes([0x00, 0x03, 0, 0]) + struct.pack("<iI", 7, 5)
    assert header_stamp_ns(param_list) is None                     # PL_CDR_LE: not read
