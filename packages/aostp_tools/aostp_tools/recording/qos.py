"""Offered QoS profiles as rosbag2 stores them, and the QoS to replay a topic with.

rosbag2 MCAP format (Jazzy): every Channel carries ``metadata["offered_qos_profiles"]``, a
YAML list with one profile per publisher of the topic (required by the MCAP ``ros2`` profile,
https://mcap.dev/spec/registry#ros2 ; foxglove/mcap#741). Metadata version 9 spells the
policies as lower-case strings and durations as ``{sec, nsec}``; bags of versions 4-8 use the
integer enums; rosbag2 reads both styles, and so does :meth:`QosSpec.from_dict`. The same
list, parsed, is ``topic_metadata.offered_qos_profiles`` in ``metadata.yaml``.

Kept by hand: neither ``mcap`` nor ``mcap_ros2`` knows about QoS (``mcap_ros2``'s writer
registers channels with no metadata at all). The rclpy ``QoSProfile`` conversions are in
:mod:`aostp_tools.recorder_node` (this module does not import rclpy).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import yaml

INFINITE_NS = 2**63 - 1
"""rmw's infinite duration (``RMW_DURATION_INFINITE``), ns."""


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
