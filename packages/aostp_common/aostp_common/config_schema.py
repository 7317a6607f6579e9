"""One configuration schema for every YAML file of the project (pure Python, no ROS).

A configuration is a tree of frozen dataclasses. Every field says in its metadata
(:func:`setting`) its unit (``"unit"``), its valid range (``"range"``, a :class:`Range`), where
it sits in the YAML file (``"key"``: a dotted path relative to the dataclass's own mapping,
default the field name; ``""`` = a nested dataclass read from the same mapping) and, for the
constants several packages share, that it is taken from ``cell_constants.yaml`` (``"shared"``:
the constant's name; the file must not repeat it) or defaults to one (``"default_from"``).

:func:`build` is the one validator: it turns a parsed YAML mapping into the dataclass tree and
refuses unknown keys, missing keys, wrong types and out-of-range values with one
:class:`ConfigError` whose text names the file, the dotted key path and what was expected
(type, unit, range). Rules between fields live in a dataclass's ``check_config()`` method,
which raises :class:`Invalid` (a field name or a relative key, and what is wrong).
:func:`check_instance` applies the same rules to a dataclass built in code.

Supported field types: ``float``, ``int``, ``bool``, ``str``, ``Literal[...]``, fixed tuples
(``tuple[float, float, float]``), ``tuple[X, ...]``, ``Mapping[K, V]``, nested dataclasses and
unions of these (``str | tuple[float, float, float]``). Range, unit and choices apply to the
scalars, to the elements of tuples and to the values of mappings.

:class:`CellConstants` (``config/cell_constants.yaml``) holds the constants of the cell that
several packages use: the stage-1 correction time t_1, the category prior of the bag mass,
the pick-up dwell, the motor voltage limit, the cell's payload limit and the chance-constraint
probability alpha. They are defined there once; the planner, estimator, cell and check-in
loaders take them from it (:func:`cell_constants`).
"""

from __future__ import annotations

import collections.abc
import dataclasses
import math
import re
import types
import typing
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import cache, lru_cache
from pathlib import Path
from types import MappingProxyType
from typing import Any, Literal, NamedTuple, TypeVar

import yaml

CONFIG_DIR = Path(__file__).resolve().parent / "config"
"""The folder of the shared configuration files."""
CONSTANTS_FILE = CONFIG_DIR / "cell_constants.yaml"
"""The version-controlled shared constants."""

T = TypeVar("T")


class ConfigError(ValueError):
    """A configuration file or value is missing, unknown, of the wrong type or out of range.

    The one error class of every YAML loader of the project; the text names the dotted key
    path, what was expected (type, unit, range) and the file.
    """


class Invalid(Exception):
    """Raised by ``check_config()``: ``key`` is a field name or a dotted key relative to the
    dataclass ("" = the dataclass's own section); ``message`` says what is wrong."""

    def __init__(self, key: str, message: str) -> None:
        super().__init__(message)
        self.key = key
        self.message = message


class Range(NamedTuple):
    """A valid interval: ``lo``/``hi`` (None = unbounded), closed unless ``*_open``."""

    lo: float | None = None
    hi: float | None = None
    lo_open: bool = False
    hi_open: bool = False

    def admits(self, value: float) -> bool:
        """True if ``value`` lies in the interval."""
        if self.lo is not None and (value < self.lo or (self.lo_open and value == self.lo)):
            return False
        return not (self.hi is not None
                    and (value > self.hi or (self.hi_open and value == self.hi)))

    def __str__(self) -> str:
        left = "(" if self.lo is None or self.lo_open else "["
        right = ")" if self.hi is None or self.hi_open else "]"
        lo = "-inf" if self.lo is None else f"{self.lo:g}"
        hi = "inf" if self.hi is None else f"{self.hi:g}"
        return f"{left}{lo}, {hi}{right}"


POSITIVE = Range(0.0, None, lo_open=True)
"""(0, inf)"""
NONNEGATIVE = Range(0.0, None)
"""[0, inf)"""
PROBABILITY = Range(0.0, 1.0, lo_open=True, hi_open=True)
"""(0, 1)"""


def at_least(minimum: float) -> Range:
    """[minimum, inf)"""
    return Range(minimum, None)


def _as_range(value: Range | tuple | None) -> Range | None:
    if value is None or isinstance(value, Range):
        return value
    return Range(*value)


