<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>baggage_cell_sim</name>
  <version>0.1.0</version>
  <description>Simulated airport baggage cell: flights and bags, the MANUTEC r3 plant and its control law, the pick-and-place cycle, the joint-sensor and vision models, and the check-in, vision and controller nodes.</description>
  <maintainer email="aostp@example.org">AOSTP maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>aostp_msgs</exec_depend>
  <exec_depend>aostp_common</exec_depend>
  <exec_depend>aostp_planner</exec_depend>
  <exec_depend>aostp_estimator</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>casadi-pip</exec_depend>
  <!-- launch/cell.launch.py (ros2 launch): on a ROS installation only, no PyPI wheel -->
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>

  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-yaml</test_depend>
  <test_depend>mcap-ros2-support</test_depend>
  <!-- mcap has no rosdep key: pip install mcap -->

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
