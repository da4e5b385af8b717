#pragma once
// The last check before a joint command leaves the controller (ARCHITECTURE.md section 5c): the
// command is finite, inside the joint limits, and reached from the last admitted one inside the
// joint speed and acceleration limits over one period. A command that fails is not sent: the
// caller goes to FAULT and sends hold(), the last admitted command, standing. A stop (the last
// command again) is always admitted: it is the safe reaction, and the robot's own servo brakes.
// Real-time safe (no allocation): the reason is a fixed-size text.
#include "fem/sim/fault_text.hpp"
#include "robot/joint_limits.hpp"

namespace needlesteer::runtime {

class CommandGuard {
 public:
  /// The robot stands at q_rad (the start, or where a driver measured it).
  CommandGuard(robot::JointLimits limits, double period_s, robot::JointVector q_rad);

  /// Whether (q_rad, qdot_rad_s) may follow the last admitted command; if so it becomes the last.
  /// When not, `reason` says which joint and limit, with the numbers.
  bool admit(const robot::JointVector& q_rad, const robot::JointVector& qdot_rad_s,
             fem::FaultText& reason);
  /// The robot stands at q_rad: the next command is judged from there, at rest.
  void stand_at(const robot::JointVector& q_rad);

  /// The last admitted command: what a hold sends.
  [[nodiscard]] const robot::JointVector& last_q_rad() const { return last_q_rad_; }
  /// Its speed (the change from the one before, over the period).
  [[nodiscard]] const robot::JointVector& last_qdot_rad_s() const { return last_qdot_rad_s_; }

 private:
  [[nodiscard]] bool finite_and_inside(const robot::JointVector& q_rad,
                                       const robot::JointVector& qdot_rad_s,
                                       fem::FaultText& reason) const;
  [[nodiscard]] bool within_speed(const robot::JointVector& qdot_rad_s, const char* what,
                                  fem::FaultText& reason) const;
  [[nodiscard]] bool within_acceleration(const robot::JointVector& qdot_rad_s,
                                         fem::FaultText& reason) const;

  robot::JointLimits limits_;
  robot::JointVector last_q_rad_;
  robot::JointVector last_qdot_rad_s_ = robot::JointVector::Zero();
  double period_s_;
};

}  // namespace needlesteer::runtime