def setting(unit: str = "", valid_range: Range | tuple | None = None, *, key: str | None = None,
            shared: str | None = None, default_from: str | None = None,
            choices: Sequence[Any] | None = None, pattern: str | None = None,
            what: str | None = None, keys: Sequence[Any] | None = None, all_keys: bool = True,
            optional: bool = False, doc: str = "", **field_kwargs: Any) -> Any:
    """A dataclass field with its schema in the metadata.

    unit / valid_range: of the value (of each element of a tuple, of each value of a mapping);
    key: dotted YAML path relative to the dataclass's mapping (default: the field name; ""
    for a nested dataclass whose keys sit in the same mapping); shared: the field is the
    :class:`CellConstants` field of that name and must not appear in the file;
    default_from: a :class:`CellConstants` field used when the key is absent; choices: the
    allowed values; pattern: a regular expression a string must match fully (``what``
    describes it); keys / all_keys: the allowed keys of a mapping, all of them required
    unless ``all_keys`` is false; optional: the key may be absent (the field's default then
    applies; otherwise every key is required, whatever the Python default). ``field_kwargs``
    go to :func:`dataclasses.field` (default, default_factory, compare, ...).
    """
    metadata = {
        "unit": unit, "range": _as_range(valid_range), "key": key, "shared": shared,
        "default_from": default_from, "choices": tuple(choices) if choices is not None else None,
        "pattern": pattern, "what": what, "keys": tuple(keys) if keys is not None else None,
        "all_keys": all_keys, "optional": optional, "doc": doc,
    }
    return field(metadata=metadata, **field_kwargs)


# -- the shared constants --------------------------------------------------------------------
@dataclass(frozen=True)
class CellConstants:
    """Constants of the cell that several packages use (``config/cell_constants.yaml``)."""

    t_1_s: float = setting("s", POSITIVE, doc="stage-1 correction time after the motion "
                           "start t_0")
    prior_mean_kg: float = setting("kg", POSITIVE, doc="category prior of the bag mass: mean")
    prior_sigma_kg: float = setting("kg", POSITIVE, doc="category prior of the bag mass: "
                                    "standard deviation")
    pickup_dwell_s: float = setting("s", NONNEGATIVE, doc="pick-up dwell (strapping)")
    u_max_v: float = setting("V", POSITIVE, doc="motor voltage limit |u| <= u_max")
    max_mass_kg: float = setting("kg", POSITIVE, doc="the cell's payload limit")
    flight_weight_max_kg: float = setting("kg", POSITIVE, doc="the largest BSM weight the "
                                          "flight statistics count")
    alpha: float = setting("1", PROBABILITY, doc="chance-constraint probability: every torque "
                           "within its limit")
    diagnostics_period_s: float = setting("s", Range(0.01, 60.0), doc="period of every node's "
                                          "periodic status on /diagnostics (steady clock)",
                                          default=1.0)

    def check_config(self) -> None:
        if self.prior_mean_kg > self.max_mass_kg:
            raise Invalid("prior_mean_kg", f"must be <= max_mass_kg ({self.max_mass_kg:g} kg), "
                          f"got {self.prior_mean_kg:g}")


def load_cell_constants(path: Path | str | None = None) -> CellConstants:
    """Load ``cell_constants.yaml`` (default: the packaged file)."""
    return load(CellConstants, path if path is not None else CONSTANTS_FILE,
                root="cell_constants", constants=None)


@lru_cache(maxsize=1)
def cell_constants() -> CellConstants:
    """The version-controlled shared constants (cached)."""
    return load_cell_constants()


# -- reading and building ----------------------------------------------------------------------
def read_yaml(path: Path | str) -> Mapping[Any, Any]:
    """The mapping in a YAML file; ConfigError if it is missing, unreadable, not YAML or no
    mapping."""
    file = Path(path)
    try:
        text = file.read_text(encoding="utf-8")
    except FileNotFoundError as exc:
        raise ConfigError(f"config file {file} is missing") from exc
    except OSError as exc:
        raise ConfigError(f"cannot read config file {file}: {exc}") from exc
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise ConfigError(f"config file {file} is not valid YAML: {exc}") from exc
    if not isinstance(data, Mapping):
        raise ConfigError(f"config file {file} must hold a mapping, got {data!r}")
    return data


