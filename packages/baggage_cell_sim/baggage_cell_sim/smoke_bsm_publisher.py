"""Smoke-demo node: publishes demo BaggageSourceMessages on /cell/bsm once a listener matched."""

from __future__ import annotations

import math

import rclpy
from rclpy.duration import Duration
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from aostp_msgs.msg import BaggageSourceMessage
from baggage_cell_sim.smoke_data import DemoBag, demo_bag, raw_bsm

BSM_TOPIC = "/cell/bsm"
BSM_QOS = QoSProfile(
    history=HistoryPolicy.KEEP_LAST,
    depth=1000,
    reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.TRANSIENT_LOCAL,
)
"""QoS of /cell/bsm: reliable, transient local, deep history (a late joiner gets the flight)."""


def to_msg(bag: DemoBag, node: Node) -> BaggageSourceMessage:
    """The BaggageSourceMessage of ``bag``, stamped now."""
    msg = BaggageSourceMessage()
    msg.header.stamp = node.get_clock().now().to_msg()
    msg.raw_text = raw_bsm(bag)
    msg.tag_number = bag.tag_number
    msg.flight = bag.flight
    msg.flight_date = bag.flight_date
    msg.destination = bag.destination
    msg.pieces = bag.pieces
    msg.weight_known = bag.weight_known
    msg.weight_kg = bag.weight_kg if bag.weight_known else math.nan
    msg.category = bag.category
    msg.valid = True
    return msg


class SmokeBsmPublisher(Node):
    """Publishes ``count`` demo BSMs, one per ``period_s``, after a subscriber matched."""

    def __init__(self) -> None:
        super().__init__("smoke_bsm_publisher")
        self.count = int(self.declare_parameter("count", 5).value)
        period_s = float(self.declare_parameter("period_s", 0.2).value)
        self.sent = 0
        self._publisher = self.create_publisher(BaggageSourceMessage, BSM_TOPIC, BSM_QOS)
        self._timer = self.create_timer(period_s, self._on_timer)

    @property
    def done(self) -> bool:
        """True once every message was published."""
        return self.sent >= self.count

    def _on_timer(self) -> None:
        if self.done or self._publisher.get_subscription_count() == 0:
            return
        self._publisher.publish(to_msg(demo_bag(self.sent), self))
        self.sent += 1

    def wait_for_acks(self, timeout_s: float) -> bool:
        """Block until every reliable subscriber acknowledged all messages, or ``timeout_s``."""
        return self._publisher.wait_for_all_acked(Duration(seconds=timeout_s))


def main(args: list[str] | None = None) -> None:
    """Run the node until all messages are published and acknowledged."""
    rclpy.init(args=args)
    node = SmokeBsmPublisher()
    try:
        while rclpy.ok() and not node.done:
            rclpy.spin_once(node, timeout_sec=0.1)
        node.wait_for_acks(timeout_s=5.0)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == "__main__":
    main()
