#include "ipc/ros2_topics.hpp"

namespace needlesteer::ipc::ros2 {

std::string dds_topic_name(const std::string& name, const std::string& ros_namespace) {
  const std::string node_namespace = ros_namespace.empty() ? "" : "/" + ros_namespace;
  if (name.front() == '/') {
    return "rt" + name;
  }
  if (name.rfind("~/", 0) == 0) {
    return "rt" + node_namespace + "/" + kNodeName + name.substr(1);
  }
  return "rt" + node_namespace + "/" + name;
}

}  // namespace needlesteer::ipc::ros2