def build(cls: type[T], data: Any, *, root: str = "", source: Path | str | None = None,
          constants: CellConstants | None = None) -> T:
    """Validate ``data`` (a parsed YAML mapping) into an instance of the dataclass ``cls``.

    root: the key path of ``data`` in messages (e.g. ``"checkin"``); source: the file named
    in messages; constants: the shared constants (default :func:`cell_constants`).
    """
    return _Builder(source, constants).dataclass(cls, data, root)


def load(cls: type[T], path: Path | str, *, root: str,
         constants: CellConstants | None = None) -> T:
    """:func:`read_yaml` + :func:`build`."""
    return build(cls, read_yaml(path), root=root, source=path, constants=constants)


def check_instance(obj: Any, *, root: str = "", source: str | None = None) -> None:
    """Apply the schema (types, ranges, choices, ``check_config``) to a dataclass built in
    code (e.g. by :func:`dataclasses.replace`); ConfigError names the key path."""
    _Builder(source, None).instance(obj, root)


def describe(tp: Any, meta: Mapping[str, Any] | None = None) -> str:
    """What a value of type ``tp`` with field metadata ``meta`` must be, in words."""
    return _describe(tp, meta or {}, plural=False)


def field_key(f: dataclasses.Field) -> str:
    """The YAML key (dotted, relative) of a field."""
    key = f.metadata.get("key")
    return f.name if key is None else key


def _join(path: str, key: Any) -> str:
    key = str(key)
    if not key:
        return path
    return f"{path}.{key}" if path else key


@cache
def _hints(cls: type) -> dict[str, Any]:
    return typing.get_type_hints(cls)


def _is_union(tp: Any) -> bool:
    return typing.get_origin(tp) in (typing.Union, types.UnionType)


def _is_mapping(tp: Any) -> bool:
    return typing.get_origin(tp) in (collections.abc.Mapping, dict, typing.Mapping)


def _fmt(values: Sequence[Any]) -> str:
    return ", ".join(repr(v) if isinstance(v, str) else str(v) for v in values)


def _describe(tp: Any, meta: Mapping[str, Any], plural: bool) -> str:
    rng, unit = meta.get("range"), meta.get("unit") or ""
    choices = meta.get("choices")
    origin = typing.get_origin(tp)
    if _is_union(tp):
        parts = [_describe(a, meta, plural) for a in typing.get_args(tp) if a is not type(None)]
        return " or ".join(parts)
    if origin is Literal:
        choices = typing.get_args(tp)
    if origin is Literal or (choices is not None and tp in (int, float, str)
                             and _choices_for(tp, choices) is not None):
        return f"{'each ' if plural else ''}one of {_fmt(choices)}"
    if tp is bool:
        return "true or false"
    if tp in (int, float):
        text = ("integers" if plural else "an integer") if tp is int else \
            ("numbers" if plural else "a number")
        if rng is not None:
            text += f" in {rng}"
        return f"{text} [{unit}]" if unit and unit != "1" else text
    if tp is str:
        if meta.get("what"):
            return meta["what"]
        if meta.get("pattern"):
            return f"{'strings' if plural else 'a string'} matching {meta['pattern']}"
        return "strings" if plural else "a string"
    if origin is tuple:
        args = typing.get_args(tp)
        if len(args) == 2 and args[1] is Ellipsis:
            return f"a list of {_describe(args[0], meta, True)}"
        return f"a list of {len(args)} {_describe(args[0], meta, True)}"
    if dataclasses.is_dataclass(tp) or _is_mapping(tp):
        return "mappings" if plural else "a mapping"
    return getattr(tp, "__name__", str(tp))


