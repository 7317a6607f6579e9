"""ROS tooling of the cell: the launcher, the rosbag2 MCAP recorder and reader, and the
``aostp cell``, ``aostp bag``, ``aostp topic`` and ``aostp bsm`` commands (docs/architecture.md)."""
