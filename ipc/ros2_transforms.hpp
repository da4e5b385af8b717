#pragma once
// Transforms as ROS 2's /tf and /tf_static carry them (tf2_msgs/TFMessage, docs/DAEMON.md "From
// ROS 2"): each a child frame's pose in one parent frame (the world). Made once with their frame
// ids, filled without allocating.
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ipc/ros2_topics.hpp"

namespace needlesteer::ipc::ros2 {

class TransformSamples {
 public:
  /// The child frames' ids, in the order `of` takes their poses; parent: the world's frame id.
  TransformSamples(std::string parent, std::vector<std::string> children);
  TransformSamples(const TransformSamples&) = delete;  // the sample points into the object
  TransformSamples& operator=(const TransformSamples&) = delete;

  /// The message of the children's poses in the parent (X_PC[i] for child i), stamped `stamp`:
  /// valid until the next call. As many poses as children.
  const TFMessage& of(const std::vector<Eigen::Isometry3d>& X_PC, const Time& stamp);

 private:
  std::string parent_;
  std::vector<std::string> children_;
  std::vector<geometry_msgs_msg_dds__TransformStamped_> transforms_;
  TFMessage message_{};
};

}  // namespace needlesteer::ipc::ros2
