<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>aostp_bench</name>
  <version>0.1.0</version>
  <description>Evidence of the AOSTP baggage cell: the benchmark suite, the studies and the report with plots.</description>
  <maintainer email="aostp@example.org">AOSTP maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>aostp_msgs</exec_depend>
  <exec_depend>aostp_common</exec_depend>
  <exec_depend>aostp_planner</exec_depend>
  <exec_depend>baggage_cell_sim</exec_depend>
  <exec_depend>aostp_tools</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-psutil</exec_depend>
  <exec_depend>python3-toppra-pip</exec_depend>
  <!-- ruckig has no rosdep key: pip install ruckig (the ROS ruckig package has no Python module) -->

  <test_depend>python3-pytest</test_depend>
  <test_depend>builtin_interfaces</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
