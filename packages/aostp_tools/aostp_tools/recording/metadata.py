"""The rosbag2 ``metadata.yaml`` (version 9, Jazzy) of a bag directory, and what it counts.

rosbag2 MCAP format (Jazzy): a bag is a directory with the ``.mcap`` file(s) and
``metadata.yaml`` (top key ``rosbag2_bagfile_information``); ``ros2 bag info|play`` of a
directory requires it (ros2/rosbag2#1918). The keys are those rosbag2_storage's ``yaml.hpp``
parses for version 9: ``version``, ``storage_identifier: mcap``, ``duration``,
``starting_time``, ``message_count``, ``topics_with_message_count`` (``topic_metadata``: name,
type, ``serialization_format: cdr``, ``offered_qos_profiles`` as a YAML list, and
``type_description_hash``), compression keys, ``relative_file_paths``, ``files``,
``custom_data``, ``ros_distro``. The same mapping, dumped, is the ``serialized_metadata`` of
the ``rosbag2`` Metadata record rosbag2_storage_mcap writes into each file at close
(:meth:`aostp_tools.recording.writer.BagWriter.close`).

Kept by hand: the ``mcap`` packages know nothing of rosbag2's metadata.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml
from mcap.well_known import MessageEncoding, SchemaEncoding

METADATA_FILE = "metadata.yaml"
"""The rosbag2 metadata file of a bag directory."""


@dataclass
class TopicRecord:
    """One recorded topic (a channel of the MCAP file) and its message count."""

    name: str
    type: str
    channel_id: int = 0
    offered_qos_profiles: str = ""
    type_description_hash: str = ""
    serialization_format: str = MessageEncoding.CDR
    schema_encoding: str = SchemaEncoding.ROS2
    message_count: int = 0


@dataclass
class FileStats:
    """Message count and log-time range of one MCAP file."""

    path: str
    message_count: int = 0
    start_ns: int = 0
    end_ns: int = 0

    @property
    def duration_ns(self) -> int:
        """``end - start`` (0 without messages), ns."""
        return max(0, self.end_ns - self.start_ns) if self.message_count else 0


def bag_metadata(files: Sequence[FileStats], topics: Sequence[TopicRecord]) -> dict[str, Any]:
    """The ``rosbag2_bagfile_information`` mapping (version 9) of a bag of ``files``."""
    with_msgs = [f for f in files if f.message_count]
    start = min((f.start_ns for f in with_msgs), default=0)
    end = max((f.end_ns for f in with_msgs), default=0)
    return {"rosbag2_bagfile_information": {
        "version": 9,
        "storage_identifier": "mcap",
        "duration": {"nanoseconds": max(0, end - start)},
        "starting_time": {"nanoseconds_since_epoch": start},
        "message_count": sum(f.message_count for f in files),
        "topics_with_message_count": [
            {"topic_metadata": {
                "name": t.name,
                "type": t.type,
                "serialization_format": t.serialization_format,
                "offered_qos_profiles": yaml.safe_load(t.offered_qos_profiles) or [],
                "type_description_hash": t.type_description_hash,
             },
             "message_count": t.message_count}
            for t in topics
        ],
        "compression_format": "",
        "compression_mode": "",
        "relative_file_paths": [f.path for f in files],
        "files": [
            {"path": f.path,
             "starting_time": {"nanoseconds_since_epoch": f.start_ns},
             "duration": {"nanoseconds": f.duration_ns},
             "message_count": f.message_count}
            for f in files
        ],
        "custom_data": {},
        "ros_distro": "jazzy",
    }}


def write_metadata_yaml(directory: Path, files: Sequence[FileStats],
                        topics: Sequence[TopicRecord]) -> Path:
    """Write ``directory/metadata.yaml`` atomically (temporary file + rename); its path."""
    path = Path(directory) / METADATA_FILE
    tmp = path.with_name(f".{METADATA_FILE}.tmp")
    tmp.write_text(yaml.safe_dump(bag_metadata(files, topics), sort_keys=False),
                   encoding="utf-8")
    os.replace(tmp, path)
    return path
