#include "fem/inverse/inverse_step.hpp"

#include <array>
#include <chrono>
#include <cstdio>

#include "fem/inverse/finite_difference.hpp"
#include "fem/inverse/joint_scale.hpp"

namespace needlesteer::fem {

PathGoal path_goal(const EmbeddedPath& path, double c, const InverseOptions& options) {
  PathGoal goal{c, c, 0.0};
  if (options.weights.pursuit_m > 0.0) {
    goal.c_pursuit = c + options.weights.pursuit_m / path.length_m();
    goal.pursuit_weight = pursuit_weight(path.max_rest_curvature_per_m(c, goal.c_pursuit),
                                         options.needle_yield_curvature_per_m);
  }
  return goal;
}

namespace {

// The constraint solves of the Jacobian (eq. 14): the first that gave a non-finite multiplier, or
// stopped unconverged further than kUsableViolation_m from its laws, makes the step a fault (a
// Jacobian from it would steer blind). The async daemon's perturbed solves stop at their cap now
// and then at 1-2 nm: those columns are used.
class JacobianSolves {
 public:
  void check(const NlcpResult& result, const ConstraintVector& lambda, int joint) {
    if (ok() && (!usable(result) || !lambda.allFinite())) {
      failed_joint_ = joint;
      failed_ = result;
      finite_ = lambda.allFinite();
    }
  }
  [[nodiscard]] bool ok() const { return failed_joint_ < 0; }
  /// Why not ok, into fault.
  void describe(FaultText& fault) const {
    std::array<char, 32> solve{};
    if (failed_joint_ == 0) {
      std::snprintf(solve.data(), solve.size(), "at the robot's joints");
    } else {
      std::snprintf(solve.data(), solve.size(), "with joint %d moved", failed_joint_);
    }
    if (!finite_) {
      fault.format("the Jacobian's constraint solve %s gave a non-finite force", solve.data());
    } else {
      fault.format(
          "the Jacobian's constraint solve %s did not converge (%d iterations, violation "
          "%.3g m, allowed %.0e m)",
          solve.data(), failed_.iterations, failed_.violation_m, kUsableViolation_m);
    }
  }

