"""Parameter helpers shared by the cell's nodes (all packages): declare, validate, refuse.

rclpy raises on a type mismatch of an override (``InvalidParameterTypeException``) or a value
outside a descriptor's range (``InvalidParameterValueException``); :func:`run_node` turns
those and :class:`ParameterError` into one line on stderr naming the parameter and exit
code 2, without a traceback.
"""

from __future__ import annotations

import signal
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


STOP_POLL_S = 0.1
"""A node's spin loop looks at its :class:`StopRequest` at least this often, wall s."""


class StopRequest:
    """SIGINT/SIGTERM handlers (Python level, run on the main thread) that only set a flag.

    Nothing is raised in the middle of a callback (no ``KeyboardInterrupt`` inside a bag
    write) and nothing runs on another thread; a second signal during the shutdown is a no-op,
    so it cannot cut the summary short. :meth:`restore` puts the previous handlers back.
    """

    SIGNALS = (signal.SIGINT, signal.SIGTERM)

    def __init__(self) -> None:
        self.signum: int | None = None
        self._previous = {sig: signal.signal(sig, self._handle) for sig in self.SIGNALS}

    def _handle(self, signum: int, _frame: Any) -> None:
        if self.signum is None:
            self.signum = signum

    @property
    def requested(self) -> bool:
        """True once SIGINT or SIGTERM has arrived."""
        return self.signum is not None

    def restore(self) -> None:
        """Reinstall the handlers that were there before."""
        for sig, handler in self._previous.items():
            signal.signal(sig, handler)


SHUTDOWN_WATCHDOG_S = 6.0
"""A node still shutting down after this long (wall s) dumps its threads' stacks to stderr
(its log); one second later the kernel ends it with SIGALRM (:data:`TEARDOWN_HUNG_SIGNAL`).
A hang is reported with where it hung, before the launcher's SIGKILL (its SIGINT grace is
8 s) would leave no trace."""

TEARDOWN_HUNG_SIGNAL = signal.SIGALRM
"""The signal that ends a node whose shutdown hung (exit status -SIGALRM): the node had
stopped working and said STOPPING; the middleware's teardown (a DDS entity deletion) did not
return. The launcher counts it as a teardown hang, not as a node that died."""


def arm_shutdown_watchdog(seconds: float = SHUTDOWN_WATCHDOG_S) -> None:
    """Start the shutdown watchdog: faulthandler's C thread dumps the stacks after
    ``seconds`` (it works while Python is stuck in a native call that holds the GIL) and the
    kernel's alarm ends the process a second later (default action of SIGALRM: no Python
    code has to run)."""
    import faulthandler
    import io

    try:
        faulthandler.dump_traceback_later(seconds, exit=False, file=sys.stderr)
    except (io.UnsupportedOperation, ValueError, AttributeError):
        # stderr without a file descriptor (a node run in-process under pytest's capture):
        # the process is the test runner's; no watchdog there
        return
    try:
        signal.signal(TEARDOWN_HUNG_SIGNAL, signal.SIG_DFL)
    except ValueError:      # not the main thread (a test's node): the stack dump only
        return
    signal.alarm(int(seconds) + 1)


def disarm_shutdown_watchdog() -> None:
    """The shutdown finished: cancel the watchdog (an in-process caller lives on)."""
    import faulthandler

    faulthandler.cancel_dump_traceback_later()
    signal.alarm(0)


def run_node(name: str, factory: Callable[[], Any], done: Callable[[Any], bool] | None = None,
             args: list[str] | None = None,
             refusals: tuple[type[Exception], ...] = (),
             parameters: Sequence[Any] | None = None) -> int:
    """rclpy main: init, build the node (refusing bad parameters with exit 2), spin until
    SIGINT/SIGTERM or ``done(node)``, shut down. ``refusals``: further exception types the
    factory raises for a start it refuses (one line ``<name>: error: <reason>``, exit 2).

    First, before rclpy: ``--help``, ``--version`` and bad non-ROS arguments are answered by
    :func:`aostp_common.node_cli.handle_node_cli` (the help's parameter table is
    ``parameters`` (:class:`aostp_common.node_cli.ParameterRow`) or read from the factory's
    module); ``--ros-args ...`` go to rclpy unchanged.

    rclpy's own signal handlers are off: on SIGINT its signal thread triggers guard conditions
    and shuts the context down while this thread tears the executor down, a race that crashed
    nodes with SIGSEGV at shutdown (found in the recorder: the signal thread triggered a guard
    condition the main thread had just freed). Here a :class:`StopRequest` only sets a flag,
    the loop sees it within :data:`STOP_POLL_S`, and everything is shut down on this thread:
    the executor, the node, rclpy, under the :func:`arm_shutdown_watchdog`.
    """
    from aostp_common.node_cli import handle_node_cli

    exit_now, _ = handle_node_cli(name, sys.modules.get(getattr(factory, "__module__", "")),
                                  args, parameters)
    if exit_now is not None:
        return exit_now
    import rclpy
    from rclpy.exceptions import (
        InvalidParameterTypeException,
        InvalidParameterValueException,
        ParameterException,
    )
    from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
    from rclpy.signals import SignalHandlerOptions

    from aostp_common.config_schema import ConfigError

    stop = StopRequest()       # before rclpy.init: a signal during start-up is a clean stop
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    node = None
    executor = None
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
        except refusals as exc:
            print(f"{name}: error: {exc}", file=sys.stderr, flush=True)
            return 2
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        while not stop.requested and executor.context.ok() and not (done and done(node)):
            executor.spin_once(timeout_sec=STOP_POLL_S)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        arm_shutdown_watchdog()
        try:
            if executor is not None:
                executor.shutdown(timeout_sec=1.0)
            if node is not None:
                announcer = getattr(node, "announcer", None)
                if announcer is not None:
                    announcer.stopping()        # a clean shutdown is not a failure
                node.destroy_node()
        finally:
            rclpy.try_shutdown()
            disarm_shutdown_watchdog()
            stop.restore()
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
