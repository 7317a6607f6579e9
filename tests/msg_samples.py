"""Messages with every field set to a distinct, deterministic value, and a deep comparison.

Used by the in-process and the multi-process tests (also from helper processes), so both
sides can build the same expected message.
"""

from __future__ import annotations

import importlib
import itertools
from typing import Any

import numpy as np

CUSTOM_MESSAGES = (
    "BaggageSourceMessage",
    "BagEvent",
    "CycleReport",
    "EndPositionCorrection",
    "MassDistribution",
    "MassEstimate",
    "PlannerStatus",
    "SplineTrajectory",
)
_INT_LIMITS = {"octet": 255, "uint8": 255, "int8": 127, "char": 127, "uint16": 65535,
               "int16": 32767, "uint32": 2**32 - 1, "int32": 2**31 - 1,
               "uint64": 2**64 - 1, "int64": 2**63 - 1}
_FLOATS = {"float", "double", "long double"}


def message_class(name: str) -> type:
    """``aostp_msgs.msg.<name>``, or a qualified ``pkg/msg/Name`` / ``pkg/Name`` type."""
    if "/" not in name:
        return getattr(importlib.import_module("aostp_msgs.msg"), name)
    parts = name.split("/")
    return getattr(importlib.import_module(f"{parts[0]}.msg"), parts[-1])


def _scalar(base: str, counter: itertools.count, name: str) -> Any:
    k = next(counter)
    if base == "boolean":
        return True  # the default is False, so True shows the field was carried
    if base in _FLOATS:
        return k + 0.25
    if base in _INT_LIMITS:
        return k % (_INT_LIMITS[base] + 1)
    if base in ("string", "wstring") or base.startswith(("string<", "wstring<")):
        return f"{name}-{k}"
    raise TypeError(f"unsupported field type {base!r}")


def _value(type_str: str, counter: itertools.count, name: str) -> Any:
    if type_str.startswith("sequence<"):
        inner = type_str[len("sequence<"):-1].split(",")[0]
        return [_value(inner, counter, f"{name}{i}") for i in range(3)]
    if type_str.endswith("]"):
        inner, size = type_str[:-1].split("[")
        return [_value(inner, counter, f"{name}{i}") for i in range(int(size))]
    if "/" in type_str:
        return filled(message_class(type_str), counter)
    return _scalar(type_str, counter, name)


def filled(cls: type, counter: itertools.count | None = None) -> Any:
    """An instance of message class ``cls`` with every field (recursively) set, all distinct."""
    counter = counter if counter is not None else itertools.count(1)
    msg = cls()
    for field, type_str in cls.get_fields_and_field_types().items():
        if field == "nanosec":  # builtin_interfaces/Time: must stay below 1e9
            setattr(msg, field, next(counter))
            continue
        setattr(msg, field, _value(type_str, counter, field))
    return msg


def differences(expected: Any, actual: Any, path: str = "") -> list[str]:
    """Every field path where ``actual`` differs from ``expected`` (empty if equal)."""
    if hasattr(expected, "get_fields_and_field_types"):
        out: list[str] = []
        for field in expected.get_fields_and_field_types():
            out += differences(getattr(expected, field), getattr(actual, field), f"{path}.{field}")
        return out
    if isinstance(expected, (list, tuple, np.ndarray)):
        if len(expected) != len(actual):
            return [f"{path}: length {len(actual)} != {len(expected)}"]
        out = []
        for i, (e, a) in enumerate(zip(expected, actual, strict=True)):
            out += differences(e, a, f"{path}[{i}]")
        return out
    return [] if expected == actual else [f"{path}: {actual!r} != {expected!r}"]
