<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>aostp_tools</name>
  <version>0.1.0</version>
  <description>ROS tooling of the AOSTP baggage cell: the cell launcher, the rosbag2 MCAP recorder and reader, and the aostp cell, bag, topic and bsm commands.</description>
  <maintainer email="aostp@example.org">AOSTP maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>aostp_msgs</exec_depend>
  <exec_depend>aostp_common</exec_depend>
  <exec_depend>aostp_planner</exec_depend>
  <exec_depend>aostp_estimator</exec_depend>
  <exec_depend>baggage_cell_sim</exec_depend>
  <exec_depend>rosidl_runtime_py</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>

  <!-- mcap and mcap-ros2-support have no rosdep key: pip install mcap mcap-ros2-support -->
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
