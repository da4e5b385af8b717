// Fuzz target: the DDS reader's checks of every input sample (ipc/sample_checks.hpp) on any bytes.
// The first byte picks the sample type (setpoint, command, joint state, trajectory, tip
// measurement, marker measurement); the rest are
// its bytes as they would arrive (the types are fixed-size: no pointer to follow). A sample the
// checks accept must hold what the control loop relies on; one they refuse must say why.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

#include "fuzz_target.hpp"
#include "ipc/sample_checks.hpp"
#include "robot/serial_chain.hpp"

namespace {

using needlesteer::fuzz::require;
namespace ipc = needlesteer::ipc;

template <class Sample>
Sample sample_from(const std::uint8_t* data, std::size_t size) {
  Sample sample{};
  std::memcpy(&sample, data, std::min(size, sizeof sample));
  return sample;
}

bool joint_state_holds(const ipc::JointState& state, const needlesteer::robot::JointLimits& limits,
                       double tolerance_rad) {
  for (int i = 0; i < needlesteer::robot::kJointCount; ++i) {
    const double q = state.position_rad[i];
    if (!std::isfinite(q) || q < limits.lower_rad[i] - tolerance_rad ||
        q > limits.upper_rad[i] + tolerance_rad) {
      return false;
    }
  }
  return true;
}

bool trajectory_holds(const ipc::Trajectory& trajectory) {
  if (trajectory.point_count < 2 || trajectory.point_count > ipc::kMaxTrajectoryPoints) {
    return false;
  }
  return std::all_of(trajectory.points_g_m, trajectory.points_g_m + 3 * trajectory.point_count,
                     [](double x) { return std::isfinite(x); });
}

bool stamp_holds(const ipc::Time& stamp) {
  return stamp.sec_ > 0 && stamp.nanosec_ < 1'000'000'000;
}

// Whether x <= limit; nullopt within rounding of the limit, where the checks' sums and this
// oracle's may round apart (clang contracts them into fused multiply-adds as it sees fit).
std::optional<bool> within(double x, double limit) {
  if (std::abs(x - limit) <= 1e-12 * limit) {
    return std::nullopt;
  }
  return x <= limit;  // false for a NaN
}

// Both known true: true; one known false: false; else not known.
std::optional<bool> both(std::optional<bool> a, std::optional<bool> b) {
  if ((a && !*a) || (b && !*b)) {
    return false;
  }
  if (!a || !b) {
    return std::nullopt;
  }
  return true;
}

std::optional<bool> point_holds(const double* p) {
  if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
    return false;
  }
  return within(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), ipc::kMaxMeasurementDistance_m);
}

std::optional<bool> tip_holds(const ipc::TipMeasurement& tip) {
  const double* u = tip.direction_w;
  const double length = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  return both(both(stamp_holds(tip.stamp), point_holds(tip.position_w_m)),
              within(std::abs(length - 1.0), ipc::kUnitTolerance));
}

std::optional<bool> markers_hold(const ipc::MarkerMeasurement& markers) {
  if (!stamp_holds(markers.stamp) || markers.count > ipc::kMaxMarkers) {
    return false;
  }
  std::optional<bool> holds = true;
  for (unsigned i = 0; i < markers.count; ++i) {
    holds = both(holds, point_holds(&markers.positions_w_m[3 * i]));
  }
  return holds;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const needlesteer::robot::JointLimits kLimits =
      needlesteer::robot::SerialChain::rv1a().limits();
  constexpr double kTolerance_rad = 0.05;
  if (size == 0) {
    return 0;
  }
  needlesteer::fem::FaultText reason;
  bool accepted = false;
  switch (data[0] % 6) {
    case 0: {
      const auto setpoint = sample_from<ipc::Setpoint>(data + 1, size - 1);
      accepted = ipc::accept_setpoint(setpoint, reason);
      require(!accepted || (std::isfinite(setpoint.progress) && setpoint.progress >= 0.0 &&
                            setpoint.progress <= 1.0));
      break;
    }
    case 1: {
      const auto command = sample_from<ipc::Command>(data + 1, size - 1);
      accepted = ipc::accept_command(command, reason);
      require(!accepted || (command.action >= 1 && command.action <= 5));
      break;
    }
    case 2: {
      const auto state = sample_from<ipc::JointState>(data + 1, size - 1);
      accepted = ipc::accept_joint_state(state, kLimits, kTolerance_rad, reason);
      require(accepted == joint_state_holds(state, kLimits, kTolerance_rad));
      break;
    }
    case 3: {
      const auto trajectory = sample_from<ipc::Trajectory>(data + 1, size - 1);
      accepted = ipc::accept_trajectory(trajectory, reason);
      require(accepted == trajectory_holds(trajectory));
      break;
    }
    case 4: {
      const auto tip = sample_from<ipc::TipMeasurement>(data + 1, size - 1);
      accepted = ipc::accept_tip_measurement(tip, reason);
      const std::optional<bool> holds = tip_holds(tip);
      require(!holds || accepted == *holds);
      break;
    }
    default: {
      const auto markers = sample_from<ipc::MarkerMeasurement>(data + 1, size - 1);
      accepted = ipc::accept_marker_measurement(markers, reason);
      const std::optional<bool> holds = markers_hold(markers);
      require(!holds || accepted == *holds);
      break;
    }
  }
  require(accepted || !reason.empty());
  return 0;
}
