#pragma once
// What ROS 2's graph learns of a node: rmw's ros_discovery_info topic (rmw_dds_common's
// ParticipantEntitiesInfo, Humble's form), one sample a participant saying which of its readers
// and writers belong to which node. With it, `ros2 node list` shows /needlesteerd and `ros2 node
// info` its topics (docs/DAEMON.md "From ROS 2"). No "rt/" prefix: it is rmw's own topic.
#include <string>
#include <vector>

#include <rmw_dds_common/msg/ParticipantEntitiesInfo_.h>

#include "ipc/endpoint.hpp"

namespace needlesteer::ipc::ros2 {

using ParticipantEntitiesInfo = rmw_dds_common_msg_dds__ParticipantEntitiesInfo_;
using Gid = rmw_dds_common_msg_dds__Gid_;

/// rmw's QoS of ros_discovery_info: reliable, transient local, the newest sample.
inline constexpr TopicQos kDiscoveryInfo{.reliable = true, .transient_local = true, .depth = 1};

/// A DDS entity's GUID as ROS 2 Humble's gid: its 16 bytes, then zeros.
Gid gid_of(dds_entity_t entity);

/// The participant's readers and writers of ROS 2 topics (names "rt/..."), their gids.
struct NodeEndpoints {
  std::vector<Gid> readers;
  std::vector<Gid> writers;
};
NodeEndpoints ros_endpoints_of(dds_entity_t participant);

/// Publishes the participant's one node and its endpoints on ros_discovery_info, at once (call it
/// once every endpoint exists); the writer keeps it for the graph's late joiners.
class NodeInfo {
 public:
  /// node_namespace: "/" or "/arm_1"; node_name: "needlesteerd".
  NodeInfo(const Participant& participant, const std::string& node_namespace,
           const std::string& node_name);

 private:
  Writer<ParticipantEntitiesInfo> writer_;
};

}  // namespace needlesteer::ipc::ros2
