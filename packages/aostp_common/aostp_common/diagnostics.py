"""The cell's ``/diagnostics`` messages, built in one place.

Every node reports on ``/diagnostics`` (``diagnostic_msgs/DiagnosticArray``, QoS
:func:`aostp_common.topics.diagnostics_qos`) one ``DiagnosticStatus`` per message: ``level``
(``DiagnosticStatus.OK|WARN|ERROR|STALE``), ``name`` (the node, e.g. ``aostp_controller``;
``cellA/aostp_controller`` for a node in namespace ``/cellA``, :func:`status_name`: the topic
is global, one per DDS domain, so two cells' statuses must differ by name), ``message``,
``hardware_id`` and ``values`` (``KeyValue`` pairs, e.g. the bag's ``tag_number``), and a
header stamp on the node's clock.

- :func:`diagnostic_array` builds such a message (no node needed).
- :class:`DiagnosticsPublisher` is a node's publisher of them: name and hardware id once, the
  stamp by default from the node's clock (or from a callable of the node, e.g. the
  controller's sim time), or given per message (e.g. the stamp of the message it is about).
  :meth:`DiagnosticsPublisher.start_periodic` adds the node's periodic status (every
  ``diagnostics_period_s`` of ``cell_constants.yaml``, steady clock) from a callable that
  returns ``(level, message, values)``; such statuses carry ``PERIODIC_KEY`` = ``"true"``
  besides the event messages, which do not.

The ROS message types are imported in the functions, so this module imports without ROS.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from builtin_interfaces.msg import Time
    from diagnostic_msgs.msg import DiagnosticArray


PERIODIC_KEY = "periodic"
"""The value key that marks a periodic status (value ``"true"``)."""

StatusFn = Callable[[], "tuple[bytes | int, str, Mapping[str, Any]]"]
"""A node's periodic status: ``(level, message, values)``, called once per period."""


def status_name(name: str, namespace: str = "/") -> str:
    """The status ``name`` of a node ``name`` in ``namespace``: ``name`` in the root namespace
    (as before namespaces existed), else the namespace without its leading ``/`` in front
    (``"/cellA"`` -> ``"cellA/aostp_planner"``; the diagnostic aggregator's path form)."""
    ns = namespace.strip("/")
    return f"{ns}/{name}" if ns else name


def _level(level: bytes | int) -> bytes:
    """``DiagnosticStatus.level`` is a ``byte``: rclpy wants ``bytes`` of length 1."""
    return bytes([level]) if isinstance(level, int) else level


def diagnostic_array(level: bytes | int, name: str, message: str, *, hardware_id: str = "",
                     values: Mapping[str, Any] | None = None,
                     stamp: Time | None = None) -> DiagnosticArray:
    """One ``DiagnosticArray`` with one ``DiagnosticStatus``; ``values`` become ``KeyValue``
    pairs in their order (keys and values as ``str``); ``stamp`` the header stamp (zero if
    None)."""
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue

    status = DiagnosticStatus(level=_level(level), name=name, message=message,
                              hardware_id=hardware_id,
                              values=[KeyValue(key=str(k), value=str(v))
                                      for k, v in (values or {}).items()])
    array = DiagnosticArray(status=[status])
    if stamp is not None:
        array.header.stamp = stamp
    return array


class DiagnosticsPublisher:
    """A node's ``/diagnostics`` publisher (created here) for statuses named ``name`` (with the
    node's namespace in front, :func:`status_name`).

    ``stamp``: the default header stamp of a message, called at publication (default: the
    node's clock now).
    """

    def __init__(self, node: Any, name: str, hardware_id: str = "", *,
                 stamp: Callable[[], Time] | None = None) -> None:
        from diagnostic_msgs.msg import DiagnosticArray

        from aostp_common import topics

        self.node = node
        get_namespace = getattr(node, "get_namespace", None)
        self.name = status_name(name, get_namespace() if get_namespace else "/")
        self.hardware_id = hardware_id
        self._stamp = stamp if stamp is not None else (lambda: node.get_clock().now().to_msg())
        self.publisher = node.create_publisher(DiagnosticArray, topics.DIAGNOSTICS,
                                               topics.diagnostics_qos())

    def publish(self, level: bytes | int, message: str,
                values: Mapping[str, Any] | None = None, *,
                stamp: Time | None = None) -> DiagnosticArray:
        """Publish one status (stamped ``stamp``, else the default stamp); the message sent."""
        array = diagnostic_array(level, self.name, message, hardware_id=self.hardware_id,
                                 values=values,
                                 stamp=stamp if stamp is not None else self._stamp())
        self.publisher.publish(array)
        return array

    def start_periodic(self, status: StatusFn, period_s: float | None = None) -> Any:
        """Publish ``status()`` every ``period_s`` (default ``diagnostics_period_s`` of
        ``cell_constants.yaml``) on a steady-clock timer of the node (it runs while the sim
        time is held; stamps stay on the node's default stamp). The values get
        :data:`PERIODIC_KEY` first. An exception in ``status`` is published as an ERROR status
        naming it, not raised into the executor. Returns the timer."""
        from rclpy.clock import Clock, ClockType

        if period_s is None:
            from aostp_common.config_schema import cell_constants

            period_s = cell_constants().diagnostics_period_s

        def tick() -> None:
            try:
                level, message, values = status()
            except Exception as exc:  # a broken status must not stop the node
                level, message, values = 2, f"periodic status failed: {exc!r}", {}
            self.publish(level, message, {PERIODIC_KEY: "true", **values})

        self.periodic_timer = self.node.create_timer(
            period_s, tick, clock=Clock(clock_type=ClockType.STEADY_TIME))
        return self.periodic_timer
