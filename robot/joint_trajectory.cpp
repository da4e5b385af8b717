#include "robot/joint_trajectory.hpp"

#include <algorithm>
#include <stdexcept>

namespace needlesteer::robot {

void JointTrajectory::add(double t_s, const JointVector& q_rad) {
  if (!t_s_.empty() && t_s <= t_s_.back()) {
    throw std::invalid_argument("joint trajectory times must increase");
  }
  t_s_.push_back(t_s);
  q_rad_.push_back(q_rad);
}

JointVector JointTrajectory::at(double t_s) const {
  if (t_s_.empty()) {
    throw std::logic_error("empty joint trajectory");
  }
  if (t_s <= t_s_.front()) {
    return q_rad_.front();
  }
  if (t_s >= t_s_.back()) {
    return q_rad_.back();
  }
  const auto after = std::upper_bound(t_s_.begin(), t_s_.end(), t_s);
  const auto i = static_cast<std::size_t>(after - t_s_.begin());
  const double s = (t_s - t_s_[i - 1]) / (t_s_[i] - t_s_[i - 1]);
  return (1.0 - s) * q_rad_[i - 1] + s * q_rad_[i];
}

}  // namespace needlesteer::robot
