#pragma once
// One insertion as the daemon runs it: the model built once from the scenario at start-up (where
// allocating is allowed), its state, and one inverse step (Algorithm 1) per control cycle toward
// the desired point t(c) of the setpoint c. The same model, path and step as `needlesteer run`,
// so the daemon's accuracy is the offline run's. In the async compliance mode (the daemon's
// default) the gel's linearisation comes from the compliance worker thread (ComplianceSource).
#include <Eigen/Core>

#include "config/scenario.hpp"
#include "daemon/compliance_source.hpp"
#include "fem/inverse/embedded_path.hpp"
#include "fem/inverse/inverse_step.hpp"
#include "fem/mesh/tet_mesh.hpp"
#include "fem/sim/insertion_model.hpp"

namespace needlesteer::daemon {

struct CycleResult {
  bool ok = true;
  const char* fault = "";  ///< the failed step's reason (valid until the next step)
  bool in_gel = false;     ///< punctured: the tip is in the gel
  bool reached_end = false;
  robot::JointVector q_rad = robot::JointVector::Zero();
  robot::JointVector qdot_rad_s = robot::JointVector::Zero();
  fem::Objective objective;  ///< on the committed state
  Eigen::Vector3d p_WTip = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_WTarget = Eigen::Vector3d::Zero();
  double inserted_length_m = 0.0;
  int constraint_rows = 0;
  daemon::LinearizationStatus linearization;  ///< async: the linearisation the step used, then
};

class InsertionSession {
 public:
  /// Builds the gel mesh and the models (the scenario's mesh file is read here).
  explicit InsertionSession(const config::Scenario& scenario);

  /// The inverse step toward t(c), c in [0, 1]. The end is reached once c = 1 and the tip is
  /// within the controller's tolerance of t(1), or after settle_s at c = 1.
  CycleResult step(double c);
  /// The command as it is (a held robot: zero joint speed), with the current errors.
  [[nodiscard]] CycleResult hold(double c) const;
  /// Back to the start pose, the gel at rest, no anchors; the compliance worker restarts from it
  /// (allocates, and waits for the first linearisation: outside a running insertion).
  void reset();

  [[nodiscard]] const robot::JointVector& q_rad() const { return q_rad_; }
  /// The robot's joints as a driver measured them: the next step starts from them (without a
  /// driver the robot is virtual, and the command is where it is).
  void set_robot_joints(const robot::JointVector& q_rad) { q_rad_ = q_rad; }
  [[nodiscard]] const fem::InsertionModel& model() const { return model_; }
  [[nodiscard]] double path_length_m() const { return path_.length_m(); }
  /// The trajectory sample it was built for (0: the scenario's own path).
  [[nodiscard]] std::uint32_t trajectory_sequence_number() const { return trajectory_sequence_; }
  void set_trajectory_sequence_number(std::uint32_t n) { trajectory_sequence_ = n; }

  static constexpr double kSettle_s = 0.5;

 private:
  [[nodiscard]] CycleResult failed(double c, const char* reason);
  [[nodiscard]] CycleResult measure(double c, const robot::JointVector& qdot_rad_s) const;

  const config::Scenario scenario_;  ///< its own copy: a loaded trajectory's scenario is its alone
  fem::TetMesh mesh_;
  fem::InsertionModel model_;
  fem::InsertionData data_;
  daemon::ComplianceSource compliance_;
  fem::EmbeddedPath path_;
  fem::InverseOptions options_;
  robot::JointVector q_rad_;
  int cycles_at_end_ = 0;
  std::string fault_;  ///< the last fault's reason (its storage, kept)
  std::uint32_t trajectory_sequence_ = 0;
};

}  // namespace needlesteer::daemon
