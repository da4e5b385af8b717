#pragma once
// The result files of `needlesteer run`: DIR/trace.csv, one row per step, and the run's summary
// statistics for DIR/summary.json.
#include <filesystem>
#include <fstream>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "fem/sim/insertion_step.hpp"

namespace needlesteer::cli {

/// The name of a contact phase in files ("approach", "contact", "punctured").
const char* phase_name(fem::ContactPhase phase);

class TraceWriter {
 public:
  /// Creates the file and writes the header; throws std::runtime_error when it cannot.
  explicit TraceWriter(const std::filesystem::path& file);
  void write(int step, double t_s, const robot::JointVector& q_rad, const fem::StepReport& report);

 private:
  std::ofstream out_;
};

/// Statistics over a run's steps.
class RunStatistics {
 public:
  void add(int step, const fem::StepReport& report);
  /// The summary keys of issue 4 (and the phase-time medians), in the units their names say.
  [[nodiscard]] nlohmann::json to_json() const;

 private:
  int steps_ = 0;
  std::optional<int> puncture_step_;
  double puncture_tip_depth_m_ = 0.0;
  double max_contact_force_N_ = 0.0;
  int anchors_max_ = 0;
  double gel_max_displacement_m_ = 0.0;
  double needle_max_deflection_m_ = 0.0;
  int nlcp_iterations_max_ = 0;
  double nlcp_violation_max_m_ = 0.0;
  int nlcp_unconverged_ = 0;
  fem::StepReport last_;
  std::vector<fem::PhaseTimes> times_;
};

}  // namespace needlesteer::cli
