#include "fem/inverse/joint_step.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/SVD>

namespace needlesteer::fem {

namespace {

robot::JointVector damped_step(const ObjectiveJacobian& J, const Eigen::Vector4d& T,
                               double damping) {
  Eigen::Matrix4d normal = J * J.transpose();
  normal.diagonal().array() += damping;
  return -J.transpose() * normal.ldlt().solve(T);
}

// How far over its per-step bound the step takes the worst joint (<= 1: it fits).
double overshoot(const robot::JointVector& dq, const robot::JointLimits& limits,
                 const JointStepLimits& step) {
  double worst = 0.0;
  for (int i = 0; i < dq.size(); ++i) {
    const double largest = std::min(step.max_step_rad, limits.speed_max_rad_s[i] * step.period_s);
    worst = std::max(worst, std::abs(dq[i]) / largest);
  }
  return worst;
}

// The step that, of those meeting the stress bound as an equality, is closest to dq in the metric
// of the damped normal equations (J^T J + damping I): it moves first along the directions that
// change T least (J's null space), and gives up on T only as far as the bound needs.
robot::JointVector bounded_step(const ObjectiveJacobian& J, const robot::JointVector& dq,
                                double damping, const StressBound& stress) {
  const double excess = stress.stress_Pa + stress.gradient_Pa_per_rad.dot(dq) - stress.limit_Pa;
  if (excess <= 0.0) {
    return dq;
  }
  Eigen::Matrix<double, 6, 6> metric = J.transpose() * J;
  metric.diagonal().array() += std::max(damping, 1e-12);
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

std::optional<robot::JointVector> joint_step(const ObjectiveJacobian& J, const Eigen::Vector4d& T,
                                             const robot::JointVector& q,
                                             const robot::JointLimits& limits,
                                             const JointStepLimits& step,
                                             const StressBound& stress) {
  double damping = step.damping;
  robot::JointVector dq = damped_step(J, T, damping);
  if (!dq.allFinite() || !stress.gradient_Pa_per_rad.allFinite() || std::isnan(stress.stress_Pa)) {
    return std::nullopt;
  }
  if (overshoot(dq, limits, step) > 1.0) {
    // Levenberg-Marquardt: raise the damping until the step fits, which sheds the weak directions
    // of J first (those that ask for large joint motions for little tip motion). Only up to
    // (kWeakDirections sigma_max)^2: more would also bend the strong directions towards the
    // gradient, whose tip motion is not along T (the robot's Jacobian is anisotropic), so what
    // still does not fit is scaled as a whole, which keeps its direction.
    const double sigma_max = Eigen::JacobiSVD<ObjectiveJacobian>(J).singularValues()[0];
    const double ceiling = std::max(step.damping, std::pow(kWeakDirections * sigma_max, 2));
    double low = std::max(step.damping, 1e-12);
    double high = low;
    while (high < ceiling && overshoot(damped_step(J, T, high), limits, step) > 1.0) {
      low = high;
      high = std::min(10.0 * high, ceiling);
    }
    if (overshoot(damped_step(J, T, high), limits, step) <= 1.0) {
      for (int k = 0; k < 40; ++k) {
        const double mid = std::sqrt(low * high);
        (overshoot(damped_step(J, T, mid), limits, step) > 1.0 ? low : high) = mid;
      }
    }
    damping = high;
    dq = damped_step(J, T, damping);
  }
  dq = bounded_step(J, dq, damping, stress);
  dq /= std::max(1.0, overshoot(dq, limits, step));
  dq = accelerated_step(dq, limits, step);
  if (!dq.allFinite()) {
    return std::nullopt;
  }
  // Position limits: a joint at its limit stops there, the others keep their step.
  return robot::JointVector(limits.clamp(q + dq) - q);
}

}  // namespace needlesteer::fem
