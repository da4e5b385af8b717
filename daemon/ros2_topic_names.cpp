#include "daemon/ros2_topic_names.hpp"

#include "ipc/ros2_topics.hpp"

namespace needlesteer::daemon {

std::string ros2_topic_name(const std::string& name, const config::Scenario& scenario) {
  return ipc::ros2::dds_topic_name(name, scenario.daemon.robot_namespace);
}

std::string ros2_command_topic_name(const config::Scenario& scenario) {
  const config::Ros2Config& ros2 = scenario.ros2;
  if (!ros2.enabled || ros2.command_interface == config::CommandInterface::none) {
    return {};
  }
  return ros2_topic_name(ros2.command_interface == config::CommandInterface::forward_position
                             ? ros2.topics.forward_position_commands
                             : ros2.topics.joint_trajectory,
                         scenario);
}

std::string ros2_joint_states_name(const config::Scenario& scenario) {
  const std::string& name = scenario.ros2.topics.joint_states;
  return scenario.ros2.enabled && !name.empty() ? ros2_topic_name(name, scenario) : "(off)";
}

}  // namespace needlesteer::daemon
