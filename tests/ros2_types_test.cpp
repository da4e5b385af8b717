// The standard ROS 2 messages' DDS types (idl/ros2/): registered under ROS 2's wire names, which
// DDS matches topics by: <package>::msg::dds_::<Name>_ (what rmw_cyclonedds and rmw_fastrtps make
// of a ROS 2 type), with the members the upstream .msg files give.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "diagnostic_msgs/msg/DiagnosticArray_.h"
#include "geometry_msgs/msg/PoseArray_.h"
#include "geometry_msgs/msg/PoseStamped_.h"
#include "nav_msgs/msg/Path_.h"
#include "rmw_dds_common/msg/ParticipantEntitiesInfo_.h"
#include "sensor_msgs/msg/JointState_.h"
#include "std_msgs/msg/Float64MultiArray_.h"
#include "std_msgs/msg/String_.h"
#include "tf2_msgs/msg/TFMessage_.h"
#include "trajectory_msgs/msg/JointTrajectory_.h"
#include "visualization_msgs/msg/MarkerArray_.h"

TEST_CASE("The standard ROS 2 types are registered under ROS 2's DDS type names", "[ipc][ros2]") {
  const std::vector<std::pair<const dds_topic_descriptor_t*, std::string>> types{
      {&sensor_msgs_msg_dds__JointState__desc, "sensor_msgs::msg::dds_::JointState_"},
      {&std_msgs_msg_dds__Float64MultiArray__desc, "std_msgs::msg::dds_::Float64MultiArray_"},
      {&std_msgs_msg_dds__String__desc, "std_msgs::msg::dds_::String_"},
      {&trajectory_msgs_msg_dds__JointTrajectory__desc,
       "trajectory_msgs::msg::dds_::JointTrajectory_"},
      {&geometry_msgs_msg_dds__PoseStamped__desc, "geometry_msgs::msg::dds_::PoseStamped_"},
      {&geometry_msgs_msg_dds__PoseArray__desc, "geometry_msgs::msg::dds_::PoseArray_"},
      {&nav_msgs_msg_dds__Path__desc, "nav_msgs::msg::dds_::Path_"},
      {&tf2_msgs_msg_dds__TFMessage__desc, "tf2_msgs::msg::dds_::TFMessage_"},
      {&visualization_msgs_msg_dds__MarkerArray__desc,
       "visualization_msgs::msg::dds_::MarkerArray_"},
      {&diagnostic_msgs_msg_dds__DiagnosticArray__desc,
       "diagnostic_msgs::msg::dds_::DiagnosticArray_"},
      {&rmw_dds_common_msg_dds__ParticipantEntitiesInfo__desc,
       "rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_"},
  };
  for (const auto& [descriptor, name] : types) {
    CHECK(std::string(descriptor->m_typename) == name);
    CHECK(descriptor->m_nkeys == 0U);  // ROS 2's messages have no key
  }
}

TEST_CASE("The ROS 2 types hold the upstream messages' members", "[ipc][ros2]") {
  // Humble's Gid: 24 bytes (16 from Iron on: ros2/upstream/README.md).
  CHECK(sizeof(rmw_dds_common_msg_dds__Gid_::data_) == 24U);
  // Marker's constants, as the .msg numbers them.
  CHECK(visualization_msgs_msg_dds__Marker_Constants_LINE_STRIP_ == 4);
  CHECK(visualization_msgs_msg_dds__Marker_Constants_DELETEALL_ == 3);
  const sensor_msgs_msg_dds__JointState_ state{};
  CHECK(state.name_._length == 0U);
  CHECK(state.position_._length == 0U);
  CHECK(state.header_.stamp_.sec_ == 0);
  // In the .msg's order, which is the order on the wire (CDR has no member names).
  using JointState = sensor_msgs_msg_dds__JointState_;
  CHECK(offsetof(JointState, header_) < offsetof(JointState, name_));
  CHECK(offsetof(JointState, name_) < offsetof(JointState, position_));
  CHECK(offsetof(JointState, position_) < offsetof(JointState, velocity_));
  CHECK(offsetof(JointState, velocity_) < offsetof(JointState, effort_));
  using Time = builtin_interfaces_msg_dds__Time_;
  CHECK(offsetof(Time, sec_) < offsetof(Time, nanosec_));
}
