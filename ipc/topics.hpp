#pragma once
// The topics of needlesteer (ARCHITECTURE.md section 4): names and types in ROS 2's conventions
// (topic "rt/[<robot namespace>/]<name>", type "needlesteer_msgs::msg::dds_::<Type>_"), and each
// topic's QoS. The robot's namespace (the participant's, daemon.robot_namespace) makes the topics
// of one robot its own: one controller per robot on a domain.
#include <dds/dds.h>
#include <needlesteer_msgs.h>

#include <cstdint>

namespace needlesteer::ipc {

using Time = builtin_interfaces_msg_dds__Time_;
using Trajectory = needlesteer_msgs_msg_dds__Trajectory_;
using Setpoint = needlesteer_msgs_msg_dds__Setpoint_;
using Command = needlesteer_msgs_msg_dds__Command_;
using JointState = needlesteer_msgs_msg_dds__JointState_;
using TipMeasurement = needlesteer_msgs_msg_dds__TipMeasurement_;
using MarkerMeasurement = needlesteer_msgs_msg_dds__MarkerMeasurement_;
using JointCommand = needlesteer_msgs_msg_dds__JointCommand_;
using TipError = needlesteer_msgs_msg_dds__TipError_;
using Status = needlesteer_msgs_msg_dds__Status_;

/// The most waypoints a Trajectory sample carries.
inline constexpr int kMaxTrajectoryPoints = 64;
static_assert(sizeof(Trajectory::points_g_m) / sizeof(double) == 3 * kMaxTrajectoryPoints);
/// The most gel markers a MarkerMeasurement sample carries (fem::kMaxMarkers).
inline constexpr int kMaxMarkers = 8;
static_assert(sizeof(MarkerMeasurement::positions_w_m) / sizeof(double) == 3 * kMaxMarkers);

/// Command::action.
enum class Action : std::uint8_t { start = 1, pause = 2, resume = 3, abort = 4, reset = 5 };

/// How a topic's samples are kept and delivered.
struct TopicQos {
  bool reliable = true;
  bool transient_local = false;  ///< a late subscriber gets the last samples
  int depth = 1;                 ///< keep-last history
  /// The readers' keep-last history, when deeper than the writers' (0: `depth`). The daemon's
  /// inputs judge every sample that came between two takes, in order, not only the newest: a
  /// refused one is counted even when a valid one follows it at once.
  int reader_depth = 0;
};

/// The QoS a reader of the topic asks for.
constexpr TopicQos reader_qos(TopicQos qos) {
  if (qos.reader_depth > qos.depth) {
    qos.depth = qos.reader_depth;
  }
  return qos;
}

/// The deeper reader history of the daemon's inputs: as many as a reader takes at once.
inline constexpr int kInputReaderDepth = 16;

/// Name (without the "rt/" prefix and the robot namespace), type and QoS of a topic, by its
/// sample type.
template <class Sample>
struct Topic;

template <>
struct Topic<Trajectory> {
  static constexpr const char* name = "needlesteer/trajectory";
  static constexpr const dds_topic_descriptor_t* descriptor =
      &needlesteer_msgs_msg_dds__Trajectory__desc;
  static constexpr TopicQos qos{.reliable = true, .transient_local = true, .depth = 1};
};

template <>
struct Topic<Setpoint> {
  static constexpr const char* name = "needlesteer/setpoint";
  static constexpr const dds_topic_descriptor_t* descriptor =
      &needlesteer_msgs_msg_dds__Setpoint__desc;
  static constexpr TopicQos qos{
      .reliable = true, .transient_local = true, .depth = 1, .reader_depth = kInputReaderDepth};
};

template <>
struct Topic<Command> {  // every command counts: a deeper history
  static constexpr const char* name = "needlesteer/command";
  static constexpr const dds_topic_descriptor_t* descriptor =
      &needlesteer_msgs_msg_dds__Command__desc;
  static constexpr TopicQos qos{.reliable = true, .transient_local = false, .depth = 16};
};

template <>
struct Topic<JointState> {  // a sensor stream: the newest sample is what matters
  static constexpr const char* name = "needlesteer/joint_state";
  static constexpr const dds_topic_descriptor_t* descriptor =
      &needlesteer_msgs_msg_dds__JointState__desc;
  static constexpr TopicQos qos{
      .reliable = false, .transient_local = false, .depth = 1, .reader_depth = kInputReaderDepth};
};

template <>
struct Topic<TipMeasurement> {  // a sensor stream, as joint_state
  static constexpr const char* name = "needlesteer/tip_measurement";
  static constexpr const dds_topic_descriptor_t* descriptor =
      &needlesteer_msgs_msg_dds__TipMeasurement__desc;
  static constexpr TopicQos qos{
      .reliable = false, .transient_local = false, .depth = 1, .reader_depth = kInputReaderDepth};
};

template <>
struct Topic<MarkerMeasurement> {  // a sensor stream, as joint_state
  static constexpr const char* name = "needlesteer/marker_measurement";
  static constexpr const dds_topic_descriptor_t* descriptor =
      &needlesteer_msgs_msg_dds__MarkerMeasurement__desc;
  static constexpr TopicQos qos{
      .reliable = false, .transient_local = false, .depth = 1, .reader_depth = kInputReaderDepth};
};

template <>
struct Topic<JointCommand> {
  static constexpr const char* name = "needlesteer/joint_command";
  static constexpr const dds_topic_descriptor_t* descriptor =
      &needlesteer_msgs_msg_dds__JointCommand__desc;
  static constexpr TopicQos qos{.reliable = true, .transient_local = false, .depth = 8};
};

template <>
struct Topic<TipError> {
  static constexpr const char* name = "needlesteer/tip_error";
  static constexpr const dds_topic_descriptor_t* descriptor =
      &needlesteer_msgs_msg_dds__TipError__desc;
  static constexpr TopicQos qos{.reliable = true, .transient_local = false, .depth = 8};
};

template <>
struct Topic<Status> {  // a late client sees the daemon's state at once
  static constexpr const char* name = "needlesteer/status";
  static constexpr const dds_topic_descriptor_t* descriptor =
      &needlesteer_msgs_msg_dds__Status__desc;
  static constexpr TopicQos qos{.reliable = true, .transient_local = true, .depth = 1};
};

/// The topic entity in the participant (the same entity for every call with the same name).
dds_entity_t create_topic(dds_entity_t participant, const dds_topic_descriptor_t* descriptor,
                          const char* name, const TopicQos& qos);

/// A QoS object for readers and writers of a topic (the caller deletes it with dds_delete_qos).
dds_qos_t* make_qos(const TopicQos& qos);

}  // namespace needlesteer::ipc
