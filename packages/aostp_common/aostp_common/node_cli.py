"""Command-line habits shared by every executable of the cell: ``--help``, ``--version`` and
one-line errors, answered before ROS starts (no ``rclpy.init``, no DDS traffic).

- :class:`OneLineArgumentParser`: an argparse parser whose bad-argument error is one line on
  stderr (``PROG: error: REASON (see --help)``) with exit code 2, instead of usage + error;
  its subparsers inherit it (the ``aostp`` command and the node executables).
- :func:`handle_node_cli`: the first thing a node's main does. It looks only at the
  arguments outside ``--ros-args ... [--]`` (those go to rclpy unchanged); ``-h/--help``
  prints what the node does (its module docstring's first paragraph) and its ROS parameters
  with defaults and ranges, ``--version`` the distribution's version (importlib.metadata).
- :func:`parameter_rows`: the parameter table of a node module, read from its source (the
  ``declare(self, NAME, DEFAULT, TEXT, int_range=..., ...)`` calls of
  :mod:`aostp_common.node_params`, ``declare_faults``, ``declare_parameter``), so the help
  cannot drift from the code. A default or range that needs the running node (``cfg.x``) is
  shown as its expression.
"""

from __future__ import annotations

import argparse
import ast
import enum
import inspect
import re
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from importlib.metadata import PackageNotFoundError, version
from types import ModuleType
from typing import Any, NoReturn

ROS_ARGS = "--ros-args"
ROS_ARGS_END = "--"
DECLARE_FUNCTIONS = ("declare", "d", "declare_parameter")
"""Calls read as parameter declarations (``d`` is the controller's local shorthand)."""
RANGE_KEYWORDS = ("int_range", "float_range", "choices")


class OneLineArgumentParser(argparse.ArgumentParser):
    """argparse, but a bad argument is one line on stderr and exit code 2."""

    def error(self, message: str) -> NoReturn:
        """Print ``PROG: error: MESSAGE (see --help)`` and exit 2 (argparse's code)."""
        self.exit(2, f"{self.prog}: error: {message} (see --help)\n")


@dataclass(frozen=True)
class ParameterRow:
    """One ROS parameter for ``--help``: name, default, description, allowed values (text)."""

    name: str
    default: str
    description: str = ""
    allowed: str = ""


def split_ros_args(argv: Sequence[str]) -> tuple[list[str], list[str]]:
    """``argv`` (without the program name) -> (own arguments, ROS arguments).

    ROS arguments are every ``--ros-args`` section up to a ``--`` or the end (rcl's syntax);
    the ``--ros-args`` and ``--`` markers stay in the ROS part. Example:
    ``["--help", "--ros-args", "-p", "x:=1"]`` -> (["--help"], ["--ros-args", "-p", "x:=1"]).
    """
    own: list[str] = []
    ros: list[str] = []
    inside = False
    for arg in argv:
        if arg == ROS_ARGS:
            inside = True
            ros.append(arg)
        elif inside and arg == ROS_ARGS_END:
            inside = False
            ros.append(arg)
        elif inside:
            ros.append(arg)
        else:
            own.append(arg)
    return own, ros


def distribution_version(module_name: str) -> str:
    """The installed version of the distribution named like the module's top package."""
    dist = module_name.split(".")[0]
    try:
        return version(dist)
    except PackageNotFoundError:    # a source tree that is not installed
        return "unknown"


def _text(expr: ast.expr | None, namespace: dict[str, Any]) -> str:
    """The value of ``expr`` evaluated in the module's namespace, else its source text."""
    if expr is None:
        return ""
    try:
        value = eval(compile(ast.Expression(expr), "<parameter>", "eval"),  # noqa: S307
                     dict(namespace))
    except Exception:  # needs the running node (self, cfg, ...): show the expression
        return ast.unparse(expr)
    if isinstance(value, str):
        return value if value else "''"
    if isinstance(value, enum.Enum):       # a declared type without a value (rclpy)
        return f"unset, {value.name.lower()}"
    return repr(value)


