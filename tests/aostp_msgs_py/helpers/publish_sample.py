"""Helper process: publish one fully filled message once a subscriber matched, then exit 0.

Usage: publish_sample.py TYPE TOPIC   (exit 1 if no subscriber matched within 20 s)
"""

from __future__ import annotations

import os
import sys
import time

import rclpy
from msg_samples import filled, message_class
from rclpy.duration import Duration
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy


def main() -> int:
    """Publish and wait for the acknowledgement of the reliable subscriber."""
    type_name, topic = sys.argv[1], sys.argv[2]
    cls = message_class(type_name)
    rclpy.init(domain_id=int(os.environ["ROS_DOMAIN_ID"]))
    node = rclpy.create_node("sample_publisher")
    qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
    publisher = node.create_publisher(cls, topic, qos)
    try:
        deadline = time.monotonic() + 20.0
        while publisher.get_subscription_count() == 0:
            if time.monotonic() > deadline:
                print("no subscriber matched", file=sys.stderr)
                return 1
            rclpy.spin_once(node, timeout_sec=0.05)
        publisher.publish(filled(cls))
        if not publisher.wait_for_all_acked(Duration(seconds=10)):
            print("not acknowledged", file=sys.stderr)
            return 1
        print(f"published {type_name}")
        return 0
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == "__main__":
    sys.exit(main())
