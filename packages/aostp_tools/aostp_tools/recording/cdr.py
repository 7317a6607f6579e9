"""The one field the recorder reads from a raw message: a ``std_msgs/Header`` stamp in CDR.

Messages are recorded as CDR bytes without deserialisation (rosbag2 does the same); the
recorder's progress (aostp_common/topics.py, /recorder/progress) needs only the stamp of a
message that starts with a header (sensor_msgs/JointState). Layout (OMG XCDR1 / XCDR2 plain
encapsulation): 2 bytes representation identifier (odd second byte: little endian), 2 bytes
options, then ``builtin_interfaces/Time`` = int32 sec, uint32 nanosec, 4-byte aligned at offset 4.
"""

from __future__ import annotations

import struct

#: Representation identifiers of plain (non-parameter-list) CDR, XCDR1 and XCDR2:
#: CDR_BE 0x0000, CDR_LE 0x0001, D_CDR2_BE 0x0008 ... PLAIN_CDR2_BE 0x0006, PLAIN_CDR2_LE 0x0007.
_PLAIN = {0x0000, 0x0001, 0x0006, 0x0007, 0x0008, 0x0009, 0x000A, 0x000B}


def header_stamp_ns(data: bytes) -> int | None:
    """The header stamp [ns] of a CDR-serialised message whose first field is a
    ``std_msgs/Header``; None for fewer than 12 bytes or an encapsulation this does not read
    (a parameter list). Negative seconds are returned as they are (a stamp before 1970)."""
    if len(data) < 12:
        return None
    kind = (data[0] << 8) | data[1]
    if kind not in _PLAIN:
        return None
    sec, nanosec = struct.unpack_from("<iI" if kind & 1 else ">iI", data, 4)
    return sec * 1_000_000_000 + nanosec
