#pragma once
// A joint-space trajectory: joint positions at increasing times, linear in between and held
// before the first and after the last sample.
#include <vector>

#include "robot/joint_vector.hpp"

namespace needlesteer::robot {

class JointTrajectory {
 public:
  /// Appends a sample; times must increase (throws std::invalid_argument otherwise).
  void add(double t_s, const JointVector& q_rad);

  [[nodiscard]] JointVector at(double t_s) const;
  [[nodiscard]] double duration_s() const { return t_s_.empty() ? 0.0 : t_s_.back(); }
  [[nodiscard]] std::size_t size() const { return t_s_.size(); }
  [[nodiscard]] bool empty() const { return t_s_.empty(); }

 private:
  std::vector<double> t_s_;
  std::vector<JointVector> q_rad_;
};

}  // namespace needlesteer::robot
