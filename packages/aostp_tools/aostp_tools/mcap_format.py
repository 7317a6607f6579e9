"""rosbag2-compatible MCAP recording pieces, without rclpy.

What is here:

- :func:`message_definition`: the schema text of a ROS 2 type, built like rosbag2_cpp's
  ``LocalMessageDefinitionSource`` (root ``.msg`` verbatim, then every dependency once,
  depth-first, sorted within one file, each after ``"\\n" + 80 "=" + "\\nMSG: pkg/Type\\n"``);
  falls back to the ``.idl`` files (``ros2idl``) when a type has no ``.msg``.
- :class:`QosSpec`: one offered QoS profile as rosbag2 writes it (Jazzy, metadata version 9,
  string enums), to and from the YAML stored in ``offered_qos_profiles``.
- :func:`write_metadata_yaml`: the rosbag2 ``metadata.yaml`` (version 9) of a recording.
- :class:`BagWriter`: ``mcap.writer.Writer`` with profile ``ros2``, ``ros2msg`` schemas,
  ``cdr`` channels carrying ``offered_qos_profiles`` and ``topic_type_hash``, compressed chunks
  and a flush policy for crash safety (see below).
- :func:`read_bag_info` and :func:`iter_bag_messages`: readers for ``aostp bag info|play``
  that also accept a file whose writer was killed (no summary, no footer).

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
no DataEnd, no summary, no Footer. ``mcap.reader.make_reader`` on a seekable file returns a
``SeekingReader``, whose ``get_summary()`` raises ``McapError`` (no footer); its
``iter_messages`` then also fails. The non-seeking ``StreamReader`` reads the file linearly and
raises ``EndOfFile`` at the cut-off record; :func:`iter_bag_messages` and
:func:`read_bag_info` stop there and report ``complete=False``.
"""

from __future__ import annotations

import heapq
import io
import os
import re
import struct
import sys
import time
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, BinaryIO

import yaml
import zstandard
from mcap.exceptions import McapError
from mcap.reader import SeekingReader
from mcap.records import Channel, Chunk, Footer, Header, Schema
from mcap.records import Message as McapMessage
from mcap.stream_reader import StreamReader, breakup_chunk
from mcap.writer import CompressionType, Writer

MCAP_MAGIC = b"\x89MCAP0\r\n"
"""The 8 bytes every MCAP file starts with."""

LIBRARY = "aostp baggage_cell_sim recorder"
"""The MCAP Header ``library`` string of our files."""

DEFAULT_CHUNK_SIZE = 64 * 1024
"""Message bytes per chunk before it is written (uncompressed), bytes."""

DEFAULT_FLUSH_PERIOD_S = 0.5
"""The recorder writes the open chunk at least this often, s."""

METADATA_FILE = "metadata.yaml"
"""The rosbag2 metadata file of a bag directory."""

_SEPARATOR = "=" * 80
PRIMITIVE_TYPES = frozenset({
    "bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16",
    "int32", "uint32", "int64", "uint64", "string", "wstring", "time", "duration",
})
"""Field types that are not messages (as rosbag2's LocalMessageDefinitionSource lists them)."""

_MSG_FIELD_TYPE = re.compile(r"(?:^|\n)\s*([a-zA-Z0-9_/]+)(?:\[[^\]]*\])?\s+")
_IDL_INCLUDE = re.compile(r'#include\s+"([a-zA-Z0-9_/]+)\.idl"')

INFINITE_NS = 2**63 - 1
"""rmw's infinite duration (``RMW_DURATION_INFINITE``), ns."""


class BagError(ValueError):
    """Bad input for a bag tool: missing path, not an MCAP file, no usable data."""


# --- message definitions -----------------------------------------------------------------

def share_prefixes() -> list[Path]:
    """Prefixes to search for ``share/<pkg>/``: ``AMENT_PREFIX_PATH``, then ``sys.prefix``."""
    prefixes = [Path(p) for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p]
    prefixes.append(Path(sys.prefix))
    unique: list[Path] = []
    for prefix in prefixes:
        if prefix not in unique:
            unique.append(prefix)
    return unique


def split_type_name(type_name: str) -> tuple[str, str, str]:
    """``pkg/msg/Type`` or ``pkg/Type`` -> (pkg, interface kind, Type); kind defaults to ``msg``."""
    parts = type_name.strip().split("/")
    if len(parts) == 3 and all(parts):
        return parts[0], parts[1], parts[2]
    if len(parts) == 2 and all(parts):
        return parts[0], "msg", parts[1]
    raise ValueError(f"not a ROS 2 type name: {type_name!r} (expected pkg/msg/Type)")


