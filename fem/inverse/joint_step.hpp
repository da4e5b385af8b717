#pragma once
// The joint step of the inverse controller (paper section IV): dq solving J dq = -T in the damped
// least-squares sense (a damped pseudo-inverse: the minimum-norm solution when J has full row
// rank, bounded near singularities). When it would move a joint more than max_step_rad (or its
// speed limit over one period), the damping is raised until it does not (Levenberg-Marquardt, by
// bisection on the damping, up to (kWeakDirections sigma_max(J))^2): the weak directions of J,
// which ask for large joint motions for little tip motion, are shed first and the
// well-conditioned ones keep their progress, where scaling the whole step would slow them all.
// What still does not fit is scaled as a whole. Then the acceleration limits: the step moves from
// the last period's towards it only as far as they allow. Last, the position limits clamp each
// joint. The least squares are in the joints scaled by their lever on the needle (joint_scale.hpp),
// with a row that keeps the needle from rolling and a cost on the step's change from the last
// (JointStepLimits::scale, roll_row, smoothing). How far the tracking step fits the bounds is its
// pace (JointStep::pace), by which the insertion slows.
#include <limits>
#include <optional>

#include <Eigen/Core>

#include "robot/joint_limits.hpp"
#include "robot/joint_vector.hpp"

namespace needlesteer::fem {

using ObjectiveJacobian = Eigen::Matrix<double, 4, 6>;

/// Directions of J weaker than this fraction of its strongest are the ones the damping sheds.
/// Measured on the default scenario (600-node gel, mean error): 0.01 0.079 mm, 0.1 0.067 mm, 0.3
/// 0.084 mm; without a ceiling the approach drifts sideways (docs/controller.md).
inline constexpr double kWeakDirections = 0.1;

/// The pace's floor (JointStep::pace): on a path the needle cannot follow the tracking step never
/// fits, and an insertion slowed without a floor would crawl (the S-curve limit with its pursuit
/// rows off took 14 times as long); a quarter keeps it within four times its schedule.
inline constexpr double kSlowestPace = 0.25;

struct JointStepLimits {
  double damping = 0.0;       ///< lambda^2 added to J J^T
  double max_step_rad = 0.0;  ///< per joint and step
  double period_s = 0.0;      ///< control period, for the speed and acceleration limits
  /// The step of the last period: the acceleration limits bound the change from it (the caller
  /// keeps it up to date; zero from rest).
  robot::JointVector last_step_rad = robot::JointVector::Zero();
  /// S: each joint's lever on the needle (joint_scale() at q, in (0, 1]; the caller sets it every
  /// step). The step is the damped least-squares step in z = S dq and max_step_rad bounds z: a
  /// joint with scale s turns up to max_step_rad / s, within its speed limit.
  robot::JointVector scale = robot::JointVector::Ones();
  /// The needle's roll about its own axis per radian of each joint, times a length (m/rad): a row
  /// below J whose target is 0 (joint_scale.hpp; zero: no row). The roll steers nothing, and joints
  /// with a small scale may turn only in combinations that do not roll the needle.
  Eigen::Matrix<double, 1, 6> roll_row = Eigen::Matrix<double, 1, 6>::Zero();
  /// mu (m^2): a change of the step from last_step_rad costs mu |S (dq - last_step_rad)|^2 in the
  /// least squares, as the step itself costs damping |S dq|^2. The shaft's stick and slip make the
  /// response to a step differ from J's; with no cost on the change the step then alternates
  /// between two motions every period (docs/controller.md). 0: no cost.
  double smoothing = 0.0;
};

/// A bound on the needle's bending stress, linearised at q: stress_Pa + gradient dq <= limit_Pa.
struct StressBound {
  double stress_Pa = 0.0;
  Eigen::Matrix<double, 1, 6> gradient_Pa_per_rad = Eigen::Matrix<double, 1, 6>::Zero();
  double limit_Pa = std::numeric_limits<double>::infinity();
};

struct JointStep {
  robot::JointVector dq_rad = robot::JointVector::Zero();
  /// The share of the tracking step the step bounds would let through, in (0, 1]: 1 / how far
  /// the damped least-squares step on T alone (at the base damping, without the smoothing's pull
  /// towards the last step) overshoots max_step_rad and the speed limits. Below 1 the bounds cut
  /// the motion the tracking needs: the damping then sheds J's weak directions (translating the
  /// needle base), the controller steers by bending the needle instead, and a target moving on at
  /// the same pace runs away from the tip. The insertion slows by it
  /// (InsertionSession::progress_factor): a setpoint faster than the joints can follow is followed
  /// as fast as they can, with the tracking kept (docs/controller.md "Pace").
  double pace = 1.0;
};

/// None when the step is not finite (J or T holds a NaN or an infinity): a fault for the caller to
/// report, never a silent zero step. Real-time safe.
std::optional<JointStep> joint_step(const ObjectiveJacobian& J, const Eigen::Vector4d& T,
                                    const robot::JointVector& q, const robot::JointLimits& limits,
                                    const JointStepLimits& step, const StressBound& stress = {});

}  // namespace needlesteer::fem
