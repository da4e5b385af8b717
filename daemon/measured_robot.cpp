#include "daemon/measured_robot.hpp"

namespace needlesteer::daemon {

void MeasuredRobot::start(std::int64_t now_ns, bool driver_matched) {
  measured_ = driver_matched || (newest_.received_ns != 0 &&
                                 seconds_since(newest_.received_ns, now_ns) <= limits_.max_age_s);
}

bool MeasuredRobot::agreed() {
  const robot::JointVector& q = newest_.position_rad;
  if (!q.allFinite()) {
    agreeing_ = 0;
    return false;
  }
  if (agreeing_ == 0 || (q - run_first_rad_).cwiseAbs().maxCoeff() > kAgreement_rad) {
    run_first_rad_ = q;
    agreeing_ = 0;
  }
  return ++agreeing_ >= kAgreeingSamples;
}

MeasuredRobot::Reading MeasuredRobot::read(runtime::LatestValue<TimedJointState>& mailbox,
                                           bool stepping, std::int64_t now_ns,
                                           const CommandHistory& commands,
                                           const robot::JointVector& last_rad,
                                           robot::JointVector& error_rad, fem::FaultText& reason) {
  const bool fresh = mailbox.read_new(newest_);
  if (!stepping) {
    const bool anchor = fresh && anchor_pending_ && agreed();
    if (anchor) {
      anchor_pending_ = false;
      agreeing_ = 0;
      pose_known_ = true;
    }
    return anchor ? Reading::anchor : Reading::none;
  }
  anchor_pending_ = false;
  agreeing_ = 0;
  if (!measured_) {
    return Reading::none;
  }
  const robot::JointVector answered =
      newest_.answers_on_path ? commands.on_path(newest_.position_rad, last_rad)
                              : commands.answered(newest_.command_sequence_number, last_rad);
  return following_error(newest_, answered, now_ns, limits_, error_rad, reason) ? Reading::following
                                                                                : Reading::fault;
}

}  // namespace needlesteer::daemon