class _Builder:
    def __init__(self, source: Path | str | None, constants: CellConstants | None) -> None:
        self.source = source
        self._constants = constants

    # -- errors -------------------------------------------------------------------------------
    def fail(self, path: str, problem: str) -> ConfigError:
        where = f" ({self.source})" if self.source else ""
        return ConfigError(f"config parameter '{path}' {problem}{where}")

    def wrong(self, path: str, tp: Any, meta: Mapping[str, Any], value: Any) -> ConfigError:
        return self.fail(path, f"must be {_describe(tp, meta, False)}, got {value!r}")

    @property
    def constants(self) -> CellConstants:
        if self._constants is None:
            self._constants = cell_constants()
        return self._constants

    def constant(self, name: str) -> Any:
        return getattr(self.constants, name)

    # -- dataclasses --------------------------------------------------------------------------
    def dataclass(self, cls: type[T], data: Any, path: str, *, inline: bool = False) -> T:
        if not isinstance(data, Mapping):
            raise self.fail(path, f"must be a mapping (a section of keys), got {data!r}")
        if not inline:
            self.unknown(data, _tree(cls), path)
        values = {f.name: self.field(cls, f, data, path) for f in dataclasses.fields(cls)
                  if f.init}
        obj = cls(**values)
        self.check(obj, path)
        return obj

    def field(self, cls: type, f: dataclasses.Field, data: Mapping[Any, Any], path: str) -> Any:
        meta = f.metadata
        key = field_key(f)
        fpath = _join(path, key)
        tp = _hints(cls)[f.name]
        if meta.get("shared"):
            if key and _lookup(data, key)[0]:
                raise self.fail(fpath, f"is a shared constant, defined once as "
                                f"'{meta['shared']}' in cell_constants.yaml: remove it here")
            return self.constant(meta["shared"])
        if key == "":
            return self.dataclass(tp, data, path, inline=True)
        found, value = _lookup(data, key)
        if not found:
            if meta.get("default_from"):
                return self.constant(meta["default_from"])
            if meta.get("optional"):
                return _default(f)
            if dataclasses.is_dataclass(tp) and _all_implicit(tp):
                return self.dataclass(tp, {}, fpath)
            raise self.fail(fpath, f"is missing (expected {_describe(tp, meta, False)})")
        return self.value(tp, value, fpath, meta)

    def unknown(self, data: Mapping[Any, Any], tree: dict[str, Any], path: str) -> None:
        for key, value in data.items():
            if key not in tree:
                known = ", ".join(k for k, v in tree.items() if v is not _SHARED)
                raise self.fail(_join(path, key), f"is not a known parameter (known here: "
                                f"{known or 'none'})")
            sub = tree[key]
            if isinstance(sub, dict):
                if not isinstance(value, Mapping):
                    raise self.fail(_join(path, key), f"must be a mapping (a section of keys), "
                                    f"got {value!r}")
                self.unknown(value, sub, _join(path, key))

    def check(self, obj: Any, path: str) -> None:
        hook = getattr(obj, "check_config", None)
        if hook is None:
            return
        try:
            hook()
        except Invalid as exc:
            names = {f.name: field_key(f) for f in dataclasses.fields(obj)}
            raise self.fail(_join(path, names.get(exc.key, exc.key)), exc.message) from None

    def instance(self, obj: Any, path: str) -> None:
        cls = type(obj)
        for f in dataclasses.fields(cls):
            meta, tp = f.metadata, _hints(cls)[f.name]
            fpath = _join(path, field_key(f))
            name = meta.get("shared")
            if name:
                const = {c.name: c for c in dataclasses.fields(CellConstants)}[name]
                meta, tp = const.metadata, _hints(CellConstants)[name]
            self.value(tp, getattr(obj, f.name), fpath, meta)
        self.check(obj, path)

    # -- values ---------------------------------------------------------------------------------
    def value(self, tp: Any, value: Any, path: str, meta: Mapping[str, Any]) -> Any:
        origin = typing.get_origin(tp)
        if tp is Any:
            return value
        if _is_union(tp):
            args = typing.get_args(tp)
            if value is None and type(None) in args:
                return None
            for alt in args:
                if alt is type(None):
                    continue
                try:
                    return self.value(alt, value, path, meta)
                except ConfigError:
                    continue
            raise self.wrong(path, tp, meta, value)
        if dataclasses.is_dataclass(tp):
            if isinstance(value, tp):
                self.instance(value, path)
                return value
            return self.dataclass(tp, value, path)
        if origin is Literal:
            if value not in typing.get_args(tp) or isinstance(value, bool):
                raise self.wrong(path, tp, meta, value)
            return value
        if tp is bool:
            if not isinstance(value, bool):
                raise self.wrong(path, tp, meta, value)
            return value
        if tp in (int, float):
            return self.number(tp, value, path, meta)
        if tp is str:
            return self.text(value, path, meta)
        if origin is tuple:
            return self.sequence(tp, value, path, meta)
        if _is_mapping(tp):
            return self.mapping(tp, value, path, meta)
        raise TypeError(f"config schema: unsupported type {tp!r} of '{path}'")

    def number(self, tp: type, value: Any, path: str, meta: Mapping[str, Any]) -> Any:
        ok = not isinstance(value, bool) and isinstance(value, int if tp is int else (int, float))
        if ok and tp is float:
            ok = math.isfinite(value)
        rng, choices = meta.get("range"), _choices_for(tp, meta.get("choices"))
        if (not ok or (rng is not None and not rng.admits(value))
                or (choices is not None and value not in choices)):
            raise self.wrong(path, tp, meta, value)
        return int(value) if tp is int else float(value)

    def text(self, value: Any, path: str, meta: Mapping[str, Any]) -> str:
        choices, pattern = _choices_for(str, meta.get("choices")), meta.get("pattern")
        if (not isinstance(value, str) or (choices is not None and value not in choices)
                or (pattern is not None and not re.fullmatch(pattern, value))):
            raise self.wrong(path, str, meta, value)
        return value

    def sequence(self, tp: Any, value: Any, path: str, meta: Mapping[str, Any]) -> tuple:
        args = typing.get_args(tp)
        variable = len(args) == 2 and args[1] is Ellipsis
        if isinstance(value, (str, bytes)) or not isinstance(value, Sequence) or \
                (not variable and len(value) != len(args)):
            raise self.wrong(path, tp, meta, value)
        element = (lambda i: args[0]) if variable else (lambda i: args[i])  # noqa: E731
        return tuple(self.value(element(i), v, f"{path}[{i}]", meta) for i, v in enumerate(value))

    def mapping(self, tp: Any, value: Any, path: str, meta: Mapping[str, Any]) -> Mapping:
        if not isinstance(value, Mapping):
            raise self.wrong(path, tp, meta, value)
        key_type, value_type = typing.get_args(tp)
        allowed = meta.get("keys")
        out: dict[Any, Any] = {}
        for k, v in value.items():
            if key_type is int:
                if isinstance(k, bool) or not isinstance(k, int):
                    raise self.fail(path, f"must have integer keys, got the key {k!r}")
                kk: Any = k
            else:
                kk = str(k)
            if allowed is not None and kk not in allowed:
                raise self.fail(path, f"has the key {k!r}; allowed keys: {_fmt(allowed)}")
            out[kk] = self.value(value_type, v, _join(path, k), meta)
        if allowed is not None and meta.get("all_keys", True):
            missing = [k for k in allowed if k not in out]
            if missing:
                raise self.fail(path, f"must have every key {_fmt(allowed)}; missing "
                                f"{_fmt(missing)}")
        return MappingProxyType(out)


