"""The writer of one rosbag2-compatible MCAP file: :class:`BagWriter`.

rosbag2 MCAP format (Jazzy, rosbag2_storage_mcap ``mcap_storage.cpp``; MCAP ``ros2`` profile,
https://mcap.dev/spec/registry#ros2): Header profile ``ros2``; one Schema per type
(:mod:`.schemas`); one Channel per topic with ``message_encoding`` ``cdr`` and the metadata
``offered_qos_profiles`` (:mod:`.qos`) and ``topic_type_hash`` (RIHS01, may be empty);
messages are the serialized CDR bytes as received; at close a Metadata record ``rosbag2``
with ``serialized_metadata`` (:mod:`.metadata`), then the summary (Statistics, indexes) and
the Footer.

What ``mcap`` does: ``mcap.writer.Writer`` writes every record (Header, Schema, Channel,
Message, compressed Chunks with their MessageIndex records, Metadata, DataEnd, summary,
Footer). ``mcap_ros2.writer.Writer`` is not used: it registers channels without metadata (no
``offered_qos_profiles``: latched topics would not latch on replay), encodes message objects
from the schema while the recorder has the raw CDR bytes, only writes ``ros2msg`` schemas, sets
its own library string and has no flush.

Chunk and flush policy (crash safety)
-------------------------------------
``mcap.writer.Writer`` keeps the open chunk in memory and writes it only when it exceeds its
``chunk_size`` or at ``finish()``; ``Writer.flush()`` (mcap >= 1.2) ends the chunk in
progress, writes it and flushes the stream. :class:`BagWriter` calls ``flush()`` itself when
the open chunk holds ``chunk_size`` bytes of message data (64 KiB by default) and the recorder
calls :meth:`BagWriter.flush` every ``flush_period`` (0.5 s) if anything is pending. So every
complete chunk is in the kernel's page cache (``write(2)`` done) at most 0.5 s or 64 KiB after
its first message; ``SIGKILL`` loses at most the open chunk. There is no ``fsync`` (that only
matters for a power cut, not for a killed process).

A killed file is: magic, Header, complete Chunk + MessageIndex records (schemas and channels
are inside the chunks, before the first message that uses them), possibly a cut-off record;
no DataEnd, no summary, no Footer. :mod:`.reader` reads it up to its last complete chunk.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any, BinaryIO

import yaml
from mcap.well_known import MessageEncoding, Profile
from mcap.writer import CompressionType, Writer

from aostp_tools.recording.metadata import FileStats, TopicRecord, bag_metadata
from aostp_tools.recording.qos import QosSpec, qos_profiles_yaml
from aostp_tools.recording.schemas import message_definition

LIBRARY = "aostp baggage_cell_sim recorder"
"""The MCAP Header ``library`` string of our files."""

DEFAULT_CHUNK_SIZE = 64 * 1024
"""Message bytes per chunk before it is written (uncompressed), bytes."""

DEFAULT_FLUSH_PERIOD_S = 0.5
"""The recorder writes the open chunk at least this often, s."""

_COMPRESSION = {"zstd": CompressionType.ZSTD, "lz4": CompressionType.LZ4,
                "none": CompressionType.NONE, "": CompressionType.NONE}


class BagWriter:
    """One rosbag2-compatible MCAP file, written chunk by chunk (see the module docstring).

    Not thread-safe: call it from one thread (the recorder's executor). Use :meth:`add_topic`
    once per topic, :meth:`write` per message, :meth:`flush` periodically, :meth:`close` at
    the end (writes the rosbag2 metadata record, the summary and the footer).
    """

    def __init__(self, path: Path | str, *, chunk_size: int = DEFAULT_CHUNK_SIZE,
                 compression: str = "zstd", library: str = LIBRARY) -> None:
        if compression not in _COMPRESSION:
            raise ValueError(f"compression must be one of zstd, lz4, none; got {compression!r}")
        if chunk_size < 1:
            raise ValueError(f"chunk_size must be >= 1, got {chunk_size}")
        self.path = Path(path)
        self.chunk_size = int(chunk_size)
        self._stream: BinaryIO = open(self.path, "wb")  # noqa: SIM115 (closed in close())
        # mcap's own threshold is a backstop only: we end chunks ourselves (and flush).
        self._writer = Writer(self._stream, chunk_size=4 * self.chunk_size,
                              compression=_COMPRESSION[compression])
        self._writer.start(profile=Profile.ROS2, library=library)
        self._schemas: dict[str, int] = {}
        self.topics: dict[str, TopicRecord] = {}
        self._by_channel: dict[int, TopicRecord] = {}
        self._sequence: dict[int, int] = {}
        self.stats = FileStats(path=self.path.name)
        self.pending_bytes = 0
        self.pending_messages = 0
        self.chunks_written = 0
        self.closed = False

    def add_topic(self, name: str, type_name: str, qos_profiles: Sequence[QosSpec] = (),
                  type_hash: str = "", definition: tuple[str, str] | None = None) -> int:
        """Register a topic (one schema per type, one channel per topic); its channel id.

        ``definition`` is (encoding, text) from
        :func:`~aostp_tools.recording.schemas.message_definition` (looked up if None).
        """
        if name in self.topics:
            return self.topics[name].channel_id
        encoding, text = definition if definition is not None else message_definition(type_name)
        schema_id = self._schemas.get(type_name)
        if schema_id is None:
            schema_id = self._writer.register_schema(name=type_name, encoding=encoding,
                                                     data=text.encode("utf-8"))
            self._schemas[type_name] = schema_id
        qos_yaml = qos_profiles_yaml(qos_profiles)
        channel_id = self._writer.register_channel(
            topic=name, message_encoding=MessageEncoding.CDR, schema_id=schema_id,
            metadata={"offered_qos_profiles": qos_yaml, "topic_type_hash": type_hash})
        record = TopicRecord(name=name, type=type_name, channel_id=channel_id,
                             offered_qos_profiles=qos_yaml, type_description_hash=type_hash,
                             schema_encoding=encoding)
        self.topics[name] = record
        self._by_channel[channel_id] = record
        self._sequence[channel_id] = 0
        return channel_id

    def write(self, channel_id: int, data: bytes, log_time: int, publish_time: int) -> bool:
        """Add one serialized (CDR) message; True if this ended a chunk (and flushed it)."""
        record = self._by_channel[channel_id]
        self._sequence[channel_id] += 1
        self._writer.add_message(channel_id=channel_id, log_time=int(log_time), data=data,
                                 publish_time=int(publish_time),
                                 sequence=self._sequence[channel_id] & 0xFFFFFFFF)
        record.message_count += 1
        stats = self.stats
        if stats.message_count == 0:
            stats.start_ns = stats.end_ns = int(log_time)
        else:
            stats.start_ns = min(stats.start_ns, int(log_time))
            stats.end_ns = max(stats.end_ns, int(log_time))
        stats.message_count += 1
        self.pending_bytes += len(data)
        self.pending_messages += 1
        if self.pending_bytes >= self.chunk_size:
            return self.flush()
        return False

    def flush(self) -> bool:
        """End the open chunk, write it and flush the file; False if nothing was pending."""
        if self.closed or self.pending_messages == 0:
            return False
        self._writer.flush()
        self.pending_bytes = 0
        self.pending_messages = 0
        self.chunks_written += 1
        return True

    def metadata(self) -> dict[str, Any]:
        """The rosbag2 metadata of this file alone (what ``metadata.yaml`` would hold)."""
        return bag_metadata([self.stats], list(self.topics.values()))

    def abandon(self) -> None:
        """Close the file as it is, without summary and footer (what a killed writer leaves)."""
        if not self.closed:
            self._stream.close()
            self.closed = True

    def close(self) -> None:
        """Write the rosbag2 metadata record, the last chunk, summary and footer; close the file."""
        if self.closed:
            return
        self.flush()
        self._writer.add_metadata(
            "rosbag2", {"serialized_metadata": yaml.safe_dump(self.metadata(), sort_keys=False)})
        self._writer.finish()
        self._stream.close()
        self.closed = True