def _find_share_file(pkg: str, kind: str, name: str, ext: str,
                     prefixes: Sequence[Path]) -> Path | None:
    for prefix in prefixes:
        path = prefix / "share" / pkg / kind / f"{name}.{ext}"
        if path.is_file():
            return path
    return None


def msg_dependencies(text: str, package: str) -> list[str]:
    """The message types a ``.msg`` text uses, as ``pkg/Type`` (spelled as in the field), sorted.

    An unqualified ``Foo`` means ``<package>/Foo``; primitive types are skipped. Uses the same
    regular expression as rosbag2, so comments and constants are ignored the same way.
    """
    deps: set[str] = set()
    for match in _MSG_FIELD_TYPE.finditer(text):
        type_name = match.group(1)
        if type_name in PRIMITIVE_TYPES:
            continue
        deps.add(type_name if "/" in type_name else f"{package}/{type_name}")
    return sorted(deps)


def _dedup_key(type_name: str) -> str:
    pkg, kind, name = split_type_name(type_name)
    return f"{pkg}/{kind}/{name}"


def message_definition(type_name: str,
                       prefixes: Sequence[Path] | None = None) -> tuple[str, str]:
    """(schema encoding, text) of ``type_name`` (``pkg/msg/Type``) as ``ros2 bag record`` writes it.

    ``ros2msg`` from the ``.msg`` files when the root has one, else ``ros2idl`` from the
    ``.idl`` files; ``("", "")`` when no definition is installed (rosbag2 then also records
    the topic, without a definition).
    """
    prefixes = list(prefixes) if prefixes is not None else share_prefixes()
    pkg, kind, name = split_type_name(type_name)
    root = _find_share_file(pkg, kind, name, "msg", prefixes)
    if root is not None:
        return "ros2msg", _msg_definition(pkg, root, prefixes)
    root_idl = _find_share_file(pkg, kind, name, "idl", prefixes)
    if root_idl is not None:
        return "ros2idl", _idl_definition(f"{pkg}/{kind}/{name}", prefixes)
    return "", ""


def _msg_definition(pkg: str, root: Path, prefixes: Sequence[Path]) -> str:
    seen: set[str] = set()

    def expand(package: str, text: str) -> str:
        out = text
        for dep in msg_dependencies(text, package):
            key = _dedup_key(dep)
            if key in seen:
                continue
            seen.add(key)
            dep_pkg, dep_kind, dep_name = split_type_name(dep)
            path = _find_share_file(dep_pkg, dep_kind, dep_name, "msg", prefixes)
            if path is None:
                raise FileNotFoundError(
                    f"definition of {dep} (used by {package}) not found under "
                    f"{', '.join(str(p / 'share') for p in prefixes)}")
            out += f"\n{_SEPARATOR}\nMSG: {dep}\n"
            out += expand(dep_pkg, path.read_text(encoding="utf-8"))
        return out

    return expand(pkg, root.read_text(encoding="utf-8"))


def _idl_definition(root: str, prefixes: Sequence[Path]) -> str:
    seen: set[str] = set()
    parts: list[str] = []

    def add(identifier: str) -> None:
        if identifier in seen:
            return
        seen.add(identifier)
        pkg, kind, name = split_type_name(identifier)
        path = _find_share_file(pkg, kind, name, "idl", prefixes)
        if path is None:
            raise FileNotFoundError(f"IDL definition of {identifier} not found")
        text = path.read_text(encoding="utf-8")
        parts.append(f"{_SEPARATOR}\nIDL: {identifier}\n{text}")
        for dep in sorted(set(_IDL_INCLUDE.findall(text))):
            add(dep)

    add(root)
    return "\n".join(parts)


# --- QoS ---------------------------------------------------------------------------------

