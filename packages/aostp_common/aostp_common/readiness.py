"""Typed readiness and liveness of the cell's nodes (/cell/node_ready, ``NodeReady``).

Two halves (see docs/lockstep.md):

* :class:`ReadinessTracker` (pure Python, no ROS): what the controller and the launcher know
  of each node from its announcements: state, instance, when it was last heard (wall s). A
  node is *ready* while its latest announcement says READY and it was heard within
  ``liveness_timeout_s``; a new ``instance_id`` is a restart.
* :class:`ReadinessAnnouncer` (rclpy, imported lazily): publishes a node's ``NodeReady`` at
  start, on every change of its check, and every ``period_s`` of wall time (steady clock, so a
  paused sim clock does not silence it). The node's ``check()`` returns "" when it can act,
  else what it still waits for; :func:`unmatched_inputs` is the usual check.
"""

from __future__ import annotations

import contextlib
import os
import secrets
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from aostp_common.verdicts import NodeState

HEARTBEAT_PERIOD_S = 0.5
"""Wall time between periodic NodeReady messages, s."""
LIVENESS_TIMEOUT_S = 3.0
"""A node not heard for this long (wall s) is not live: six heartbeats missed."""


@dataclass
class NodeRecord:
    """The latest announcement of one node (times: wall s of the receiver)."""

    name: str
    instance_id: int
    state: NodeState
    reason: str
    heard_wall_s: float
    ready_since_wall_s: float | None


class ReadinessTracker:
    """What is known of the ``required`` nodes' readiness; fed by :meth:`update`."""

    def __init__(self, required: Iterable[str], liveness_timeout_s: float = LIVENESS_TIMEOUT_S
                 ) -> None:
        self.required = frozenset(required)
        self.liveness_timeout_s = float(liveness_timeout_s)
        self.nodes: dict[str, NodeRecord] = {}

    def update(self, name: str, instance_id: int, state: int, reason: str,
               wall_s: float) -> bool:
        """Take one announcement; True if it makes a new instance READY (start or restart)."""
        state = NodeState(int(state))
        old = self.nodes.get(name)
        same = old is not None and old.instance_id == instance_id
        was_ready = same and old.state == NodeState.READY
        ready_since = (old.ready_since_wall_s if was_ready else wall_s) \
            if state == NodeState.READY else None
        self.nodes[name] = NodeRecord(name, int(instance_id), state, reason, wall_s, ready_since)
        return state == NodeState.READY and not was_ready

    def is_ready(self, name: str, wall_s: float) -> bool:
        """READY and heard within the liveness timeout."""
        rec = self.nodes.get(name)
        return (rec is not None and rec.state == NodeState.READY
                and wall_s - rec.heard_wall_s <= self.liveness_timeout_s)

    def all_ready(self, wall_s: float, names: Iterable[str] | None = None) -> bool:
        """Every one of ``names`` (default: the required nodes) is ready."""
        return all(self.is_ready(n, wall_s) for n in (self.required if names is None
                                                        else names))

    def instance(self, name: str) -> int | None:
        """The latest instance id heard from ``name`` (None: never heard)."""
        rec = self.nodes.get(name)
        return rec.instance_id if rec is not None else None

    def ready_since(self, name: str) -> float | None:
        """Wall s since which the current instance of ``name`` has been READY (None: not)."""
        rec = self.nodes.get(name)
        return rec.ready_since_wall_s if rec is not None else None

    def waiting_for(self, wall_s: float, names: Iterable[str] | None = None) -> str:
        """One line naming the nodes that are not ready and why ('' when all are)."""
        parts = []
        for n in sorted(self.required if names is None else names):
            rec = self.nodes.get(n)
            if rec is None:
                parts.append(f"{n} (not heard)")
            elif wall_s - rec.heard_wall_s > self.liveness_timeout_s:
                parts.append(f"{n} (silent for {wall_s - rec.heard_wall_s:.1f} s)")
            elif rec.state != NodeState.READY:
                parts.append(f"{n} ({rec.state.name.lower()}: {rec.reason or '?'})")
        return ", ".join(parts)


def new_instance_id() -> int:
    """A 63-bit id unique per process start (random bits; the pid in the low bits)."""
    return (secrets.randbits(47) << 16) | (os.getpid() & 0xFFFF)


def unmatched_inputs(subscriptions: Mapping[str, Any]) -> str:
    """'' when every subscription ({topic: Subscription}) has a matched publisher, else the
    line naming those without one."""
    missing = [topic for topic, sub in subscriptions.items() if sub.get_publisher_count() < 1]
    return f"waiting for publishers of {', '.join(missing)}" if missing else ""


class ReadinessAnnouncer:
    """Publishes ``NodeReady`` for ``node`` (see the module docstring)."""

    def __init__(self, node: Any, check: Callable[[], str],
                 period_s: float = HEARTBEAT_PERIOD_S) -> None:
        from rclpy.clock import Clock, ClockType

        from aostp_common import topics
        from aostp_msgs.msg import NodeReady

        self._msg_type = NodeReady
        self.node = node
        self.check = check
        self.period_s = float(period_s)
        self.instance_id = new_instance_id()
        self.state = NodeState.STARTING
        self.reason = ""
        self.pub = node.create_publisher(NodeReady, topics.NODE_READY,
                                         topics.node_ready_writer_qos())
        self.timer = node.create_timer(self.period_s, self.announce,
                                       clock=Clock(clock_type=ClockType.STEADY_TIME))
        self.announce()

    @property
    def ready(self) -> bool:
        return self.state == NodeState.READY

    def announce(self) -> None:
        """Evaluate the check and publish (periodic, or at once after a change)."""
        if self.state != NodeState.STOPPING:
            reason = self.check()
            self.state = NodeState.READY if not reason else NodeState.STARTING
            self.reason = reason
        msg = self._msg_type(node_name=self.node.get_name(), instance_id=self.instance_id,
                             state=int(self.state), reason=self.reason,
                             heartbeat_period_s=self.period_s)
        msg.header.stamp = self.node.get_clock().now().to_msg()
        self.pub.publish(msg)

    def stopping(self) -> None:
        """Say STOPPING (a clean shutdown is not a failure). After SIGINT the context may be
        gone already, even while ``ok()`` still said yes (rclpy raises RuntimeError): then
        there is nobody to tell, and nothing is raised. Said once."""
        if self.state == NodeState.STOPPING:
            return
        self.state, self.reason = NodeState.STOPPING, "shutting down"
        with contextlib.suppress(RuntimeError):
            if self.node.context.ok():
                self.announce()
