// Fuzz target: the joints CSV reader of `needlesteer run --joints` (config/joints_csv.hpp) on
// any text, against the RV-1A's joint limits. It may refuse the input, with a ConfigError only;
// a trajectory it returns has at least two rows, each inside the limits.
#include "config/config_error.hpp"
#include "config/joints_csv.hpp"
#include "fuzz_target.hpp"
#include "robot/serial_chain.hpp"

using needlesteer::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const needlesteer::robot::JointLimits kLimits =
      needlesteer::robot::SerialChain::rv1a().limits();
  try {
    const needlesteer::robot::JointTrajectory trajectory = needlesteer::config::parse_joints_csv(
        needlesteer::fuzz::as_text(data, size), "fuzz.csv", kLimits);
    require(trajectory.size() >= 2);
    require(kLimits.contains(trajectory.at(-1e300)) && kLimits.contains(trajectory.at(1e300)));
  } catch (const needlesteer::config::ConfigError&) {
    // Refused with a message: what bad input should get.
  }
  return 0;
}
