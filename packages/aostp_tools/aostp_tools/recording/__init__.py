"""rosbag2-compatible MCAP recording, without rclpy: what ``aostp_recorder`` writes and what
``aostp bag`` and the run report read.

The files follow the MCAP ``ros2`` profile (https://mcap.dev/spec/registry#ros2) as
rosbag2_storage_mcap (Jazzy) writes it, plus the rosbag2 ``metadata.yaml`` (version 9) next to
them. One module per job:

- :mod:`.schemas`: the ``ros2msg`` / ``ros2idl`` schema text of a message type.
- :mod:`.qos`: offered QoS profiles as the ``offered_qos_profiles`` YAML.
- :mod:`.metadata`: ``metadata.yaml`` and the ``rosbag2`` metadata record.
- :mod:`.writer`: :class:`~.writer.BagWriter`, the chunk and flush policy (crash safety).
- :mod:`.reader`: ``aostp bag info|play`` and the report's reader, also of a killed file.

The MCAP records themselves (framing, chunks, compression, CRCs, indexes, summary) are written
and parsed by the ``mcap`` package; these modules add what rosbag2 expects on top of it.
The recorder node (rclpy) is :mod:`aostp_tools.recorder_node`.
"""
