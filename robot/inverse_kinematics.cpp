#include "robot/inverse_kinematics.hpp"

#include <cmath>
#include <random>
#include <sstream>

#include <Eigen/Cholesky>

#include "robot/rotation.hpp"

namespace needlesteer::robot {

namespace {

using TaskVector = Eigen::Matrix<double, 6, 1>;

// Task-space error [p_target - p; rotation vector from current to target], in R.
TaskVector task_error(const Eigen::Isometry3d& X_RT, const IkTarget& target) {
  TaskVector e;
  e.head<3>() = target.X_RT.translation() - X_RT.translation();
  if (target.axis_only) {
    e.tail<3>() = rotation_vector_between(X_RT.linear().col(2), target.X_RT.linear().col(2));
  } else {
    e.tail<3>() = rotation_vector(target.X_RT.linear() * X_RT.linear().transpose());
  }
  return e;
}

struct Evaluation {
  LinkFrames X_RL;
  Eigen::Isometry3d X_RT;
  TaskVector e;
  double cost = 0.0;  // Sugihara's E = e^T e / 2
};

Evaluation evaluate(const SerialChain& chain, const Eigen::Isometry3d& X_ET, const IkTarget& target,
                    const JointVector& q) {
  Evaluation ev;
  ev.X_RL = chain.forward_kinematics(q);
  ev.X_RT = ev.X_RL[kJointCount] * X_ET;
  ev.e = task_error(ev.X_RT, target);
  ev.cost = 0.5 * ev.e.squaredNorm();
  return ev;
}

bool within_tolerance(const TaskVector& e, const IkOptions& options) {
  return e.head<3>().norm() <= options.position_tolerance_m &&
         e.tail<3>().norm() <= options.rotation_tolerance_rad;
}

// Levenberg-Marquardt from q_start; iterates are clamped to the joint limits. Stops on
// convergence, on the iteration cap, or when no damped step decreases the error (stuck).
IkResult descend(const SerialChain& chain, const Eigen::Isometry3d& X_ET, const IkTarget& target,
                 const JointVector& q_start, const IkOptions& options) {
  constexpr double kMaxStepRad = 0.5;  // keeps the linearisation meaningful far from the target
  IkResult result;
  JointVector q = chain.limits().clamp(q_start);
  Evaluation ev = evaluate(chain, X_ET, target, q);
  double extra_damping = 0.0;
  for (int it = 0; it < options.max_iterations && !within_tolerance(ev.e, options); ++it) {
    ++result.iterations;
    Jacobian J = SerialChain::geometric_jacobian(ev.X_RL, ev.X_RT.translation());
    if (target.axis_only) {
      // Spin about the tool's own z axis does not change the error: drop it from the angular rows
      // so that the minimum-norm step leaves the roll free instead of holding it.
      const Eigen::Vector3d z_R = ev.X_RT.linear().col(2);
      J.bottomRows<3>() -= z_R * (z_R.transpose() * J.bottomRows<3>());
    }
    const double damping = ev.cost + options.damping_bias + extra_damping;
    const Eigen::Matrix<double, 6, 6> normal =
        J.transpose() * J + damping * Eigen::Matrix<double, 6, 6>::Identity();
    JointVector dq = normal.ldlt().solve(J.transpose() * ev.e);
    const double step_norm = dq.cwiseAbs().maxCoeff();
    if (step_norm > kMaxStepRad) {
      dq *= kMaxStepRad / step_norm;
    }
    const JointVector q_next = chain.limits().clamp(q + dq);
    Evaluation next = evaluate(chain, X_ET, target, q_next);
    if (next.cost < ev.cost) {
      q = q_next;
      ev = next;
      extra_damping *= 0.1;
    } else {
      extra_damping = std::max(10.0 * extra_damping, 1e-4);
      if (extra_damping > 1e4) {
        break;  // stuck against a limit or in a local minimum
      }
    }
  }
  result.q_rad = q;
  result.converged = within_tolerance(ev.e, options);
  result.position_error_m = ev.e.head<3>().norm();
  result.rotation_error_rad = ev.e.tail<3>().norm();
  return result;
}

JointVector random_configuration(const JointLimits& limits, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  JointVector q;
  for (int i = 0; i < kJointCount; ++i) {
    q[i] = limits.lower_rad[i] + unit(rng) * (limits.upper_rad[i] - limits.lower_rad[i]);
  }
  return q;
}

bool better(const IkResult& a, const IkResult& b) {
  return a.position_error_m + a.rotation_error_rad < b.position_error_m + b.rotation_error_rad;
}

}  // namespace

IkResult solve_ik(const SerialChain& chain, const Eigen::Isometry3d& X_ET, const IkTarget& target,
                  const JointVector& q_seed_rad, const IkOptions& options) {
  std::mt19937 rng(options.random_seed);
  IkResult best;
  int total_iterations = 0;
  for (int attempt = 0; attempt <= options.restarts; ++attempt) {
    const JointVector q_start =
        attempt == 0 ? q_seed_rad : random_configuration(chain.limits(), rng);
    IkResult result = descend(chain, X_ET, target, q_start, options);
    total_iterations += result.iterations;
    if (attempt == 0 || better(result, best)) {
      best = result;
      best.attempts = attempt + 1;
    }
    if (result.converged) {
      break;
    }
  }
  best.iterations = total_iterations;
  return best;
}

std::string describe(const IkResult& result) {
  std::ostringstream out;
  if (result.converged) {
    out << "reached in " << result.iterations << " iterations";
  } else {
    out << "not reachable within the joint limits: best remaining error "
        << result.position_error_m * 1e3 << " mm and " << result.rotation_error_rad << " rad after "
        << result.attempts << " attempts";
  }
  return out.str();
}

}  // namespace needlesteer::robot
