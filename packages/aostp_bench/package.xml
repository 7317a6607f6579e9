<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>aostp_bench</name>
  <version>0.1.0</version>
  <description>Evidence of the AOSTP baggage cell: the benchmark suite, the studies and the report with plots.</description>
  <maintainer email="aostp@example.org">AOSTP maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>aostp_planner</exec_depend>
  <exec_depend>aostp_estimator</exec_depend>
  <exec_depend>baggage_cell_sim</exec_depend>
  <exec_depend>aostp_tools</exec_depend>
  <exec_depend>python3-numpy</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
