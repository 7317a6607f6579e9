"""Readers of the recorder's bags for ``aostp bag info|play`` and the run report, that also
accept a file whose writer was killed (no summary, no footer).

rosbag2 MCAP format (Jazzy): ``ros2 bag info`` takes counts and times from the Statistics
record, topics from the Channels and Schemas, QoS from the channel metadata
``offered_qos_profiles``, the type hash from ``topic_type_hash``; a directory is read in the
order of ``metadata.yaml``'s ``relative_file_paths``. :func:`read_bag_info` and
:func:`iter_bag_messages` do the same, and read a killed file (see
:mod:`aostp_tools.recording.writer`) up to its last complete chunk.

What ``mcap`` does: all record parsing, decompression and CRC checks. A complete file is read
with ``mcap.reader.SeekingReader`` (its summary; messages in log-time order from the chunk
indexes). A killed file has no Footer, so ``SeekingReader.get_summary()`` raises
``McapError``; it is then read linearly: messages with ``mcap.reader.NonSeekingReader``
(``validate_crcs=True``), the info with ``mcap.stream_reader.StreamReader`` (chunks emitted,
to count them) and ``breakup_chunk``. Both raise at the cut-off record (``EndOfFile``, a
``struct.error``, a CRC or decompression error); everything before it comes from intact,
CRC-checked chunks, and the readers stop there and say ``complete=False``. CDR payloads are
returned as bytes: ``aostp bag play`` republishes them as they are, and the report
deserializes them with rclpy into the installed message classes.
"""

from __future__ import annotations

import heapq
import json
import struct
import time
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, BinaryIO

import yaml
import zstandard
from mcap.exceptions import McapError
from mcap.reader import NonSeekingReader, SeekingReader
from mcap.records import Channel, Chunk, Footer, Header, Schema
from mcap.records import Message as McapMessage
from mcap.stream_reader import StreamReader, breakup_chunk
from mcap.writer import MCAP0_MAGIC

from aostp_common import topics
from aostp_tools.recording.metadata import METADATA_FILE, TopicRecord


class BagError(ValueError):
    """Bad input for a bag tool: missing path, not an MCAP file, no usable data."""


@dataclass
class BagInfo:
    """What ``aostp bag info`` shows about a bag (a directory or one MCAP file)."""

    files: list[Path]
    topics: dict[str, TopicRecord] = field(default_factory=dict)
    message_count: int = 0
    start_ns: int = 0
    end_ns: int = 0
    chunk_count: int = 0
    size_bytes: int = 0
    has_summary: bool = True
    """False if at least one file had no summary (it was scanned)."""
    complete: bool = True
    """False if a scanned file ended in a cut-off record (writer killed)."""
    profile: str = ""
    library: str = ""

    @property
    def duration_ns(self) -> int:
        """Log-time span of the messages, ns."""
        return max(0, self.end_ns - self.start_ns) if self.message_count else 0


@dataclass(frozen=True)
class BagMessage:
    """One recorded message: topic, type, times (ns) and the CDR bytes."""

    topic: str
    type: str
    log_time: int
    publish_time: int
    data: bytes
    sequence: int = 0


def is_mcap(path: Path) -> bool:
    """True if ``path`` is a file that starts with the MCAP magic."""
    try:
        with open(path, "rb") as handle:
            return handle.read(len(MCAP0_MAGIC)) == MCAP0_MAGIC
    except OSError:
        return False


def bag_files(path: Path | str) -> list[Path]:
    """The MCAP files of a bag: the file itself, or a directory's files (metadata.yaml order).

    Raises :class:`BagError` if ``path`` does not exist, has no MCAP file, or a file is not MCAP.
    """
    path = Path(path)
    if not path.exists():
        raise BagError(f"{path}: no such file or directory")
    if path.is_file():
        if not is_mcap(path):
            raise BagError(f"{path}: not an MCAP file")
        return [path]
    files: list[Path] = []
    meta = path / METADATA_FILE
    if meta.is_file():
        try:
            info = (yaml.safe_load(meta.read_text(encoding="utf-8")) or {}).get(
                "rosbag2_bagfile_information", {})
            files = [path / p for p in info.get("relative_file_paths", [])
                     if (path / p).is_file()]
        except (yaml.YAMLError, AttributeError, OSError):
            files = []
    if not files:
        files = sorted(path.glob("*.mcap"))
    if not files:
        raise BagError(f"{path}: no .mcap file in this directory")
    bad = [f for f in files if not is_mcap(f)]
    if bad:
        raise BagError(f"{bad[0]}: not an MCAP file")
    return files


