"""The ``aostp`` command: a dispatcher over subcommands registered as entry points.

Every distribution may add subcommands through the entry-point group ``aostp.commands``:
each entry point names a callable ``register(subparsers)`` that adds one subparser and sets
its ``func`` default to a callable ``func(args) -> int | None`` (the exit code, None = 0).
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from importlib.metadata import PackageNotFoundError, entry_points, version

ENTRY_POINT_GROUP = "aostp.commands"


class UsageError(Exception):
    """Bad input from the user; reported as one line on stderr with exit code 2."""


def _user_errors() -> tuple[type[BaseException], ...]:
    """Exception types that mean "bad input" rather than a bug."""
    errors: list[type[BaseException]] = [UsageError]
    try:
        from aostp_planner.errors import InputError  # type: ignore[import-not-found]
    except ImportError:
        pass
    else:
        errors.append(InputError)
    return tuple(errors)


def build_parser() -> argparse.ArgumentParser:
    """The top-level parser with one subparser per registered ``aostp.commands`` entry point."""
    from aostp_common.node_cli import OneLineArgumentParser  # bad argument: one line, exit 2

    parser = OneLineArgumentParser(
        prog="aostp",
        description="Adaptive optimal stochastic trajectory planning for the baggage cell.",
    )
    try:
        own_version = version("aostp_planner")
    except PackageNotFoundError:  # running from a source tree that is not installed
        own_version = "unknown"
    parser.add_argument("--version", action="version", version=f"aostp {own_version}")
    subparsers = parser.add_subparsers(title="commands", metavar="COMMAND")
    for ep in sorted(entry_points(group=ENTRY_POINT_GROUP), key=lambda e: e.name):
        try:
            register = ep.load()
            register(subparsers)
        except Exception as exc:  # a broken plugin must not take the other commands down
            print(f"aostp: cannot load command {ep.name!r} ({ep.value}): {exc}", file=sys.stderr)
    for name, sub in subparsers.choices.items():  # `aostp COMMAND --version` as well
        if "--version" not in sub._option_string_actions:
            sub.add_argument("--version", action="version",
                             version=f"aostp {name} {_command_version(name, own_version)}")
    return parser


def _command_version(name: str, default: str) -> str:
    """The version of the distribution that registers the subcommand ``name``."""
    for ep in entry_points(group=ENTRY_POINT_GROUP, name=name):
        if ep.dist is not None:
            return ep.dist.version
    return default


def main(argv: Sequence[str] | None = None) -> int:
    """Run the ``aostp`` command with ``argv`` (default ``sys.argv[1:]``); return the exit code."""
    parser = build_parser()
    args = parser.parse_args(argv)
    func = getattr(args, "func", None)
    if func is None:
        parser.print_help()
        return 0
    try:
        code = func(args)
    except _user_errors() as exc:
        print(f"aostp: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("aostp: interrupted", file=sys.stderr)
        return 130
    return 0 if code is None else int(code)


if __name__ == "__main__":
    # `python -m aostp_planner.cli.main`: run the imported module, not this __main__ copy, so
    # that `UsageError` raised by subcommands is the class caught above.
    from aostp_planner.cli.main import main as _main

    sys.exit(_main())
