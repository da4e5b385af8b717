#pragma once
// The last check before a joint command leaves the controller (ARCHITECTURE.md section 5c): the
// command is finite, inside the joint limits, and reached from the last admitted one inside the
// joint speed and acceleration limits over one period. A command that fails is not sent: the
// caller goes to FAULT and sends hold(), the last admitted command, standing. A stop (the last
// command again) is always admitted: it is the safe reaction, and the robot's own servo brakes.
// The rule is also free functions (command_motion, admissible), so that a test judges a recorded
// stream of commands by the guard's own limits. Real-time safe (no allocation): the reason is a
// fixed-size text.
#include "fem/sim/fault_text.hpp"
#include "robot/joint_limits.hpp"

namespace needlesteer::runtime {

/// The last admitted command: where it sends the robot, and the speed it moved there at.
struct AdmittedCommand {
  robot::JointVector q_rad;
  robot::JointVector qdot_rad_s = robot::JointVector::Zero();
};

/// How a command moves the robot, a period after the last admitted one: the speed it moves each
/// joint at, and that speed's change from the last one's. A stop (the last command again) is at
/// rest at once, whatever the speed before it: its speed and acceleration are zero.
struct CommandMotion {
  robot::JointVector qdot_rad_s;
  robot::JointVector acceleration_rad_s2;
  bool stop = false;
};

/// The motion of command q_rad after `last`, period_s later. Real-time safe.
CommandMotion command_motion(const AdmittedCommand& last, const robot::JointVector& q_rad,
                             double period_s);

/// The guard's rule: whether the command (q_rad, qdot_rad_s) may follow `last` a period_s later
/// under `limits` (finite, inside the joint limits, and a stop aside, its motion and its own
/// velocity inside the speed limits and its motion inside the acceleration limits). When not,
/// `reason` says which joint and limit, with the numbers. Real-time safe.
bool admissible(const robot::JointLimits& limits, double period_s, const AdmittedCommand& last,
                const robot::JointVector& q_rad, const robot::JointVector& qdot_rad_s,
                fem::FaultText& reason);

class CommandGuard {
 public:
  /// The robot stands at q_rad (the start, or where a driver measured it).
  CommandGuard(robot::JointLimits limits, double period_s, robot::JointVector q_rad);

  /// Whether (q_rad, qdot_rad_s) may follow the last admitted command (admissible); if so it
  /// becomes the last. When not, `reason` says which joint and limit, with the numbers.
  bool admit(const robot::JointVector& q_rad, const robot::JointVector& qdot_rad_s,
             fem::FaultText& reason);
  /// The robot stands at q_rad: the next command is judged from there, at rest.
  void stand_at(const robot::JointVector& q_rad);

  /// The last admitted command: what a hold sends.
  [[nodiscard]] const robot::JointVector& last_q_rad() const { return last_.q_rad; }
  /// Its speed (the change from the one before, over the period).
  [[nodiscard]] const robot::JointVector& last_qdot_rad_s() const { return last_.qdot_rad_s; }

 private:
  robot::JointLimits limits_;
  AdmittedCommand last_;
  double period_s_;
};

}  // namespace needlesteer::runtime
