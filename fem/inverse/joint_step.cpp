#include "fem/inverse/joint_step.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/SVD>

namespace needlesteer::fem {

namespace {

using RollFreeJacobian = Eigen::Matrix<double, 5, 6>;

// J with the roll row below it (JointStepLimits::roll_row, its target 0).
RollFreeJacobian with_roll_row(const ObjectiveJacobian& J, const JointStepLimits& step) {
  RollFreeJacobian J_r;
  J_r << J, step.roll_row;
  return J_r;
}

// The damped least-squares step on (J; roll row) dq = (-T; 0) in z = S dq (S = diag(step.scale),
// joint_scale.hpp), with the change from the last step costing step.smoothing: it minimises
//   |J_r dq + T_r|^2 + damping |S dq|^2 + mu |S (dq - last)|^2,
// which is damped_step about the anchor a = mu / (damping + mu) last, with damping + mu:
// dq = a + d, d the damped step on T_r + J_r a. J_z = J_r S^-1 is the Jacobian in z.
robot::JointVector damped_step(const ObjectiveJacobian& J, const Eigen::Vector4d& T, double damping,
                               const JointStepLimits& step) {
  const double mu = step.smoothing;
  const RollFreeJacobian J_r = with_roll_row(J, step);
  const robot::JointVector anchor =
      mu > 0.0 ? robot::JointVector(mu / (damping + mu) * step.last_step_rad)
               : robot::JointVector::Zero();
  const RollFreeJacobian J_z = J_r * step.scale.cwiseInverse().asDiagonal();
  Eigen::Matrix<double, 5, 5> normal = J_z * J_z.transpose();
  normal.diagonal().array() += damping + mu;
  Eigen::Matrix<double, 5, 1> rhs;
  rhs << T, 0.0;
  rhs += J_r * anchor;
  return anchor +
         step.scale.cwiseInverse().asDiagonal() * (-J_z.transpose() * normal.ldlt().solve(rhs));
}

// How far over its per-step bound the step takes the worst joint (<= 1: it fits).
double overshoot(const robot::JointVector& dq, const robot::JointLimits& limits,
                 const JointStepLimits& step) {
  double worst = 0.0;
  for (int i = 0; i < dq.size(); ++i) {
    const double largest =
        std::min(step.max_step_rad / step.scale[i], limits.speed_max_rad_s[i] * step.period_s);
    worst = std::max(worst, std::abs(dq[i]) / largest);
  }
  return worst;
}

// The step that, of those meeting the stress bound as an equality, is closest to dq in the metric
// of the damped normal equations in z (J_r^T J_r + damping S^2, the step's change not counted):
// it moves first along the directions that change T least (J's null space), and gives up on T
// only as far as the bound needs.
robot::JointVector bounded_step(const ObjectiveJacobian& J, const robot::JointVector& dq,
                                double damping, const JointStepLimits& step,
                                const StressBound& stress) {
  const double excess = stress.stress_Pa + stress.gradient_Pa_per_rad.dot(dq) - stress.limit_Pa;
  if (excess <= 0.0) {
    return dq;
  }
  const RollFreeJacobian J_r = with_roll_row(J, step);
  Eigen::Matrix<double, 6, 6> metric = J_r.transpose() * J_r;
  metric.diagonal() += std::max(damping, 1e-12) * step.scale.cwiseAbs2();
  const robot::JointVector towards = metric.ldlt().solve(stress.gradient_Pa_per_rad.transpose());
  const double along = stress.gradient_Pa_per_rad.dot(towards);
  return along > 0.0 ? robot::JointVector(dq - towards * (excess / along)) : dq;
}

// The acceleration limits: each joint's step changes by at most a_max dt^2 from the last period's.
// The step moves from the last one towards dq as far as the tightest joint allows, a blend of two
// steps inside the speed limits, so it stays inside them.
robot::JointVector accelerated_step(const robot::JointVector& dq, const robot::JointLimits& limits,
                                    const JointStepLimits& step) {
  if (step.period_s <= 0.0) {
    return dq;
  }
  const robot::JointVector change = dq - step.last_step_rad;
  double fraction = 1.0;
  for (int i = 0; i < dq.size(); ++i) {
    const double largest = limits.acceleration_max_rad_s2[i] * step.period_s * step.period_s;
    if (std::abs(change[i]) > largest) {
      fraction = std::min(fraction, largest / std::abs(change[i]));
    }
  }
  return step.last_step_rad + fraction * change;
}

}  // namespace

std::optional<JointStep> joint_step(const ObjectiveJacobian& J, const Eigen::Vector4d& T,
                                    const robot::JointVector& q, const robot::JointLimits& limits,
                                    const JointStepLimits& step, const StressBound& stress) {
  double damping = step.damping;
  robot::JointVector dq = damped_step(J, T, damping, step);
  if (!dq.allFinite() || !stress.gradient_Pa_per_rad.allFinite() || std::isnan(stress.stress_Pa)) {
    return std::nullopt;
  }
  if (overshoot(dq, limits, step) > 1.0) {
    // Levenberg-Marquardt: raise the damping until the step fits, which sheds the weak directions
    // of J first (those that ask for large joint motions for little tip motion). Only up to
    // (kWeakDirections sigma_max)^2: more would also bend the strong directions towards the
    // gradient, whose tip motion is not along T (the robot's Jacobian is anisotropic), so what
    // still does not fit is scaled as a whole, which keeps its direction.
    const ObjectiveJacobian J_z = J * step.scale.cwiseInverse().asDiagonal();
    const double sigma_max = Eigen::JacobiSVD<ObjectiveJacobian>(J_z).singularValues()[0];
    const double ceiling = std::max(step.damping, std::pow(kWeakDirections * sigma_max, 2));
    double low = std::max(step.damping, 1e-12);
    double high = low;
    while (high < ceiling && overshoot(damped_step(J, T, high, step), limits, step) > 1.0) {
      low = high;
      high = std::min(10.0 * high, ceiling);
    }
    if (overshoot(damped_step(J, T, high, step), limits, step) <= 1.0) {
      for (int k = 0; k < 40; ++k) {
        const double mid = std::sqrt(low * high);
        (overshoot(damped_step(J, T, mid, step), limits, step) > 1.0 ? low : high) = mid;
      }
    }
    damping = high;
    dq = damped_step(J, T, damping, step);
  }
  dq = bounded_step(J, dq, damping, step, stress);
  dq /= std::max(1.0, overshoot(dq, limits, step));
  dq = accelerated_step(dq, limits, step);
  if (!dq.allFinite()) {
    return std::nullopt;
  }
  // The pace (JointStep::pace) is the tracking step's: with the smoothing's pull towards the last
  // step, a lagging tip would not show in it.
  JointStepLimits tracking = step;
  tracking.smoothing = 0.0;
  const double pace = std::max(
      kSlowestPace,
      1.0 / std::max(1.0, overshoot(damped_step(J, T, step.damping, tracking), limits, step)));
  // Position limits: a joint at its limit stops there, the others keep their step.
  return JointStep{.dq_rad = limits.clamp(q + dq) - q, .pace = pace};
}

}  // namespace needlesteer::fem
