#pragma once
// The DDS names of the standard ROS 2 topics a scenario's [ros2] names (docs/DAEMON.md "From ROS
// 2"), resolved in daemon.robot_namespace (ipc/ros2_topics.hpp).
#include <string>

#include "config/scenario.hpp"

namespace needlesteer::daemon {

/// The DDS name of the ROS 2 topic `name` (not empty) in the scenario's namespace.
std::string ros2_topic_name(const std::string& name, const config::Scenario& scenario);
/// The DDS name of the ROS 2 controller's command topic the daemon writes; "" when none.
std::string ros2_command_topic_name(const config::Scenario& scenario);
/// The DDS name of the standard joint states the daemon reads; "(off)" when none (for messages).
std::string ros2_joint_states_name(const config::Scenario& scenario);

}  // namespace needlesteer::daemon