def _duration(ns: int) -> dict[str, int]:
    ns = min(max(int(ns), 0), INFINITE_NS)
    return {"sec": ns // 1_000_000_000, "nsec": ns % 1_000_000_000}


def _duration_ns(value: Any) -> int:
    if isinstance(value, dict):
        return int(value.get("sec", 0)) * 1_000_000_000 + int(value.get("nsec", 0))
    return int(value or 0)


_V8_HISTORY = {0: "system_default", 1: "keep_last", 2: "keep_all", 3: "unknown"}
_V8_RELIABILITY = {0: "system_default", 1: "reliable", 2: "best_effort", 3: "unknown",
                   4: "best_available"}
_V8_DURABILITY = {0: "system_default", 1: "transient_local", 2: "volatile", 3: "unknown",
                  4: "best_available"}
_V8_LIVELINESS = {0: "system_default", 1: "automatic", 2: "manual_by_node",
                  3: "manual_by_topic", 4: "unknown", 5: "best_available"}


def _policy(value: Any, table: dict[int, str]) -> str:
    if isinstance(value, int):
        return table.get(value, "unknown")
    return str(value).lower()


@dataclass(frozen=True)
class QosSpec:
    """One offered QoS profile, spelled as rosbag2 (Jazzy) writes it: lower-case policy names.

    Durations are nanoseconds; ``INFINITE_NS`` is rmw's infinite duration. A publisher's
    offered profile reports ``history='unknown'`` and ``depth=0`` (DDS does not announce them).
    """

    history: str = "keep_last"
    depth: int = 10
    reliability: str = "reliable"
    durability: str = "volatile"
    deadline_ns: int = INFINITE_NS
    lifespan_ns: int = INFINITE_NS
    liveliness: str = "automatic"
    liveliness_lease_duration_ns: int = INFINITE_NS
    avoid_ros_namespace_conventions: bool = False

    def to_dict(self) -> dict[str, Any]:
        """The rosbag2 (metadata version 9) mapping of this profile."""
        return {
            "history": self.history,
            "depth": int(self.depth),
            "reliability": self.reliability,
            "durability": self.durability,
            "deadline": _duration(self.deadline_ns),
            "lifespan": _duration(self.lifespan_ns),
            "liveliness": self.liveliness,
            "liveliness_lease_duration": _duration(self.liveliness_lease_duration_ns),
            "avoid_ros_namespace_conventions": bool(self.avoid_ros_namespace_conventions),
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> QosSpec:
        """Parse one profile in the v9 string style or the v4-8 integer style."""
        return cls(
            history=_policy(data.get("history", "keep_last"), _V8_HISTORY),
            depth=int(data.get("depth", 0)),
            reliability=_policy(data.get("reliability", "reliable"), _V8_RELIABILITY),
            durability=_policy(data.get("durability", "volatile"), _V8_DURABILITY),
            deadline_ns=_duration_ns(data.get("deadline")),
            lifespan_ns=_duration_ns(data.get("lifespan")),
            liveliness=_policy(data.get("liveliness", "automatic"), _V8_LIVELINESS),
            liveliness_lease_duration_ns=_duration_ns(data.get("liveliness_lease_duration")),
            avoid_ros_namespace_conventions=bool(data.get("avoid_ros_namespace_conventions",
                                                          False)),
        )


def qos_profiles_yaml(profiles: Iterable[QosSpec]) -> str:
    """The ``offered_qos_profiles`` channel metadata: a YAML list, one entry per publisher."""
    items = [p.to_dict() for p in profiles]
    if not items:
        return ""
    return yaml.safe_dump(items, sort_keys=False, default_flow_style=None)


def parse_qos_profiles(text: Any) -> list[QosSpec]:
    """Parse ``offered_qos_profiles`` (a YAML string, or an already-parsed list); [] if empty."""
    data = yaml.safe_load(text) if isinstance(text, str) else text
    if not data:
        return []
    if not isinstance(data, list):
        raise ValueError(f"offered_qos_profiles is not a list: {text!r}")
    return [QosSpec.from_dict(item) for item in data if isinstance(item, dict)]


def playback_qos(profiles: Sequence[QosSpec]) -> QosSpec:
    """The QoS to replay a topic with, adapted from its recorded offers like rosbag2 does.

    Reliable only if every publisher offered reliable, transient-local only if every one
    offered transient-local; keep-last with the largest recorded depth (at least 10).
    """
    if not profiles:
        return QosSpec()
    reliable = all(p.reliability == "reliable" for p in profiles)
    latched = all(p.durability == "transient_local" for p in profiles)
    depth = max([10, *(p.depth for p in profiles)])
    return QosSpec(history="keep_last", depth=depth,
                   reliability="reliable" if reliable else "best_effort",
                   durability="transient_local" if latched else "volatile")


# --- metadata.yaml -------------------------------------------------------------------------

@dataclass
class TopicRecord:
    """One recorded topic (a channel of the MCAP file) and its message count."""

    name: str
    type: str
    channel_id: int = 0
    offered_qos_profiles: str = ""
    type_description_hash: str = ""
    serialization_format: str = "cdr"
    schema_encoding: str = "ros2msg"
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


# --- writer --------------------------------------------------------------------------------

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
        self._writer.start(profile="ros2", library=library)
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

        ``definition`` is (encoding, text) from :func:`message_definition` (looked up if None).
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
            topic=name, message_encoding="cdr", schema_id=schema_id,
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


# --- readers -------------------------------------------------------------------------------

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
            return handle.read(len(MCAP_MAGIC)) == MCAP_MAGIC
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


def _summary_or_none(stream: BinaryIO) -> Any:
    try:
        return SeekingReader(stream).get_summary()
    except (McapError, OSError, ValueError, EOFError, KeyError, StopIteration):
        return None


def _topic_from_channel(channel: Channel, schema: Schema | None) -> TopicRecord:
    return TopicRecord(
        name=channel.topic, type=schema.name if schema else "", channel_id=channel.id,
        offered_qos_profiles=channel.metadata.get("offered_qos_profiles", ""),
        type_description_hash=channel.metadata.get("topic_type_hash", ""),
        serialization_format=channel.message_encoding,
        schema_encoding=schema.encoding if schema else "")


_DAMAGE: tuple[type[BaseException], ...] = (
    McapError, EOFError, ValueError, OSError, KeyError, IndexError, struct.error, RuntimeError,
    zstandard.ZstdError)
"""What reading a cut-off or damaged MCAP tail can raise."""


def scan_records(stream: BinaryIO) -> Iterator[Any]:
    """Every record of an MCAP stream read linearly, chunks opened; stops quietly at a cut-off.

    Chunk CRCs are checked, so every record yielded comes from an intact chunk. The last
    yielded value is ``("end", complete)`` with ``complete`` False when the file ended in an
    incomplete record (or garbage) instead of a Footer.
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
        # EndOfFile (an McapError) or struct.error at a cut-off record, CRCValidationError
        # (a ValueError) or a decompression error for a damaged chunk: what came before is
        # intact (chunk CRCs checked).
        complete = False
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
                _extend_times(info, record.log_time)
            elif isinstance(record, Header):
                info.profile, info.library = record.profile, record.library
    for cid, channel in channels.items():
        topic = _topic_from_channel(channel, schemas.get(channel.schema_id))
        topic.message_count = counts.get(cid, 0)
        _merge_topic(info, topic)
    info.message_count += sum(counts.values())


def _extend_times(info: BagInfo, log_time: int) -> None:
    if info.message_count == 0 and info.start_ns == 0 and info.end_ns == 0:
        info.start_ns = info.end_ns = log_time
    else:
        info.start_ns = min(info.start_ns, log_time)
        info.end_ns = max(info.end_ns, log_time)


def _merge_topic(info: BagInfo, topic: TopicRecord) -> None:
    known = info.topics.get(topic.name)
    if known is None:
        info.topics[topic.name] = topic
    else:
        known.message_count += topic.message_count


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
            summary = _summary_or_none(stream)
            if summary is not None and summary.statistics is not None:
                try:
                    header = SeekingReader(stream).get_header()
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
                        info.start_ns, info.end_ns = (stats.message_start_time,
                                                      stats.message_end_time)
                    else:
                        info.start_ns = min(info.start_ns, stats.message_start_time)
                        info.end_ns = max(info.end_ns, stats.message_end_time)
                info.message_count += stats.message_count
                info.chunk_count += stats.chunk_count
                continue
        info.has_summary = False
        _scan_file(file, info)
    return info


def _iter_file(path: Path, topics: set[str] | None) -> Iterator[BagMessage]:
    """Messages of one file in log-time order (tolerates a file without summary)."""
    with open(path, "rb") as stream:
        summary = _summary_or_none(stream)
        if summary is not None and summary.chunk_indexes:
            stream.seek(0)
            reader = SeekingReader(stream)
            for schema, channel, message in reader.iter_messages(
                    topics=list(topics) if topics is not None else None, log_time_order=True):
                yield BagMessage(channel.topic, schema.name if schema else "", message.log_time,
                                 message.publish_time, bytes(message.data), message.sequence)
            return
        stream.seek(0)
        data = stream.read()
    schemas: dict[int, Schema] = {}
    channels: dict[int, Channel] = {}
    out: list[BagMessage] = []
    for record in scan_records(io.BytesIO(data)):
        if isinstance(record, Schema):
            schemas[record.id] = record
        elif isinstance(record, Channel):
            channels[record.id] = record
        elif isinstance(record, McapMessage):
            channel = channels.get(record.channel_id)
            if channel is None or (topics is not None and channel.topic not in topics):
                continue
            schema = schemas.get(channel.schema_id)
            out.append(BagMessage(channel.topic, schema.name if schema else "", record.log_time,
                                  record.publish_time, bytes(record.data), record.sequence))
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


def format_time_ns(ns: int) -> str:
    """``ns`` since the epoch as local ``Mon DD YYYY HH:MM:SS.nnnnnnnnn (ns)`` (ros2 bag info)."""
    seconds, frac = divmod(int(ns), 1_000_000_000)
    stamp = time.strftime("%b %d %Y %H:%M:%S", time.localtime(seconds))
    return f"{stamp}.{frac:09d} ({ns})"
