#pragma once
// One insertion, the one way every program runs it (needlesteer run, needlesteerd, the plant):
// built from a scenario (where allocating is allowed), it owns the gel mesh, the model, its data,
// the compliance source (ARCHITECTURE.md section 2), the embedded path and the controller's
// options, and takes one step per control cycle towards the desired point t(c) of the setpoint
// c, in three parts:
//   prepare  the gel linearisation for the step (async: the newest; too old is a fault);
//   step     the controller's joints (the inverse step of Algorithm 1, the rigid baseline, or given
//            joints) and the forward step they drive, committed in the model's state;
//   commit   the compliance source told of the new state, the step's errors counted
//            (error_statistics.hpp), the end of the insertion judged (settle_s).
// cycle() does the three; hold() reports the state without a step. Once built, every call is
// real-time safe (no allocation, no lock, no logging), reset aside: a reset is a new session.
#include <algorithm>
#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "config/scenario.hpp"
#include "config/start_pose.hpp"
#include "fem/inverse/embedded_path.hpp"
#include "fem/inverse/inverse_step.hpp"
#include "fem/mesh/spatial_queries.hpp"
#include "fem/mesh/tet_mesh.hpp"
#include "fem/sim/insertion_model.hpp"
#include "runtime/compliance_source.hpp"
#include "runtime/error_statistics.hpp"
#include "runtime/measurement_feedback.hpp"

namespace needlesteer::runtime {

/// How a step chooses the robot's joints.
enum class Controller {
  inverse,  ///< the inverse FE step (paper section IV)
  rigid,    ///< the rigid-model baseline (pure kinematics), driving the deformable model
  replay,   ///< joints given by the caller at each step
};

const char* controller_name(Controller controller);

/// One cycle's outcome: the committed step (or the state held) and what it did to the tracking.
struct CycleResult {
  fem::StepReport step;      ///< step.ok = false with step.fault when the cycle failed
  bool stepped = false;      ///< a step was committed (false: held, or failed)
  bool in_gel = false;       ///< punctured: the tip is in the gel
  bool counted = false;      ///< its error counts in the statistics
  bool reached_end = false;  ///< c = 1 and the tip at t(1), or settled there
  robot::JointVector q_rad = robot::JointVector::Zero();       ///< the command
  robot::JointVector qdot_rad_s = robot::JointVector::Zero();  ///< its change over the period
  fem::Objective objective;                                    ///< on the committed state
  Eigen::Vector3d p_WTip = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_WTarget = Eigen::Vector3d::Zero();
  double inserted_length_m = 0.0;
  int constraint_solves = 0;
  LinearizationStatus linearization;  ///< async: the one the step used
  /// Why the cycle held instead of stepping (a stale measurement, or the compliance worker
  /// behind); nullptr: it did not.
  const char* hold_reason = nullptr;
  bool waiting_for_worker = false;  ///< held for the compliance worker (hold_reason says so)
  /// The controller's pace (fem::JointStep::pace): below 1 when its joint step had to be cut to
  /// its bounds. 1 for the rigid baseline and replay.
  double pace = 1.0;
  [[nodiscard]] bool ok() const { return step.ok; }
};

class InsertionSession {
 public:
  /// Reads the scenario's mesh file, builds the models, takes the first linearisation. Throws
  /// config::ConfigError (and fem::MeshError) for what the scenario asks that cannot be built.
  /// start: where the robot starts, when not the scenario's own start pose (a plant driven by
  /// another's controller starts where that one does). seam: a test's (session_seam.hpp), null
  /// in production; it must outlive the session. worker_priority: SCHED_FIFO for the compliance
  /// worker and the BLAS pool (needlesteerd's daemon.worker_realtime_priority; 0: ordinary).
  explicit InsertionSession(const config::Scenario& scenario,
                            Controller controller = Controller::inverse,
                            const config::StartPose* start = nullptr, SessionSeam* seam = nullptr,
                            int worker_priority = 0);
  InsertionSession(const InsertionSession&) = delete;
  InsertionSession& operator=(const InsertionSession&) = delete;

  /// How long a run keeps stepping at c = 1 for the tip to settle (and the daemon waits for the
  /// tip to reach t(1) before it calls the end reached).
  static constexpr double kSettle_s = 0.5;

  // The parts of a cycle, in this order (each real-time safe).
  /// False, with the reason in the result, when the step cannot have a linearisation.
  bool prepare(CycleResult& result);
  /// The controller's step toward t(c); replay: to q_replay_rad. False when it failed (the
  /// state and the command are then as before).
  bool step(double c, const robot::JointVector& q_replay_rad, CycleResult& result);
  void commit(double c, CycleResult& result);

  /// prepare, step and commit; on a failure the command holds (result.step.ok = false). In closed
  /// loop (feedback.mode) with a stale measurement it holds instead (result.hold_reason), and so
  /// it does while the compliance worker is behind (compliance.hold_distance_m): the state stands
  /// still until a fresher linearisation arrives (a worker that stopped is a failure, held or
  /// not).
  CycleResult cycle(double c, const robot::JointVector& q_replay_rad = robot::JointVector::Zero());
  /// The command as it is (a held robot: zero joint speed), with the current errors; the next
  /// step accelerates from rest.
  [[nodiscard]] CycleResult hold(double c);

