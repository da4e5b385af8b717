#include "config/ros2_reader.hpp"

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "config/ros_name.hpp"

namespace needlesteer::config {

namespace {

std::array<std::string, 6> read_joint_names(TableReader& table) {
  const std::vector<std::string> names = table.texts("joint_names", 6);
  std::set<std::string> seen;
  std::array<std::string, 6> joint_names;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty() || names[i].size() > 64) {
      table.fail_element("joint_names", i, "allowed: 1 to 64 characters");
    }
    if (!seen.insert(names[i]).second) {
      table.fail_element("joint_names", i, "named twice: each joint needs its own name");
    }
    joint_names[i] = names[i];
  }
  return joint_names;
}

// A topic's name: "" (off) or a ROS 2 name; none used twice (DDS would refuse the second type).
std::string read_topic(TableReader& table, std::string_view key,
                       std::vector<std::pair<std::string, std::string>>& used) {
  std::string name = table.text(key);
  if (name.empty()) {
    return name;
  }
  if (const std::string error = ros_topic_error(name); !error.empty()) {
    table.fail(key, error);
  }
  for (const auto& [other_key, other_name] : used) {
    if (other_name == name) {
      table.fail(key, "the topic of " + table.key_path(other_key) + " too: one topic a key");
    }
  }
  used.emplace_back(std::string(key), name);
  return name;
}

Ros2Topics read_topics(TableReader table) {
  std::vector<std::pair<std::string, std::string>> used;
  Ros2Topics topics;
  topics.joint_states = read_topic(table, "joint_states", used);
  topics.forward_position_commands = read_topic(table, "forward_position_commands", used);
  topics.joint_trajectory = read_topic(table, "joint_trajectory", used);
  topics.tip_pose = read_topic(table, "tip_pose", used);
  topics.gel_markers = read_topic(table, "gel_markers", used);
  topics.robot_description = read_topic(table, "robot_description", used);
  topics.diagnostics = read_topic(table, "diagnostics", used);
  topics.tf = read_topic(table, "tf", used);
  topics.tf_static = read_topic(table, "tf_static", used);
  topics.planned_path = read_topic(table, "planned_path", used);
  topics.markers = read_topic(table, "markers", used);
  topics.path = read_topic(table, "path", used);
  table.finish();
  return topics;
}

std::string read_frame(TableReader& table, std::string_view key) {
  std::string frame = table.text(key);
  if (const std::string error = ros_frame_error(frame); !error.empty()) {
    table.fail(key, error);
  }
  return frame;
}

Ros2Frames read_frames(TableReader table) {
  Ros2Frames frames;
  std::vector<std::pair<std::string_view, std::string*>> keys{{"world", &frames.world},
                                                              {"gel", &frames.gel},
                                                              {"needle_base", &frames.needle_base},
                                                              {"needle_tip", &frames.needle_tip},
                                                              {"target", &frames.target}};
  for (std::size_t i = 0; i < keys.size(); ++i) {
    *keys[i].second = read_frame(table, keys[i].first);
    for (std::size_t k = 0; k < i; ++k) {
      if (*keys[k].second == *keys[i].second) {
        table.fail(keys[i].first, "the frame id of ros2.frames." + std::string(keys[k].first) +
                                      " too: each frame needs its own");
      }
    }
  }
  table.finish();
  return frames;
}

// The chosen command interface's topic is not off.
void check_command_topic(TableReader& table, const Ros2Config& ros2) {
  const bool forward = ros2.command_interface == CommandInterface::forward_position;
  const std::string& topic =
      forward ? ros2.topics.forward_position_commands : ros2.topics.joint_trajectory;
  if (ros2.command_interface != CommandInterface::none && topic.empty()) {
    table.fail("command_interface",
               std::string("its topic, ros2.topics.") +
                   (forward ? "forward_position_commands" : "joint_trajectory") +
                   R"(, is ""; name it, or choose "none")");
  }
}

}  // namespace

Ros2Config read_ros2(TableReader table) {
  Ros2Config ros2;
  ros2.enabled = table.boolean("enabled");
  ros2.joint_names = read_joint_names(table);
  ros2.command_interface = table.choice<CommandInterface>(
      "command_interface", {{"forward_position", CommandInterface::forward_position},
                            {"joint_trajectory", CommandInterface::joint_trajectory},
                            {"none", CommandInterface::none}});
  ros2.topics = read_topics(table.table("topics"));
  ros2.frames = read_frames(table.table("frames"));
  check_command_topic(table, ros2);
  table.finish();
  return ros2;
}

}  // namespace needlesteer::config
