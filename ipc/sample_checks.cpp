#include "ipc/sample_checks.hpp"

#include <cmath>

namespace needlesteer::ipc {

bool accept_setpoint(const Setpoint& sample, fem::FaultText& reason) {
  if (std::isfinite(sample.progress) && sample.progress >= 0.0 && sample.progress <= 1.0) {
    return true;
  }
  reason.format("setpoint %u refused: progress = %g, allowed [0, 1]", sample.sequence_number,
                sample.progress);
  return false;
}

bool accept_command(const Command& sample, fem::FaultText& reason) {
  if (sample.action >= static_cast<std::uint8_t>(Action::start) &&
      sample.action <= static_cast<std::uint8_t>(Action::reset)) {
    return true;
  }
  reason.format(
      "command %u refused: action = %u, allowed 1 start, 2 pause, 3 resume, 4 abort, 5 reset",
      sample.sequence_number, static_cast<unsigned>(sample.action));
  return false;
}

bool accept_joint_state(const JointState& sample, const robot::JointLimits& limits,
                        double tolerance_rad, fem::FaultText& reason) {
  for (int i = 0; i < robot::kJointCount; ++i) {
    const double q = sample.position_rad[i];
    if (!std::isfinite(q)) {
      reason.format("joint_state refused: joint %d = %g rad, not finite", i + 1, q);
      return false;
    }
    if (q < limits.lower_rad[i] - tolerance_rad || q > limits.upper_rad[i] + tolerance_rad) {
      reason.format(
          "joint_state refused: joint %d = %.5f rad, allowed [%.5f, %.5f] rad (its limits "
          "and daemon.max_joint_deviation_rad)",
          i + 1, q, limits.lower_rad[i] - tolerance_rad, limits.upper_rad[i] + tolerance_rad);
      return false;
    }
  }
  return true;
}

bool accept_trajectory(const Trajectory& sample, fem::FaultText& reason) {
  if (sample.point_count < 2 || sample.point_count > static_cast<unsigned>(kMaxTrajectoryPoints)) {
    reason.format("trajectory %u refused: point_count = %u, allowed 2 to %d",
                  sample.sequence_number, sample.point_count, kMaxTrajectoryPoints);
    return false;
  }
  for (unsigned i = 0; i < 3 * sample.point_count; ++i) {
    if (!std::isfinite(sample.points_g_m[i])) {
      reason.format("trajectory %u refused: point %u's %c = %g m, not finite",
                    sample.sequence_number, i / 3, "xyz"[i % 3], sample.points_g_m[i]);
      return false;
    }
  }
  return true;
}

}  // namespace needlesteer::ipc
