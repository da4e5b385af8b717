#pragma once
// The inverse finite-element step (paper section IV, Algorithm 1), one per control period:
//  1. linearise the coupled model with the robot at q (FM, CD, CC: x_free, H, W);
//  2. solve the constraints for q and evaluate the objective T on the corrected state; in closed
//     loop (data.registration) the registration rows are solved here too, so T is read on the
//     model pulled onto the measurements (fem/constraint/registration_rows.hpp);
//  3. for each joint, solve the constraints again with the robot moved by dq (only chi's
//     violation changes; H and W are reused; registration's forces held) and evaluate T: the
//     Jacobian J of eq. (14);
//  4. dq = the damped pseudo-inverse step on J dq = -T, within the joint position and speed limits;
//  5. solve the constraints for q + dq and commit the corrective motion.
// The committed state is touched only in step 5: every other solve is evaluated through the
// corrective motion it would apply (corrected_node, corrected_point).
//
// The rigid ("naive") baseline runs the same loop on pure kinematics: a rigid needle on the robot
// and a rigid gel (the path at rest).
#include <limits>
#include <optional>

#include "fem/inverse/embedded_path.hpp"
#include "fem/inverse/finite_difference.hpp"
#include "fem/inverse/joint_step.hpp"
#include "fem/inverse/objective.hpp"
#include "fem/sim/insertion_step.hpp"

namespace needlesteer::fem {

/// The controller's parameters (config::inverse_options makes them from a scenario).
struct InverseOptions {
  double dq_rad = 0.01;
  FiniteDifferences differences = FiniteDifferences::central;
  double tolerance_m = 0.0;  ///< tip errors below it are not corrected
  ObjectiveWeights weights;
  JointStepLimits limits;
  double max_needle_stress_Pa = std::numeric_limits<double>::infinity();
  /// sigma_y / (E r_outer): the curvature at which the needle starts to yield (pursuit_weight).
  double needle_yield_curvature_per_m = std::numeric_limits<double>::infinity();
};

/// What the objective reads of the path at progress c that no motion of the robot changes: c, the
/// pursuit point's progress c + L_p / length, and the path's weight of the pursuit rows from its
/// rest curvature between them (pursuit_weight(); the objective's w_p is it times w2, so 0
/// outside the gel). Once per step.
struct PathGoal {
  double c = 0.0;
  double c_pursuit = 0.0;
  double pursuit_weight = 0.0;
};

PathGoal path_goal(const EmbeddedPath& path, double c, const InverseOptions& options);

struct InverseReport {
  StepReport step;   ///< the committed step (ok = false with the fault on failure)
  Objective before;  ///< at the start of the step, robot at q
  Objective after;   ///< on the committed state, robot at q_command
  robot::JointVector q_command = robot::JointVector::Zero();
  ObjectiveJacobian J = ObjectiveJacobian::Zero();
  int constraint_solves = 0;
  double pace = 1.0;  ///< the joint step's (JointStep::pace): 1 when it fitted its bounds
};

/// One inverse step towards t(c) from joints q. A constraint solve of the Jacobian that does not
/// converge or gives a non-finite force, a non-finite Jacobian and a non-finite joint step are
/// faults (report.step.ok = false, q_command = q): never a silent zero step. Real-time safe.
InverseReport inverse_step(const InsertionModel& model, InsertionData& data,
                           const EmbeddedPath& path, double c, const robot::JointVector& q,
                           const InverseOptions& options);

/// The objective on the committed state (no correction pending), e.g. after a forward step.
Objective committed_objective(const InsertionModel& model, const InsertionData& data,
                              const EmbeddedPath& path, double c, const InverseOptions& options);

/// The rigid baseline: the objective for a rigid needle at joints q and the path at rest.
Objective rigid_objective(const InsertionModel& model, const EmbeddedPath& path, double c,
                          const robot::JointVector& q, const InverseOptions& options);

/// One step of the rigid baseline: the joints it commands next (none when its step is not finite).
std::optional<robot::JointVector> rigid_inverse_step(const InsertionModel& model,
                                                     const EmbeddedPath& path, double c,
                                                     const robot::JointVector& q,
                                                     const InverseOptions& options);

}  // namespace needlesteer::fem
