#include "ipc/ros2_node_info.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <stdexcept>

#include "ipc/dds_error.hpp"

namespace needlesteer::ipc::ros2 {

namespace {

// The entities below `entity` (a participant's publishers, subscribers, topics; their readers and
// writers).
std::vector<dds_entity_t> children_of(dds_entity_t entity) {
  std::vector<dds_entity_t> children(64);
  for (;;) {
    const dds_return_t n = dds_get_children(entity, children.data(), children.size());
    if (n < 0) {
      return {};
    }
    if (static_cast<std::size_t>(n) <= children.size()) {
      children.resize(static_cast<std::size_t>(n));
      return children;
    }
    children.resize(static_cast<std::size_t>(n));
  }
}

// The name of a reader's or writer's topic; "" for another entity.
std::string topic_name_of(dds_entity_t entity) {
  const dds_entity_t topic = dds_get_topic(entity);
  std::array<char, 256> name{};
  if (topic < 0 || dds_get_name(topic, name.data(), name.size()) < 0) {
    return {};
  }
  return name.data();
}

template <std::size_t N>
void copy_text(char (&to)[N], const std::string& text) {
  if (text.size() >= N) {
    throw std::invalid_argument("ros_discovery_info: '" + text + "' is too long");
  }
  std::memcpy(to, text.c_str(), text.size() + 1);
}

}  // namespace

Gid gid_of(dds_entity_t entity) {
  dds_guid_t guid{};
  checked(dds_get_guid(entity, &guid), "DDS entity GUID");
  Gid gid{};
  static_assert(sizeof gid.data_ >= sizeof guid.v);
  std::memcpy(gid.data_, guid.v, sizeof guid.v);
  return gid;
}

NodeEndpoints ros_endpoints_of(dds_entity_t participant) {
  NodeEndpoints endpoints;
  for (const dds_entity_t parent : children_of(participant)) {
    for (const dds_entity_t entity : children_of(parent)) {
      if (topic_name_of(entity).rfind("rt/", 0) != 0) {
        continue;  // not a reader or writer, or of a topic that is not ROS 2's
      }
      if (dds_get_publisher(entity) > 0) {
        endpoints.writers.push_back(gid_of(entity));
      } else if (dds_get_subscriber(entity) > 0) {
        endpoints.readers.push_back(gid_of(entity));
      }
    }
  }
  return endpoints;
}

NodeInfo::NodeInfo(const Participant& participant, const std::string& node_namespace,
                   const std::string& node_name)
    : writer_(participant,
              {"ros_discovery_info", &rmw_dds_common_msg_dds__ParticipantEntitiesInfo__desc,
               kDiscoveryInfo}) {
  NodeEndpoints endpoints = ros_endpoints_of(participant.get());
  rmw_dds_common_msg_dds__NodeEntitiesInfo_ node{};
  copy_text(node.node_namespace_, node_namespace);
  copy_text(node.node_name_, node_name);
  const auto sequence = [](std::vector<Gid>& gids) {
    const auto count = static_cast<std::uint32_t>(gids.size());
    return dds_sequence_rmw_dds_common_msg_dds__Gid_{count, count, gids.data(), false};
  };
  node.reader_gid_seq_ = sequence(endpoints.readers);
  node.writer_gid_seq_ = sequence(endpoints.writers);
  ParticipantEntitiesInfo info{};
  info.gid_ = gid_of(participant.get());
  info.node_entities_info_seq_ = {1, 1, &node, false};
  if (!writer_.write(info)) {
    throw DdsError("DDS: ros_discovery_info could not be written");
  }
}

}  // namespace needlesteer::ipc::ros2
