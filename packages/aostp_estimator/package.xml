<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>aostp_estimator</name>
  <version>0.1.0</version>
  <description>Payload-mass estimation for the baggage cell: recursive least squares on joint torques and flight statistics.</description>
  <maintainer email="aostp@example.org">AOSTP maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>aostp_msgs</exec_depend>
  <exec_depend>aostp_common</exec_depend>
  <exec_depend>aostp_planner</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>

  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-yaml</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
