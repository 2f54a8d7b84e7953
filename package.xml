<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>wheel_reconfig</name>
  <version>0.1.0</version>
  <description>Wheel radius/width selection for a rocker-bogie rover with reconfigurable wheels: the onboard ROS 2 node, the HIL plant node and the recorder (Rust, built with colcon-ros-cargo).</description>
  <maintainer email="wheel-reconfig@example.org">wheel-reconfig maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>wheel_reconfig_msgs</exec_depend>
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>

  <export>
    <build_type>ament_cargo</build_type>
  </export>
</package>
