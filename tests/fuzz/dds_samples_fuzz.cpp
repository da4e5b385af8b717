// Fuzz target: the DDS reader's checks of every input sample (ipc/sample_checks.hpp) on any bytes.
// The first byte picks the sample type (setpoint, command, joint state, trajectory); the rest are
// its bytes as they would arrive (the types are fixed-size: no pointer to follow). A sample the
// checks accept must hold what the control loop relies on; one they refuse must say why.
#include <algorithm>
#include <cmath>
#include <cstring>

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
  switch (data[0] % 4) {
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
    default: {
      const auto trajectory = sample_from<ipc::Trajectory>(data + 1, size - 1);
      accepted = ipc::accept_trajectory(trajectory, reason);
      require(accepted == trajectory_holds(trajectory));
      break;
    }
  }
  require(accepted || !reason.empty());
  return 0;
}
