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
// joint.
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

struct JointStepLimits {
  double damping = 0.0;       ///< lambda^2 added to J J^T
  double max_step_rad = 0.0;  ///< per joint and step
  double period_s = 0.0;      ///< control period, for the speed and acceleration limits
  /// The step of the last period: the acceleration limits bound the change from it (the caller
  /// keeps it up to date; zero from rest).
  robot::JointVector last_step_rad = robot::JointVector::Zero();
};

/// A bound on the needle's bending stress, linearised at q: stress_Pa + gradient dq <= limit_Pa.
struct StressBound {
  double stress_Pa = 0.0;
  Eigen::Matrix<double, 1, 6> gradient_Pa_per_rad = Eigen::Matrix<double, 1, 6>::Zero();
  double limit_Pa = std::numeric_limits<double>::infinity();
};

/// None when the step is not finite (J or T holds a NaN or an infinity): a fault for the caller to
/// report, never a silent zero step. Real-time safe.
std::optional<robot::JointVector> joint_step(const ObjectiveJacobian& J, const Eigen::Vector4d& T,
                                             const robot::JointVector& q,
                                             const robot::JointLimits& limits,
                                             const JointStepLimits& step,
                                             const StressBound& stress = {});

}  // namespace needlesteer::fem
