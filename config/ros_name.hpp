#pragma once
// ROS 2's rule for a namespace (the robot's, in every topic name: ipc/participant.hpp), checked
// where it is configured (daemon.robot_namespace, needlectl --robot-namespace) and where it is
// used.
#include <string>

namespace needlesteer::config {

/// Why `name` is not a valid namespace (empty when it is; "" itself is: no namespace).
std::string ros_namespace_error(const std::string& name);

}  // namespace needlesteer::config
