<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <!-- The name is the IDL's module: the DDS type names needlesteer_msgs::msg::dds_::X_ are made
       from it, and they are what the daemon's topics carry. -->
  <name>needlesteer_msgs</name>
  <version>0.1.0</version>
  <description>The messages of needlesteerd, the needle-insertion controller: its DDS topics as
    a ROS 2 interface package (generated from idl/needlesteer_msgs.idl).</description>
  <!-- The Debian packages' maintainer too (NEEDLESTEER_MAINTAINER, cmake/Package.cmake). -->
  <maintainer email="maintainers@users.noreply.needlesteer.example">Needlesteer maintainers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <depend>builtin_interfaces</depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