_DAMAGE: tuple[type[BaseException], ...] = (
    McapError, EOFError, ValueError, OSError, KeyError, IndexError, struct.error, RuntimeError,
    zstandard.ZstdError)
"""What reading a cut-off or damaged MCAP tail can raise: ``EndOfFile`` (an McapError) or
``struct.error`` at a cut-off record, ``CRCValidationError`` (a ValueError) or a decompression
error for a damaged chunk."""


def _seeking_reader(stream: BinaryIO) -> SeekingReader | None:
    """A reader of a complete file (its summary read), or None if it has no summary (or the
    bytes where its Footer should be are a cut-off record: ``struct.error``)."""
    try:
        reader = SeekingReader(stream)
        return reader if reader.get_summary() is not None else None
    except (*_DAMAGE, StopIteration):
        return None


def _topic_from_channel(channel: Channel, schema: Schema | None) -> TopicRecord:
    return TopicRecord(
        name=channel.topic, type=schema.name if schema else "", channel_id=channel.id,
        offered_qos_profiles=channel.metadata.get("offered_qos_profiles", ""),
        type_description_hash=channel.metadata.get("topic_type_hash", ""),
        serialization_format=channel.message_encoding,
        schema_encoding=schema.encoding if schema else "")


def scan_records(stream: BinaryIO) -> Iterator[Any]:
    """Every record of an MCAP stream read linearly, chunks opened; stops quietly at a cut-off.

    Chunk CRCs are checked, so every record yielded comes from an intact chunk. A chunk is
    yielded as ``("chunk", chunk)`` before its records; the last yielded value is
    ``("end", complete)`` with ``complete`` False when the file ended in an incomplete record
    (or garbage) instead of a Footer.
    """
    reader = StreamReader(stream, skip_magic=False, emit_chunks=True, validate_crcs=True)
    complete = False
    try:
        for record in reader.records:
            if isinstance(record, Chunk):
                yield ("chunk", record)
                yield from breakup_chunk(record, validate_crc=True)
            else:
                complete = complete or isinstance(record, Footer)
                yield record
    except _DAMAGE:
        complete = False  # what came before is intact (chunk CRCs checked)
    yield ("end", complete)


def _scan_file(path: Path, info: BagInfo) -> None:
    schemas: dict[int, Schema] = {}
    channels: dict[int, Channel] = {}
    counts: dict[int, int] = {}
    with open(path, "rb") as stream:
        for record in scan_records(stream):
            if isinstance(record, tuple):
                if record[0] == "chunk":
                    info.chunk_count += 1
                elif record[0] == "end" and not record[1]:
                    info.complete = False
                continue
            if isinstance(record, Schema):
                schemas[record.id] = record
            elif isinstance(record, Channel):
                channels[record.id] = record
            elif isinstance(record, McapMessage):
                counts[record.channel_id] = counts.get(record.channel_id, 0) + 1
                _extend_times(info, record.log_time, record.log_time)
            elif isinstance(record, Header):
                info.profile, info.library = record.profile, record.library
    for cid, channel in channels.items():
        topic = _topic_from_channel(channel, schemas.get(channel.schema_id))
        topic.message_count = counts.get(cid, 0)
        _merge_topic(info, topic)
    info.message_count += sum(counts.values())


def _extend_times(info: BagInfo, start_ns: int, end_ns: int) -> None:
    if info.message_count == 0 and info.start_ns == 0 and info.end_ns == 0:
        info.start_ns, info.end_ns = start_ns, end_ns
    else:
        info.start_ns = min(info.start_ns, start_ns)
        info.end_ns = max(info.end_ns, end_ns)


def _merge_topic(info: BagInfo, topic: TopicRecord) -> None:
    known = info.topics.get(topic.name)
    if known is None:
        info.topics[topic.name] = topic
    else:
        known.message_count += topic.message_count


def _summary_info(reader: SeekingReader, info: BagInfo) -> bool:
    """Add a complete file's summary to ``info``; False if it has no Statistics record."""
    summary = reader.get_summary()
    if summary is None or summary.statistics is None:
        return False
    try:
        header = reader.get_header()
        info.profile, info.library = header.profile, header.library
    except McapError:
        pass
    stats = summary.statistics
    for cid, channel in summary.channels.items():
        topic = _topic_from_channel(channel, summary.schemas.get(channel.schema_id))
        topic.message_count = stats.channel_message_counts.get(cid, 0)
        _merge_topic(info, topic)
    if stats.message_count:
        if info.message_count == 0:
            info.start_ns, info.end_ns = stats.message_start_time, stats.message_end_time
        else:
            _extend_times(info, stats.message_start_time, stats.message_end_time)
    info.message_count += stats.message_count
    info.chunk_count += stats.chunk_count
    return True


