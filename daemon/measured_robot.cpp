#include "daemon/measured_robot.hpp"

namespace needlesteer::daemon {

void MeasuredRobot::start(std::int64_t now_ns, bool driver_matched) {
  measured_ = driver_matched || (newest_.received_ns != 0 &&
                                 seconds_since(newest_.received_ns, now_ns) <= limits_.max_age_s);
}

MeasuredRobot::Reading MeasuredRobot::read(runtime::LatestValue<TimedJointState>& mailbox,
                                           bool stepping, std::int64_t now_ns,
                                           const CommandHistory& commands,
                                           const robot::JointVector& last_rad,
                                           robot::JointVector& error_rad, fem::FaultText& reason) {
  const bool fresh = mailbox.read_new(newest_);
  if (!stepping) {
    const bool anchor = fresh && anchor_pending_;
    anchor_pending_ = anchor_pending_ && !anchor;
    return anchor ? Reading::anchor : Reading::none;
  }
  anchor_pending_ = false;
  if (!measured_) {
    return Reading::none;
  }
  const robot::JointVector& answered = commands.answered(newest_.command_sequence_number, last_rad);
  return following_error(newest_, answered, now_ns, limits_, error_rad, reason) ? Reading::following
                                                                                : Reading::fault;
}

}  // namespace needlesteer::daemon
