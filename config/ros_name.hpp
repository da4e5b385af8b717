#pragma once
// ROS 2's rules for names: a namespace (the robot's, in every topic name: ipc/participant.hpp),
// checked where it is configured (daemon.robot_namespace, needlectl --robot-namespace) and where
// it is used; a topic name and a frame id (the scenario's [ros2] section).
#include <string>

namespace needlesteer::config {

/// Why `name` is not a valid namespace (empty when it is; "" itself is: no namespace).
std::string ros_namespace_error(const std::string& name);

/// Why `name` is not a valid ROS 2 topic name (empty when it is): absolute ("/tf"), relative
/// ("joint_states", resolved in the namespace) or private ("~/markers", in the node's); tokens of
/// letters, digits and '_', not starting with a digit, separated by single '/', no "__".
std::string ros_topic_error(const std::string& name);

/// Why `frame` is not a usable tf2 frame id (empty when it is): not empty, no leading '/' (tf2
/// refuses it), printable ASCII without spaces, at most 64 characters.
std::string ros_frame_error(const std::string& frame);

}  // namespace needlesteer::config
