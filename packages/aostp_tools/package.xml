<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>aostp_tools</name>
  <version>0.1.0</version>
  <description>ROS tooling of the AOSTP baggage cell: the cell launcher, the rosbag2 MCAP recorder and reader, and the aostp cell, bag, topic and bsm commands.</description>
  <maintainer email="aostp@example.org">AOSTP maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>aostp_msgs</exec_depend>
  <exec_depend>aostp_common</exec_depend>
  <exec_depend>aostp_planner</exec_depend>
  <exec_depend>aostp_estimator</exec_depend>
  <exec_depend>baggage_cell_sim</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-psutil</exec_depend>
  <!-- mcap and zstandard have no rosdep key: pip install mcap zstandard -->

  <test_depend>python3-pytest</test_depend>
  <test_depend>builtin_interfaces</test_depend>
  <test_depend>std_msgs</test_depend>
  <test_depend>diagnostic_msgs</test_depend>
  <test_depend>mcap-ros2-support</test_depend>
  <test_depend>python3-rosbags-pip</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
