#pragma once
// How much each joint moves the needle, the metric of the inverse controller's joint step.
//
// The step (joint_step) is the damped least-squares step, and its per-step bound is in radians of
// each joint. Both treat a radian of every joint alike. Near the wrist singularity (joint 5 close
// to 0: joints 4 and 6 aligned) a radian of joint 4 barely tilts the needle, so the minimum-norm
// step never turns it, and a needle that must tilt across the plane of the robot's arm is moved
// sideways by the base joint instead: it bends outside the gel and the tip falls off the path
// (docs/controller.md, "Steering in every direction"). The scale s_i of joint i is its lever on the
// needle's line relative to a full tilt of the needle (length l) about its base,
//   s_i = clamp((l |P w_i| + |P v_i|) / l, s_min, 1),  P = I - u u^T (u the needle's axis),
// with w_i and v_i the angular and linear velocity of the needle base for a unit rate of joint i
// (the roll about the needle's own axis moves nothing and does not count). The step is then the
// damped least-squares step in z = S dq, and bounded there: a joint that moves the needle little
// may turn further, up to its own speed and acceleration limits.
#include "robot/joint_vector.hpp"
#include "robot/serial_chain.hpp"

namespace needlesteer::fem {

/// The smallest scale: a joint that does not move the needle's line at all (joint 6 about a needle
/// on its axis, joint 4 at the wrist singularity) turns at most 1 / kMinJointScale times the step
/// bound, before its speed limit.
inline constexpr double kMinJointScale = 0.05;

struct JointMetric {
  robot::JointVector scale = robot::JointVector::Ones();  ///< s
  /// l (u . w_i): the needle's roll per radian of joint i, times its length (m/rad). Joint 4 at
  /// the wrist singularity and joint 6 only roll the needle: they are cheap (small s) only as a
  /// pair whose rolls cancel (joint 4 re-aims joint 5, joint 6 turns back), which this row, with
  /// target 0 in the step, asks for.
  Eigen::Matrix<double, 1, 6> roll_row_m = Eigen::Matrix<double, 1, 6>::Zero();
};

/// The metric for the frames X_RL of the joints: X_RB is the needle base in R for them, length_m
/// the needle's length. Real-time safe.
JointMetric joint_metric(const robot::LinkFrames& X_RL, const Eigen::Isometry3d& X_RB,
                         double length_m);

/// The angle between the axes of joints 4 and 6 (rad): the distance of a spherical wrist from its
/// singularity, where they align. Real-time safe.
double wrist_singularity_angle(const robot::LinkFrames& X_RL);

}  // namespace needlesteer::fem
