<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>aostp_planner</name>
  <version>0.1.0</version>
  <description>Adaptive optimal stochastic trajectory planning (AOSTP) for the MANUTEC r3: model, B-spline NLP, trajectory database, planner node and the aostp command.</description>
  <maintainer email="aostp@example.org">AOSTP maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>aostp_msgs</exec_depend>
  <exec_depend>aostp_common</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>trajectory_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>casadi-pip</exec_depend>
  <exec_depend>pinocchio</exec_depend>
  <!-- dask has no rosdep key: pip install dask[distributed] (extra "distributed": aostp db build) -->

  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-toppra-pip</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