_SHARED = object()


def _choices_for(tp: type, choices: Sequence[Any] | None) -> Sequence[Any] | None:
    """The choices that apply to values of ``tp`` (strings to str, numbers to numbers: in a
    union such as ``str | tuple[float, float, float]`` each alternative keeps its own)."""
    if choices is None:
        return None
    if tp is str:
        return choices if all(isinstance(c, str) for c in choices) else None
    return choices if not any(isinstance(c, str) for c in choices) else None


@cache
def _tree(cls: type) -> dict[str, Any]:
    """The keys a dataclass's mapping may hold: nested dicts, leaves None (shared: _SHARED)."""
    tree: dict[str, Any] = {}
    for f in dataclasses.fields(cls):
        key = field_key(f)
        if key == "":
            _merge(tree, _tree(_hints(cls)[f.name]))
            continue
        *parents, leaf = key.split(".")
        node = tree
        for part in parents:
            node = node.setdefault(part, {})
        node[leaf] = _SHARED if f.metadata.get("shared") else None
    return tree


def _merge(into: dict[str, Any], other: dict[str, Any]) -> None:
    for key, value in other.items():
        if isinstance(value, dict) and isinstance(into.get(key), dict):
            _merge(into[key], value)
        else:
            into[key] = value


def _lookup(data: Mapping[Any, Any], key: str) -> tuple[bool, Any]:
    node: Any = data
    for part in key.split("."):
        if not isinstance(node, Mapping) or part not in node:
            return False, None
        node = node[part]
    return True, node


def _default(f: dataclasses.Field) -> Any:
    if f.default is not dataclasses.MISSING:
        return f.default
    if f.default_factory is not dataclasses.MISSING:
        return f.default_factory()
    raise TypeError(f"config schema: optional field {f.name!r} has no default")


def _all_implicit(cls: type) -> bool:
    """True if no key of ``cls`` has to be in the file (all shared, defaulted or optional)."""
    return all(f.metadata.get("shared") or f.metadata.get("default_from")
               or f.metadata.get("optional") for f in dataclasses.fields(cls))
