#include "daemon/input_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace needlesteer::daemon {

bool setpoint_stale(bool have_setpoint, const TimedSetpoint& setpoint, std::int64_t now_ns,
                    double max_age_s) {
  return !have_setpoint || seconds_since(setpoint.received_ns, now_ns) > max_age_s;
}

bool another_controller(const OtherControllers& others, fem::FaultText& reason) {
  if (others.count == 0) {
    return false;
  }
  reason.format(
      "another controller commands this robot: %s. No command is sent until it is gone (then "
      "reset)",
      others.first.c_str());
  return true;
}

namespace {

// The joint farthest off and by how much, a NaN taken as the farthest (the reader refuses NaNs;
// this is the second line).
std::pair<int, double> largest_deviation(const robot::JointVector& error_rad) {
  int joint = 0;
  double deviation_rad = 0.0;
  for (int i = 0; i < robot::kJointCount && !std::isnan(deviation_rad); ++i) {
    if (!(std::abs(error_rad[i]) <= deviation_rad)) {
      deviation_rad = std::abs(error_rad[i]);
      joint = i;
    }
  }
  return {joint, deviation_rad};
}

}  // namespace

bool following_error(const TimedJointState& measured, const robot::JointVector& answered_rad,
                     std::int64_t now_ns, const JointStateLimits& limits,
                     robot::JointVector& error_rad, fem::FaultText& reason) {
  if (measured.received_ns == 0) {
    reason =
        "a robot driver is matched on joint_state but has sent no valid measurement: the robot's "
        "joints are not known";
    return false;
  }
  const double age_s = seconds_since(measured.received_ns, now_ns);
  if (age_s > limits.max_age_s) {
    reason.format(
        "the measured joint state is %.3f s old (daemon.joint_state_max_age_s = %.3f s): the "
        "robot driver stopped",
        age_s, limits.max_age_s);
    return false;
  }
  error_rad = measured.position_rad - answered_rad;
  const auto [joint, deviation_rad] = largest_deviation(error_rad);
  if (!(deviation_rad <= limits.max_deviation_rad)) {  // NaN-proof
    reason.format(
        "measured joint %d is %.4f rad from the command (daemon.max_joint_deviation_rad = %.4f): "
        "the robot does not follow",
        joint + 1, deviation_rad, limits.max_deviation_rad);
    return false;
  }
  return true;
}

void CommandHistory::record(std::uint32_t sequence_number, const robot::JointVector& q_rad) {
  recent_[sequence_number % recent_.size()] = {sequence_number, q_rad};
  newest_ = sequence_number;
}

const robot::JointVector& CommandHistory::answered(std::uint32_t sequence_number,
                                                   const robot::JointVector& fallback) const {
  const auto& [remembered, q_rad] = recent_[sequence_number % recent_.size()];
  return sequence_number != 0 && remembered == sequence_number ? q_rad : fallback;
}

const robot::JointVector* CommandHistory::remembered(std::uint32_t sequence_number) const {
  const auto& [number, q_rad] = recent_[sequence_number % recent_.size()];
  return sequence_number != 0 && number == sequence_number ? &q_rad : nullptr;
}

namespace {

// The point of the segment from a to b nearest to m (in joint space).
robot::JointVector nearest_on_segment(const robot::JointVector& a, const robot::JointVector& b,
                                      const robot::JointVector& m) {
  const robot::JointVector ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((m - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

}  // namespace

robot::JointVector CommandHistory::on_path(const robot::JointVector& measured_rad,
                                           const robot::JointVector& fallback) const {
  robot::JointVector best = fallback;
  double best_distance2 = std::numeric_limits<double>::infinity();
  const robot::JointVector* newer = remembered(newest_);
  // From the newest back: a later point wins a tie (a robot standing still has reached the last).
  for (std::uint32_t back = 1; newer != nullptr && back <= recent_.size(); ++back) {
    const robot::JointVector* older = newest_ > back ? remembered(newest_ - back) : nullptr;
    const robot::JointVector point =
        older != nullptr ? nearest_on_segment(*older, *newer, measured_rad) : *newer;
    if (const double distance2 = (point - measured_rad).squaredNorm(); distance2 < best_distance2) {
      best = point;
      best_distance2 = distance2;
    }
    newer = older;
  }
  return best;
}

bool OverrunWatch::exceeded(std::uint64_t overruns) {
  in_a_row_ = overruns > seen_ ? in_a_row_ + 1 : 0;
  seen_ = overruns;
  return limit_ > 0 && in_a_row_ >= limit_;
}

}  // namespace needlesteer::daemon
