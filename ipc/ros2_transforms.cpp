#include "ipc/ros2_transforms.hpp"

#include <utility>

namespace needlesteer::ipc::ros2 {

TransformSamples::TransformSamples(std::string parent, std::vector<std::string> children)
    : parent_(std::move(parent)), children_(std::move(children)), transforms_(children_.size()) {
  for (std::size_t i = 0; i < children_.size(); ++i) {
    transforms_[i].header_.frame_id_ = parent_.data();
    transforms_[i].child_frame_id_ = children_[i].data();
  }
  const auto count = static_cast<std::uint32_t>(transforms_.size());
  message_.transforms_ = {count, count, transforms_.data(), false};
}

const TFMessage& TransformSamples::of(const std::vector<Eigen::Isometry3d>& X_PC,
                                      const Time& stamp) {
  for (std::size_t i = 0; i < transforms_.size() && i < X_PC.size(); ++i) {
    geometry_msgs_msg_dds__TransformStamped_& t = transforms_[i];
    t.header_.stamp_ = stamp;
    const Eigen::Vector3d p = X_PC[i].translation();
    const Eigen::Quaterniond q(X_PC[i].linear());
    t.transform_.translation_ = {p.x(), p.y(), p.z()};
    t.transform_.rotation_ = {q.x(), q.y(), q.z(), q.w()};
  }
  return message_;
}

}  // namespace needlesteer::ipc::ros2
