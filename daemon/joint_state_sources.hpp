#pragma once
// One source of the robot's state at a time (docs/DAEMON.md "From ROS 2"): the native joint_state
// topic or the standard /joint_states, never a silent mix of the two. A sample from one while the
// other's newest is still fresh (younger than daemon.joint_state_max_age_s, what the loop would
// take) is refused with the reason, from both as long as both publish: the robot's state goes
// stale, which stops an insertion (FAULT) rather than steering on two drivers' readings.
#include <array>
#include <cstdint>
#include <string>

#include "daemon/input_checks.hpp"
#include "fem/sim/fault_text.hpp"

namespace needlesteer::daemon {

class JointStateSources {
 public:
  enum Source { native = 0, ros2 = 1 };

  /// The topics' DDS names, for the reason.
  JointStateSources(double fresh_s, std::string native_topic, std::string ros2_topic)
      : fresh_s_(fresh_s), topics_{std::move(native_topic), std::move(ros2_topic)} {}

  /// A sample from `source` came at now_ns: false, with the reason, while the other is fresh.
  bool accept(Source source, std::int64_t now_ns, fem::FaultText& reason) {
    last_ns_[source] = now_ns;
    const std::int64_t other_ns = last_ns_[1 - source];
    if (other_ns == 0 || seconds_since(other_ns, now_ns) > fresh_s_) {
      return true;
    }
    reason.format(
        "joint states on both %s and %s: one source of the robot's state at a time (stop one "
        "driver, or turn the standard topic off: ros2.topics.joint_states = \"\")",
        topics_[0].c_str(), topics_[1].c_str());
    return false;
  }

 private:
  double fresh_s_;
  std::array<std::string, 2> topics_;
  std::array<std::int64_t, 2> last_ns_{};
};

}  // namespace needlesteer::daemon
