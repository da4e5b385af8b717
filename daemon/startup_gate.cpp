#include "daemon/startup_gate.hpp"

namespace needlesteer::daemon {

void StartupGate::begin_cycle(std::int64_t now_ns) {
  if (!started_) {
    started_ = true;
    discovery_end_ns_ = now_ns + discovery_wait_ns_;
  }
  now_ns_ = now_ns;
}

const char* StartupGate::waiting_reason(bool pose_known) const {
  if (!discovery_over()) {
    return "waiting daemon.discovery_wait_s for DDS discovery to show any other controller of this "
           "robot: no joint command yet, actions wait";
  }
  if (!may_start(pose_known)) {
    return "waiting for the robot driver's joint states to agree on the robot's pose "
           "(daemon.expect_robot_driver): no joint command yet, START refused";
  }
  return nullptr;
}

}  // namespace needlesteer::daemon
