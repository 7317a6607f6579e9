"""Parameter helpers shared by the cell's nodes (all packages): declare, validate, refuse.

rclpy raises on a type mismatch of an override (``InvalidParameterTypeException``) or a value
outside a descriptor's range (``InvalidParameterValueException``); :func:`run_node` turns
those and :class:`ParameterError` into one line on stderr naming the parameter and exit
code 2, without a traceback.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Sequence
from typing import Any

from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor


class ParameterError(ValueError):
    """A node parameter has a wrong type or an out-of-range value; the text names it."""


def declare(node: Any, name: str, default: Any, description: str, *,
            int_range: tuple[int, int] | None = None,
            float_range: tuple[float, float] | None = None,
            choices: Sequence[Any] | None = None) -> Any:
    """Declare ``name`` with a descriptor (type from ``default``) and return its value."""
    descriptor = ParameterDescriptor(description=description)
    if int_range is not None:
        descriptor.integer_range = [IntegerRange(from_value=int_range[0], to_value=int_range[1],
                                                 step=0)]
    if float_range is not None:
        descriptor.floating_point_range = [FloatingPointRange(
            from_value=float(float_range[0]), to_value=float(float_range[1]), step=0.0)]
    value = node.declare_parameter(name, default, descriptor).value
    if choices is not None and value not in choices:
        raise ParameterError(f"parameter '{name}' must be one of {list(choices)}, got {value!r}")
    return value


SHUTDOWN_WATCHDOG_S = 6.0
"""A node still shutting down after this long (wall s) dumps its threads' stacks to stderr
(its log) and exits with code 1: a hang is reported with where it hung, before the launcher's
SIGKILL (its SIGINT grace is 8 s) would leave no trace."""


def arm_shutdown_watchdog(seconds: float = SHUTDOWN_WATCHDOG_S) -> None:
    """Start the shutdown watchdog (faulthandler's C thread: it works while Python is stuck
    in a native call that holds the GIL)."""
    import faulthandler
    import io

    try:
        faulthandler.dump_traceback_later(seconds, exit=True, file=sys.stderr)
    except (io.UnsupportedOperation, ValueError, AttributeError):
        # stderr without a file descriptor (a node run in-process under pytest's capture):
        # the process is the test runner's; no watchdog there
        pass


def disarm_shutdown_watchdog() -> None:
    """The shutdown finished: cancel the watchdog (an in-process caller lives on)."""
    import faulthandler

    faulthandler.cancel_dump_traceback_later()


def run_node(name: str, factory: Callable[[], Any], spin: Callable[[Any], int] | None = None,
             args: list[str] | None = None) -> int:
    """rclpy main: init, build the node (refusing bad parameters with exit 2), spin, shut down."""
    import rclpy
    from rclpy.exceptions import (
        InvalidParameterTypeException,
        InvalidParameterValueException,
        ParameterException,
    )
    from rclpy.executors import ExternalShutdownException

    from aostp_planner.config import ConfigError

    rclpy.init(args=args)
    node = None
    code = 0
    try:
        try:
            node = factory()
        except (ParameterError, InvalidParameterTypeException, InvalidParameterValueException,
                ParameterException) as exc:
            print(f"{name}: {exc}", file=sys.stderr)
            return 2
        except ConfigError as exc:
            print(f"{name}: configuration: {exc}", file=sys.stderr)
            return 2
        if spin is not None:
            code = spin(node)
        else:
            rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        arm_shutdown_watchdog()
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
        disarm_shutdown_watchdog()
    return code


def parse_fault_schedule(text: str, kinds: Sequence[str], name: str = "faults") -> dict[int, str]:
    """``"3:nan,5:withhold"`` -> {3: "nan", 5: "withhold"} (bag numbers from 1).

    A test and soak option of the cell's nodes: the n-th bag this node handles gets the fault.
    ParameterError (naming ``name``) on a malformed item, a bag number < 1, a repeated bag or
    a kind not in ``kinds``.
    """
    schedule: dict[int, str] = {}
    for item in (part.strip() for part in str(text).split(",")):
        if not item:
            continue
        number, sep, kind = item.partition(":")
        if not sep or not number.strip().isdigit() or int(number) < 1:
            raise ParameterError(f"parameter '{name}' must be 'BAG:KIND,...' with BAG >= 1, "
                                 f"got item {item!r}")
        kind = kind.strip()
        if kind not in kinds:
            raise ParameterError(f"parameter '{name}': fault {kind!r} (item {item!r}) is not "
                                 f"one of {list(kinds)}")
        if int(number) in schedule:
            raise ParameterError(f"parameter '{name}': bag {int(number)} has two faults")
        schedule[int(number)] = kind
    return schedule


def declare_faults(node: Any, kinds: Sequence[str]) -> dict[int, str]:
    """Declare the string parameter ``faults`` (test/soak fault schedule) and parse it."""
    text = declare(node, "faults", "", "test/soak fault schedule 'BAG:KIND,...' (bags from 1); "
                   f"kinds: {', '.join(kinds)}; '' = none")
    return parse_fault_schedule(text, kinds)