def parameter_rows(module: ModuleType) -> list[ParameterRow]:
    """The ROS parameters a node module declares, in source order (see the module doc)."""
    try:
        tree = ast.parse(inspect.getsource(module))
    except (OSError, TypeError):
        return []
    namespace = vars(module)
    rows: list[ParameterRow] = []
    seen: set[str] = set()
    calls = sorted((n for n in ast.walk(tree) if isinstance(n, ast.Call)),
                   key=lambda n: (n.lineno, n.col_offset))
    for call in calls:
        func = call.func
        fname = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", "")
        if fname == "declare_faults":
            row = ParameterRow("faults", "''", "test/soak fault schedule 'BAG:KIND,...'")
        elif fname in DECLARE_FUNCTIONS:
            args = [a for a in call.args if not (isinstance(a, ast.Name) and a.id == "self")]
            if not args or not (isinstance(args[0], ast.Constant)
                                and isinstance(args[0].value, str)):
                continue
            keywords = {k.arg: k.value for k in call.keywords if k.arg}
            allowed = "; ".join(f"{k.removesuffix('_range') if k != 'choices' else 'one of'} "
                                f"{_text(keywords[k], namespace)}"
                                for k in RANGE_KEYWORDS if k in keywords)
            row = ParameterRow(args[0].value, _text(args[1] if len(args) > 1 else None,
                                                    namespace),
                               _text(args[2], namespace) if len(args) > 2 else "", allowed)
        else:
            continue
        if row.name not in seen:
            seen.add(row.name)
            rows.append(row)
    return rows


def _summary(module: ModuleType | None) -> str:
    """The first paragraph of the module docstring, reST roles as plain names."""
    doc = inspect.getdoc(module) if module is not None else None
    text = (doc or "").split("\n\n")[0].strip()
    return re.sub(r":\w+:`~?([^`]*\.)?([^`.]+)`", r"\2", text).replace("``", "")


def parameters_epilog(rows: Sequence[ParameterRow]) -> str:
    """The ``--help`` section listing ``rows``."""
    if not rows:
        return ""
    lines = ["ROS parameters (--ros-args -p NAME:=VALUE):"]
    for r in rows:
        extra = f" [{r.allowed}]" if r.allowed else ""
        lines.append(f"  {r.name} (default {r.default}){extra}")
        if r.description:
            lines.append(f"      {r.description}")
    return "\n".join(lines)


def node_parser(name: str, module: ModuleType | None,
                rows: Sequence[ParameterRow] | None = None,
                add_options: Callable[[argparse.ArgumentParser], None] | None = None,
                ) -> OneLineArgumentParser:
    """The parser of a node executable: ``--help``, ``--version``, the node's own options."""
    if rows is None:
        rows = parameter_rows(module) if module is not None else []
    parser = OneLineArgumentParser(
        prog=name, description=_summary(module),
        epilog=parameters_epilog(rows) + "\n\nROS arguments (--ros-args ... [--]) go to rclpy "
        "unchanged.", formatter_class=argparse.RawDescriptionHelpFormatter)
    own_version = distribution_version(module.__name__ if module is not None else name)
    parser.add_argument("--version", action="version", version=f"{name} {own_version}")
    if add_options is not None:
        add_options(parser)
    return parser


def handle_node_cli(name: str, module: ModuleType | None, argv: Sequence[str] | None = None,
                    rows: Sequence[ParameterRow] | None = None,
                    add_options: Callable[[argparse.ArgumentParser], None] | None = None,
                    ) -> tuple[int | None, argparse.Namespace | None]:
    """Answer ``--help``/``--version``/bad arguments of a node before ROS starts.

    ``argv``: the argument vector as rclpy.init takes it (default ``sys.argv``); its first
    element is taken for the program name unless it starts with ``-`` (callers pass both
    ``[prog, ...]`` and ``["--ros-args", ...]``; a node has no positional argument).
    Returns ``(exit_code, None)`` when the process should exit now (0 after help/version, 2
    after a one-line error), else ``(None, namespace)`` of the node's own options; the ROS
    arguments are not looked at.
    """
    args = list(sys.argv if argv is None else argv)
    if args and not args[0].startswith("-"):
        args = args[1:]
    own, _ros = split_ros_args(args)
    parser = node_parser(name, module, rows, add_options)
    try:
        return None, parser.parse_args(own)
    except SystemExit as exc:
        return (exc.code if isinstance(exc.code, int) else 2), None
