"""Message definitions: the MCAP Schema text of a ROS 2 type, as ``ros2 bag record`` writes it.

rosbag2 MCAP format (Jazzy): one Schema per type, ``name`` = ``pkg/msg/Type``, ``encoding``
``ros2msg`` (MCAP registry, https://mcap.dev/spec/registry#ros2msg), else ``ros2idl``. The
text is built like rosbag2_cpp's ``LocalMessageDefinitionSource``
(ros2/rosbag2 ``docs/message_definition_encoding.md``): the root ``.msg`` verbatim, then every
dependency once, depth-first, sorted within one file, each after ``"\\n" + 80 "=" +
"\\nMSG: pkg/Type\\n"``; without a root ``.msg``, every ``.idl`` file after ``80 "=" +
"\\nIDL: pkg/msg/Type\\n"``. The files are looked up under ``share/<pkg>/`` of every prefix.

Kept by hand: neither ``mcap`` nor ``mcap_ros2`` builds definitions (``mcap_ros2`` only parses
them); this text is what rosbag2 writes, byte for byte, so tools see the same schema as for a
``ros2 bag record`` file.
"""

from __future__ import annotations

import os
import re
import sys
from collections.abc import Sequence
from pathlib import Path

from mcap.well_known import SchemaEncoding

SEPARATOR = "=" * 80
"""The line before every dependency's definition."""

PRIMITIVE_TYPES = frozenset({
    "bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16",
    "int32", "uint32", "int64", "uint64", "string", "wstring", "time", "duration",
})
"""Field types that are not messages (as rosbag2's LocalMessageDefinitionSource lists them)."""

_MSG_FIELD_TYPE = re.compile(r"(?:^|\n)\s*([a-zA-Z0-9_/]+)(?:\[[^\]]*\])?\s+")
_IDL_INCLUDE = re.compile(r'#include\s+"([a-zA-Z0-9_/]+)\.idl"')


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
        return SchemaEncoding.ROS2, _msg_definition(pkg, root, prefixes)
    root_idl = _find_share_file(pkg, kind, name, "idl", prefixes)
    if root_idl is not None:
        return SchemaEncoding.ROS2IDL, _idl_definition(f"{pkg}/{kind}/{name}", prefixes)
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
            out += f"\n{SEPARATOR}\nMSG: {dep}\n"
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
        parts.append(f"{SEPARATOR}\nIDL: {identifier}\n{text}")
        for dep in sorted(set(_IDL_INCLUDE.findall(text))):
            add(dep)

    add(root)
    return "\n".join(parts)
