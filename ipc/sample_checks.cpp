#include "ipc/sample_checks.hpp"

#include <array>
#include <cmath>
#include <cstdio>

namespace needlesteer::ipc {

namespace {

constexpr std::uint32_t kNanosecondsPerSecond = 1'000'000'000;

bool accept_stamp(const char* topic, std::uint32_t sequence_number, const Time& stamp,
                  fem::FaultText& reason) {
  if (stamp.sec_ > 0 && stamp.nanosec_ < kNanosecondsPerSecond) {
    return true;
  }
  reason.format(
      "%s %u refused: stamp = %d s %u ns, not a wall-clock time (the time the reading "
      "describes, after the epoch)",
      topic, sequence_number, stamp.sec_, stamp.nanosec_);
  return false;
}

// A measured point (marker i, or the tip's position when i < 0): finite, and inside the cell
// (within kMaxMeasurementDistance_m of W's origin).
bool accept_point(const char* topic, std::uint32_t sequence_number, int i_marker,
                  const double* p_W_m, fem::FaultText& reason) {
  std::array<char, 32> what{};
  if (i_marker < 0) {
    std::snprintf(what.data(), what.size(), "position");
  } else {
    std::snprintf(what.data(), what.size(), "marker %d", i_marker);
  }
  double norm2_m2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(p_W_m[i])) {
      reason.format("%s %u refused: %s's %c = %g m, not finite", topic, sequence_number,
                    what.data(), "xyz"[i], p_W_m[i]);
      return false;
    }
    norm2_m2 += p_W_m[i] * p_W_m[i];
  }
  if (std::sqrt(norm2_m2) <= kMaxMeasurementDistance_m) {
    return true;
  }
  reason.format("%s %u refused: %s is %.3f m from the world origin, allowed within %.0f m", topic,
                sequence_number, what.data(), std::sqrt(norm2_m2), kMaxMeasurementDistance_m);
  return false;
}

}  // namespace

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
                        double tolerance_rad, fem::FaultText& reason, const char* topic) {
  for (int i = 0; i < robot::kJointCount; ++i) {
    const double q = sample.position_rad[i];
    if (!std::isfinite(q)) {
      reason.format("%s refused: joint %d = %g rad, not finite", topic, i + 1, q);
      return false;
    }
    if (q < limits.lower_rad[i] - tolerance_rad || q > limits.upper_rad[i] + tolerance_rad) {
      reason.format(
          "%s refused: joint %d = %.5f rad, allowed [%.5f, %.5f] rad (its limits "
          "and daemon.max_joint_deviation_rad)",
          topic, i + 1, q, limits.lower_rad[i] - tolerance_rad,
          limits.upper_rad[i] + tolerance_rad);
      return false;
    }
  }
  return true;
}

bool accept_tip_measurement(const TipMeasurement& sample, fem::FaultText& reason,
                            const char* topic) {
  if (!accept_stamp(topic, sample.sequence_number, sample.stamp, reason) ||
      !accept_point(topic, sample.sequence_number, -1, sample.position_w_m, reason)) {
    return false;
  }
  const double* u = sample.direction_w;
  const double length = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  if (std::abs(length - 1.0) <= kUnitTolerance) {  // false for a NaN or an infinity
    return true;
  }
  reason.format(
      "%s %u refused: direction = [%g, %g, %g], length %g, allowed a unit vector (within %g)",
      topic, sample.sequence_number, u[0], u[1], u[2], length, kUnitTolerance);
  return false;
}

bool accept_marker_measurement(const MarkerMeasurement& sample, fem::FaultText& reason,
                               const char* topic) {
  if (!accept_stamp(topic, sample.sequence_number, sample.stamp, reason)) {
    return false;
  }
  if (sample.count > static_cast<unsigned>(kMaxMarkers)) {
    reason.format("%s %u refused: count = %u, allowed 0 to %d", topic, sample.sequence_number,
                  sample.count, kMaxMarkers);
    return false;
  }
  for (unsigned i = 0; i < sample.count; ++i) {
    if (!accept_point(topic, sample.sequence_number, static_cast<int>(i),
                      &sample.positions_w_m[3 * i], reason)) {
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
