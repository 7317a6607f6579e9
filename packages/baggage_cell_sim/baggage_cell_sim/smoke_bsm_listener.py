"""Smoke-demo node: prints every BaggageSourceMessage on /cell/bsm, exits after ``count``."""

from __future__ import annotations

import os

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node

from aostp_msgs.msg import BaggageSourceMessage
from baggage_cell_sim.smoke_bsm_publisher import BSM_QOS, BSM_TOPIC

CATEGORY_NAMES = {
    BaggageSourceMessage.CATEGORY_CHARTER: "charter",
    BaggageSourceMessage.CATEGORY_SCHEDULED_SHUTTLE: "scheduled shuttle route",
    BaggageSourceMessage.CATEGORY_OTHER: "other",
}


def describe(msg: BaggageSourceMessage) -> str:
    """One line describing ``msg``."""
    weight = f"{msg.weight_kg:.1f} kg" if msg.weight_known else "weight unknown"
    category = CATEGORY_NAMES.get(msg.category, f"category {msg.category}")
    return (
        f"tag {msg.tag_number} flight {msg.flight}/{msg.flight_date} to {msg.destination}, "
        f"{msg.pieces} piece(s), {weight}, {category}"
    )


class SmokeBsmListener(Node):
    """Prints one line per received BSM; ``done`` after ``count`` messages."""

    def __init__(self) -> None:
        super().__init__("smoke_bsm_listener")
        self.count = int(self.declare_parameter("count", 5).value)
        self.received = 0
        self._subscription = self.create_subscription(
            BaggageSourceMessage, BSM_TOPIC, self._on_bsm, BSM_QOS
        )

    @property
    def done(self) -> bool:
        """True once ``count`` messages arrived."""
        return self.received >= self.count

    def _on_bsm(self, msg: BaggageSourceMessage) -> None:
        self.received += 1
        print(f"listener[{os.getpid()}] received {self.received}/{self.count}: {describe(msg)}",
              flush=True)


def main(args: list[str] | None = None) -> None:
    """Run the node until ``count`` messages arrived."""
    rclpy.init(args=args)
    node = SmokeBsmListener()
    try:
        while rclpy.ok() and not node.done:
            rclpy.spin_once(node, timeout_sec=0.1)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    if not node.done:
        raise SystemExit(1)


if __name__ == "__main__":
    main()
