#pragma once
// The result files of `needlesteer run`: DIR/trace.csv, one row per step, and the run's summary
// statistics for DIR/summary.json.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "fem/sim/insertion_step.hpp"
#include "runtime/compliance_source.hpp"

namespace needlesteer::offline {

/// The name of a contact phase in files ("approach", "contact", "punctured").
const char* phase_name(fem::ContactPhase phase);

/// How well the tip follows the path after a step (on the committed state).
struct Tracking {
  double c = 0.0;  ///< the setpoint
  Eigen::Vector3d p_WTarget = Eigen::Vector3d::Zero();
  double target_error_m = 0.0;  ///< |t(c) - tip|
  double path_error_m = 0.0;    ///< tip to the deformed path
  double theta1_rad = 0.0;
  double theta2_rad = 0.0;
  double w2 = 0.0;
  double wp = 0.0;                    ///< weight of the objective's pursuit rows
  double obstacle_clearance_m = 0.0;  ///< smallest gap between the shaft and an obstacle
  unsigned obstacles_hit_mask = 0;    ///< bit i: the shaft penetrates obstacle i now
  double path_max_displacement_m = 0.0;
  int constraint_solves = 1;
  /// The robot's wrist from its singularity: the angle between joints 4 and 6 (joint_scale.hpp).
  double wrist_singularity_rad = 0.0;
};

/// The plant's true state after a step (needlesteer run --plant).
struct PlantTracking {
  Eigen::Vector3d p_WTip = Eigen::Vector3d::Zero();
  double target_error_m = 0.0;  ///< against the plant's own path, carried by its gel
};

struct StepRecord {
  int step = 0;
  double t_s = 0.0;
  robot::JointVector q_rad = robot::JointVector::Zero();
  fem::StepReport report;
  Tracking tracking;
  runtime::LinearizationStatus linearization;  ///< async: the gel linearisation the step used
  bool counted = false;                        ///< its errors count (runtime/error_statistics.hpp)
  bool held = false;                ///< the step held: a stale measurement, or the worker behind
  bool waiting_for_worker = false;  ///< held for the compliance worker (the progress waited)
  std::optional<PlantTracking> plant;
};

class TraceWriter {
 public:
  /// Creates the file and writes the header; throws std::runtime_error when it cannot.
  explicit TraceWriter(const std::filesystem::path& file);
  void write(const StepRecord& record);

 private:
  std::ofstream out_;
};

/// DIR/constraints.csv: one row per constraint and step, by persistent id: its kind and the world
/// force (N) and moment (N m, chi only) of its multipliers. chi's force includes the ghost
/// clamp's share (docs/simulation.md), so it is not the robot's reaction.
class ConstraintTraceWriter {
 public:
  explicit ConstraintTraceWriter(const std::filesystem::path& file);
  void write(int step, const fem::InsertionData& data);

 private:
  std::ofstream out_;
};

/// Statistics over a run's steps.
class RunStatistics {
 public:
  void add(const StepRecord& record);
  /// The summary keys of issues 4 and 5, in the units their names say (the target error's mean
  /// and largest are the session's: runtime::ErrorStatistics).
  [[nodiscard]] nlohmann::json to_json() const;

 private:
  StepRecord last_;
  std::vector<fem::PhaseTimes> times_;
  std::vector<double> path_errors_m_;      ///< of the counted steps
  std::vector<double> worker_refresh_ms_;  ///< async: each linearisation's compute time, once
  std::vector<double> age_steps_;          ///< async: the age of the one each step used
  std::uint64_t last_version_ = 0;
  double puncture_tip_depth_m_ = 0.0;
  double max_contact_force_N_ = 0.0;
  double gel_max_displacement_m_ = 0.0;
  double needle_max_deflection_m_ = 0.0;
  double needle_max_stress_Pa_ = 0.0;
  double path_max_displacement_m_ = 0.0;
  double nlcp_violation_max_m_ = 0.0;
  double obstacle_min_clearance_m_ = 1e9;
  double wrist_singularity_min_rad_ = 1e9;
  std::optional<int> puncture_step_;
  int steps_ = 0;
  int held_steps_ = 0;         ///< held: a stale measurement, or the worker behind
  int worker_held_steps_ = 0;  ///< held for the compliance worker
  int anchors_max_ = 0;
  int nlcp_iterations_max_ = 0;
  int nlcp_unconverged_ = 0;
  unsigned obstacles_hit_mask_ = 0;
};

}  // namespace needlesteer::offline