  /// The counted errors so far.
  [[nodiscard]] const ErrorStatistics& report() const { return errors_; }

  [[nodiscard]] const robot::JointVector& q_rad() const { return q_rad_; }
  /// The robot's joints as a driver measured them: the next step starts from them (without a
  /// driver the robot is virtual, and the command is where it is).
  void set_robot_joints(const robot::JointVector& q_rad) { q_rad_ = q_rad; }

  // The closed loop (feedback.mode, runtime/measurement_feedback.hpp).
  /// The clock measurements are stamped in (s): offline the run's time, in the daemon the system's.
  void set_time(double now_s) { now_s_ = now_s; }
  fem::MeasurementVerdict measure_tip(const fem::TipMeasurement& tip) {
    return feedback_.measure_tip(tip, now_s_);
  }
  fem::MeasurementVerdict measure_markers(const fem::MarkerMeasurement& markers) {
    return feedback_.measure_markers(markers, now_s_);
  }
  [[nodiscard]] FeedbackStatus feedback_status() const {
    FeedbackStatus status = feedback_.status(now_s_);
    status.gel_stiffness_factor = 1.0 / data_.gel_compliance_scale;
    return status;
  }
  /// Why cycle() would hold now (static text: no fresh tip measurement); nullptr when it would
  /// step. The daemon's HOLD for a stale measurement ends when this is null.
  [[nodiscard]] const char* feedback_hold_reason() const { return feedback_.stale_reason(now_s_); }
  /// Why cycle() would wait for the compliance worker now (static text); nullptr when it would
  /// step. Takes the newest linearisation.
  const char* worker_hold_reason() { return compliance_.hold_reason(data_); }
  /// Why the compliance worker is a failure now (it threw, or it stopped), or nullptr; cycle()
  /// asks itself, the daemon while it HOLDs for the worker (ComplianceSource::worker_working).
  const char* worker_failure() {
    return compliance_.worker_working(data_, compliance_clock_s()) ? nullptr : compliance_.fault();
  }
  /// The share of its nominal rate the insertion's progress may advance at: 1 but when the
  /// compliance worker is behind, or when the last committed step's joints could not move as far
  /// as the controller wanted (CycleResult::pace), so that the target waits for a tip that lags.
  /// The callers scale their progress by it.
  double progress_factor() { return std::min(compliance_.progress_factor(data_), pace_); }

  /// What the compliance worker could not get of its scheduling (ComplianceSource).
  [[nodiscard]] const std::vector<std::string>& worker_scheduling_refused() const {
    return compliance_.scheduling_refused();
  }
  [[nodiscard]] const config::Scenario& scenario() const { return scenario_; }
  /// Where the robot starts (and a reset returns to).
  [[nodiscard]] const config::StartPose& start() const { return start_; }
  [[nodiscard]] Controller controller() const { return controller_; }
  [[nodiscard]] const fem::TetMesh& mesh() const { return model_.gel.mesh; }
  [[nodiscard]] const fem::InsertionModel& model() const { return model_; }
  [[nodiscard]] const fem::InsertionData& data() const { return data_; }
  [[nodiscard]] const fem::EmbeddedPath& path() const { return path_; }
  [[nodiscard]] const fem::InverseOptions& options() const { return options_; }
  [[nodiscard]] double path_length_m() const { return path_.length_m(); }
  /// Whether a straight needle on the robot at joints q would be in the gel at rest (any point
  /// of its shaft, every half millimetre, inside a tetrahedron): a robot found there at start-up
  /// is an insertion that was interrupted, and no approach may drag the needle out sideways
  /// (docs/SAFETY.md rule 9). Real-time safe.
  [[nodiscard]] bool needle_in_gel(const robot::JointVector& q_rad) const;
  /// The trajectory sample it was built for (0: the scenario's own path).
  [[nodiscard]] std::uint32_t trajectory_sequence_number() const { return trajectory_sequence_; }
  void set_trajectory_sequence_number(std::uint32_t n) { trajectory_sequence_ = n; }

 private:
  /// hold(c) with the reason (static text).
  CycleResult held_for(double c, const char* reason, bool waiting_for_worker);
  void measure(double c, CycleResult& result) const;

  const config::Scenario scenario_;  ///< its own copy: a loaded trajectory's scenario is its alone
  const Controller controller_;
  const config::StartPose start_;
  fem::InsertionModel model_;
  fem::InsertionData data_;
  fem::TetLocator rest_gel_;   ///< the gel at rest, for needle_in_gel
  fem::StepReport last_step_;  ///< the last committed step's report: what a held cycle reports
  ComplianceSource compliance_;
  fem::EmbeddedPath path_;
  fem::InverseOptions options_;  ///< not const: a test's seam may change it
  SessionSeam* seam_;
  robot::JointVector q_rad_;
  ErrorStatistics errors_;
  MeasurementFeedback feedback_;
  double now_s_ = 0.0;
  int cycles_at_end_ = 0;
  double pace_ = 1.0;  ///< the last committed step's
  std::uint32_t trajectory_sequence_ = 0;
};

}  // namespace needlesteer::runtime
