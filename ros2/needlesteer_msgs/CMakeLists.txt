# The ROS 2 interface package of needlesteerd's topics: build it in a colcon workspace
# (docs/ROS2.md). The msg/ files are written from idl/needlesteer_msgs.idl by
# scripts/idl_to_ros2_msgs.py; the list below is checked against them by the project's tests.
cmake_minimum_required(VERSION 3.8)
project(needlesteer_msgs)

find_package(ament_cmake REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(rosidl_default_generators REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Trajectory.msg"
  "msg/Setpoint.msg"
  "msg/Command.msg"
  "msg/JointState.msg"
  "msg/TipMeasurement.msg"
  "msg/MarkerMeasurement.msg"
  "msg/JointCommand.msg"
  "msg/TipError.msg"
  "msg/Status.msg"
  DEPENDENCIES builtin_interfaces)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