 private:
  int failed_joint_ = -1;  ///< 0: the solve at q; i: joint i perturbed
  NlcpResult failed_;
  bool finite_ = true;
};

// The step's limits at q: the options' with each joint's lever on the needle (joint_scale.hpp).
JointStepLimits limits_at(const InsertionModel& model, const robot::JointVector& q,
                          const InverseOptions& options) {
  JointStepLimits limits = options.limits;
  const robot::LinkFrames X_RL = model.chain.forward_kinematics(q);
  const JointMetric metric = joint_metric(X_RL, X_RL.back() * model.X_EB, model.needle.length_m);
  limits.scale = metric.scale;
  limits.roll_row = metric.roll_row_m;
  return limits;
}

InverseReport& failed(InverseReport& report, const JacobianSolves& solves, bool J_finite) {
  report.step.ok = false;
  if (!solves.ok()) {
    solves.describe(report.step.fault);
  } else if (!J_finite) {
    report.step.fault = "the Jacobian of the objective is not finite";
  }
  return report;
}

// The objective's inputs from a needle's tip and base nodes and the gel points' positions.
template <class PointPosition>
Objective objective_from(const InsertionModel& model, const BeamNodeState& base,
                         const BeamNodeState& tip, const EmbeddedPath& path, const PathGoal& goal,
                         const PointPosition& position, double inserted_m,
                         const InverseOptions& options) {
  const PathPoint target = path.at(goal.c, position);
  ObjectiveInputs in;
  in.p_tip = tip.x;
  in.u_tip = tip.R * model.needle.elements.back().R0.col(0);
  in.p_base = base.x;
  in.u_base = base.R * model.needle.elements.front().R0.col(0);
  in.p_target = target.p_W;
  in.u_path = target.tangent_W;
  in.p_entry = position(path.points().front());
  in.inserted_depth_m = inserted_m;
  // Outside the gel w2 = 0 zeroes the pursuit rows anyway (evaluate_objective): skip their point.
  if (inserted_m > 0.0 && goal.pursuit_weight > 0.0) {
    in.p_pursuit = path.extended_at(goal.c_pursuit, position);
    in.pursuit_weight = goal.pursuit_weight;
  }
  return evaluate_objective(in, options.weights);
}

// Before the puncture the path is read at rest: the tip pressing on the surface carries the
// points beneath it away, by as much as it indents, so the carried target would tell the step that
// pushing harder does not bring the tip closer, and the tip would dwell on the surface while c
// advances (docs/controller.md).
bool path_at_rest(const InsertionData& data) { return data.phase != ContactPhase::punctured; }

// The objective on the state the corrective motion of lambda would leave.
Objective corrected_objective(const InsertionModel& model, const InsertionData& data,
                              const EmbeddedPath& path, const PathGoal& goal,
                              const ConstraintVector& lambda, const InverseOptions& options) {
  const auto position = [&](const MaterialPoint& p) -> Eigen::Vector3d {
    return path_at_rest(data) ? anchor_position(model.gel.mesh, model.gel_rest_W, p)
                              : corrected_point(model, data, lambda, p);
  };
  return objective_from(model, corrected_node(data, lambda, 0),
                        corrected_node(data, lambda, model.needle.node_count() - 1), path, goal,
                        position, data.inserted_length_m, options);
}

// The objective for a rigid needle at joints q and the path at rest.
Objective rigid_objective_at(const InsertionModel& model, const EmbeddedPath& path,
                             const PathGoal& goal, const robot::JointVector& q,
                             const InverseOptions& options) {
  const Eigen::Isometry3d X_WB = model.needle_base(q);
  const Eigen::Matrix3d R = X_WB.linear() * model.needle.X_WB_rest.linear().transpose();
  const BeamNodeState base{X_WB.translation(), R};
  const BeamNodeState tip{X_WB * Eigen::Vector3d(0.0, 0.0, model.needle.length_m), R};
  const auto position = [&](const MaterialPoint& p) {
    return anchor_position(model.gel.mesh, model.gel_rest_W, p);
  };
  // Rigid: the shaft is inside once the tip has passed the entry point along the needle.
  const Eigen::Vector3d p_entry = position(path.points().front());
  const double inserted_m = std::max(0.0, (tip.x - p_entry).dot(X_WB.linear().col(2)));
  return objective_from(model, base, tip, path, goal, position, inserted_m, options);
}

// Steps 3 and 4 (eq. 14): the Jacobian of T and of the needle's largest bending stress, from one
// constraint solve per perturbed joint on the step's H and W, then the joint step. None, with the
// fault in report, when a solve, J or the step is not usable.
std::optional<JointStep> corrective_step(const InsertionModel& model, InsertionData& data,
                                         const EmbeddedPath& path, const PathGoal& goal,
                                         const robot::JointVector& q,
                                         const ConstraintVector& lambda_q,
                                         const InverseOptions& options, JacobianSolves& solves,
                                         InverseReport& report) {
  // T and the needle's largest bending stress (the scratch needle is data.needle_next, which
  // only commit writes).
  ConstraintVector lambda = lambda_q;
  const auto rows_of = [&](const ConstraintVector& lambda_i) {
    Eigen::Matrix<double, 5, 1> rows;
    rows << corrected_objective(model, data, path, goal, lambda_i, options).T,
        corrected_bending_stress(model, data, lambda_i, data.needle_next).stress_Pa;
    return rows;
  };
  Eigen::Matrix<double, 5, 1> at_q;
  at_q << report.before.T,
      corrected_bending_stress(model, data, lambda_q, data.needle_next).stress_Pa;
  const auto rows_at = [&](const robot::JointVector& q_i) {
    lambda = lambda_q;
    Eigen::Index joint = 0;
    (q_i - q).cwiseAbs().maxCoeff(&joint);
    solves.check(solve_for_robot(model, data, q_i, lambda, Registration::held), lambda,
                 static_cast<int>(joint) + 1);
    ++report.constraint_solves;
    return rows_of(lambda);
  };
  const Eigen::Matrix<double, 5, 6> J =
      finite_difference_jacobian(rows_at, q, at_q, options.dq_rad, options.differences);
  report.J = J.topRows<4>();
  if (!solves.ok() || !J.allFinite()) {
    failed(report, solves, J.allFinite());
    return std::nullopt;
  }
  const StressBound stress{at_q[4], J.row(4), options.max_needle_stress_Pa};
  std::optional<JointStep> step = joint_step(report.J, report.before.T, q, model.chain.limits(),
                                             limits_at(model, q, options), stress);
  if (!step) {
    report.step.ok = false;
    report.step.fault = "the joint step of the inverse controller is not finite";
  }
  return step;
}

}  // namespace

Objective committed_objective(const InsertionModel& model, const InsertionData& data,
                              const EmbeddedPath& path, double c, const InverseOptions& options) {
  const auto position = [&](const MaterialPoint& p) {
    return anchor_position(model.gel.mesh, data.x_gel, p);
  };
  return objective_from(model, data.needle.nodes.front(), data.needle.nodes.back(), path,
                        path_goal(path, c, options), position, data.inserted_length_m, options);
}

InverseReport inverse_step(const InsertionModel& model, InsertionData& data,
                           const EmbeddedPath& path, double c, const robot::JointVector& q,
                           const InverseOptions& options) {
  InverseReport report;
  report.q_command = q;
  if (!linearize(model, data, q, report.step)) {
    return report;
  }
  // SC: the constraint solves of steps 2 to 5 and what they feed (objectives, the joint step).
  const auto solves_start = std::chrono::steady_clock::now();
  const PathGoal goal = path_goal(path, c, options);
  // Steps 2 and 3: T at q and at q +- dq e_i, each from one constraint solve on the same H, W.
  JacobianSolves solves;
  const ConstraintVector lambda_q = [&] {  // constraint-space vectors are inline: no allocation
    ConstraintVector lambda = data.lambda;
    solves.check(solve_for_robot(model, data, q, lambda, Registration::solved), lambda, 0);
    return lambda;
  }();
  report.before = corrected_objective(model, data, path, goal, lambda_q, options);
  report.constraint_solves = 1;
  robot::JointVector dq = robot::JointVector::Zero();
  if (report.before.e.norm() > options.tolerance_m) {
    const std::optional<JointStep> step =
        corrective_step(model, data, path, goal, q, lambda_q, options, solves, report);
    if (!step) {
      return report;
    }
    dq = step->dq_rad;
    report.pace = step->pace;
  } else if (!solves.ok()) {
    return failed(report, solves, true);
  }
  // Steps 4 and 5: move the robot, solve once more, commit.
  report.q_command = q + dq;
  data.lambda = lambda_q;
  report.step.nlcp =
      solve_for_robot(model, data, report.q_command, data.lambda, Registration::held);
  ++report.constraint_solves;
  report.after = corrected_objective(model, data, path, goal, data.lambda, options);
  report.step.times.sc_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - solves_start)
          .count();
  commit(model, data, report.step);  // adds its own time to sc_ms
  return report;
}

Objective rigid_objective(const InsertionModel& model, const EmbeddedPath& path, double c,
                          const robot::JointVector& q, const InverseOptions& options) {
  return rigid_objective_at(model, path, path_goal(path, c, options), q, options);
}

std::optional<robot::JointVector> rigid_inverse_step(const InsertionModel& model,
                                                     const EmbeddedPath& path, double c,
                                                     const robot::JointVector& q,
                                                     const InverseOptions& options) {
  const PathGoal goal = path_goal(path, c, options);
  const Objective at_q = rigid_objective_at(model, path, goal, q, options);
  if (at_q.e.norm() <= options.tolerance_m) {
    return q;
  }
  const auto T_of = [&](const robot::JointVector& q_i) {
    return rigid_objective_at(model, path, goal, q_i, options).T;
  };
  const ObjectiveJacobian J =
      finite_difference_jacobian(T_of, q, at_q.T, options.dq_rad, options.differences);
  const std::optional<JointStep> step =
      joint_step(J, at_q.T, q, model.chain.limits(), limits_at(model, q, options));
  if (!step) {
    return std::nullopt;
  }
  return robot::JointVector(q + step->dq_rad);
}

}  // namespace needlesteer::fem