def read_bag_info(path: Path | str) -> BagInfo:
    """Topics, types, counts, times of a bag, from the MCAP summaries or by scanning.

    A file without a summary (its writer was killed) is scanned up to its last intact chunk;
    then ``has_summary`` is False, and ``complete`` False if it ended in a cut-off record.
    """
    files = bag_files(path)
    info = BagInfo(files=files)
    for file in files:
        info.size_bytes += file.stat().st_size
        with open(file, "rb") as stream:
            reader = _seeking_reader(stream)
            if reader is not None and _summary_info(reader, info):
                continue
        info.has_summary = False
        _scan_file(file, info)
    return info


def _message(schema: Schema | None, channel: Channel, message: McapMessage) -> BagMessage:
    return BagMessage(channel.topic, schema.name if schema else "", message.log_time,
                      message.publish_time, bytes(message.data), message.sequence)


def _iter_file(path: Path, topics: set[str] | None) -> Iterator[BagMessage]:
    """Messages of one file in log-time order (tolerates a file without summary)."""
    wanted = list(topics) if topics is not None else None
    with open(path, "rb") as stream:
        reader = _seeking_reader(stream)
        if reader is not None:
            for schema, channel, message in reader.iter_messages(topics=wanted,
                                                                 log_time_order=True):
                yield _message(schema, channel, message)
            return
        stream.seek(0)
        out: list[BagMessage] = []
        try:  # in file order: what was read before the cut-off is kept
            for schema, channel, message in NonSeekingReader(
                    stream, validate_crcs=True).iter_messages(topics=wanted,
                                                              log_time_order=False):
                out.append(_message(schema, channel, message))
        except _DAMAGE:
            pass
    out.sort(key=lambda m: m.log_time)
    yield from out


def iter_bag_messages(path: Path | str,
                      topics: Iterable[str] | None = None) -> Iterator[BagMessage]:
    """Every message of a bag (directory or file) in log-time order, optionally only ``topics``.

    Files without summary are read up to their last intact chunk (and sorted in memory).
    """
    wanted = set(topics) if topics is not None else None
    files = bag_files(path)
    iterators = [_iter_file(f, wanted) for f in files]
    if len(iterators) == 1:
        yield from iterators[0]
    else:
        yield from heapq.merge(*iterators, key=lambda m: m.log_time)


SUMMARY_FILE = "summary.json"
"""The run summary ``aostp cell --record DIR`` writes beside the bag, in DIR."""


def recording_namespace(path: Path | str) -> str:
    """The ROS namespace of the cell that made the recording ``path`` (a bag directory or one of
    its files): ``namespace`` of the run's ``summary.json``; ``"/"`` when the summary or the
    field is missing (a run without namespace, or one recorded before namespaces existed) or
    unreadable."""
    path = Path(path)
    folder = path if path.is_dir() else path.parent
    try:
        summary = json.loads((folder / SUMMARY_FILE).read_text(encoding="utf-8"))
        return topics.namespace(str(summary.get("namespace") or "/"))
    except (OSError, ValueError, AttributeError):
        return "/"


def iter_cell_messages(path: Path | str, names: Iterable[str],
                       namespace: str = "/") -> Iterator[BagMessage]:
    """The messages of the cell's topics ``names`` in a recording of a cell in ``namespace``,
    in log-time order, each with ``topic`` set to the name asked for: ``names`` are table
    names (:mod:`aostp_common.topics`), relative (``topics.BSM``) or in their root-namespace
    form (``"/cell/bsm"``); a relative name is looked up below ``namespace``
    (``/cellA/cell/bsm``), an absolute one of the table (``/diagnostics``) as it is. So a
    reader of a cell's topics reads a namespaced recording as one without namespace."""
    recorded: dict[str, str] = {}
    for name in names:
        root = topics.qualified(name)
        full = root if root in topics.ABSOLUTE_NAMES else topics.qualified(root[1:], namespace)
        recorded.setdefault(full, name)
    for m in iter_bag_messages(path, recorded):
        yield replace(m, topic=recorded[m.topic])


def format_time_ns(ns: int) -> str:
    """``ns`` since the epoch as local ``Mon DD YYYY HH:MM:SS.nnnnnnnnn (ns)`` (ros2 bag info)."""
    seconds, frac = divmod(int(ns), 1_000_000_000)
    stamp = time.strftime("%b %d %Y %H:%M:%S", time.localtime(seconds))
    return f"{stamp}.{frac:09d} ({ns})"
