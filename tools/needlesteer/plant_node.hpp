#pragma once
// `needlesteer plant`: the plant (plant/plant.hpp, ARCHITECTURE.md section 5b) as a process over
// DDS, in place of the robot cell. At run.rate_Hz on absolute deadlines it follows the newest
// rt/needlesteer/joint_command like a robot driver, reaching each a period after it was sent
// (before the first it stands at its start pose), and publishes what the cell's sensors would:
// joint_state (with the sequence number of the command it follows), tip_measurement and
// marker_measurement, with the noise, latency and dropouts of the scenario's [plant]. Their stamps
// are the wall-clock times the readings describe. Its true errors are scored against its own path
// at the progress c the controller follows (rt/needlesteer/tip_error's: the setpoint's, rate-
// limited and paused while the controller holds; 0 before one), over the cycles it steps.
#include <csignal>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "config/scenario.hpp"
#include "ipc/endpoint.hpp"
#include "offline/scene.hpp"
#include "plant/plant.hpp"
#include "runtime/cycle_clock.hpp"
#include "runtime/error_statistics.hpp"

namespace needlesteer::tools {

class PlantNode {
 public:
  /// Builds the plant from its scenario (throws config::ConfigError for what cannot be built) and
  /// its DDS endpoints (ipc::DdsError).
  PlantNode(const config::Scenario& scenario, const ipc::DdsSettings& settings);

  /// Cycles until `stop` is set (a signal handler's flag).
  void run(const volatile std::sig_atomic_t& stop);

  /// plant_target_error_mean_mm, _max_mm, plant_final_target_error_mm, plant_obstacle_hits,
  /// steps, faults (simulation steps that failed), and the schedule's and inputs' counts.
  [[nodiscard]] nlohmann::json summary() const;
  /// One line of the true errors, for the log and the terminal.
  [[nodiscard]] std::string describe() const;

 private:
  void cycle(double t_s, double wall_s);
  void take_inputs();
  void publish(const plant::PlantReadings& readings, double t_s, double wall_s);
  void refuse(const std::string& what);

  plant::Plant plant_;
  offline::Scene scene_;
  robot::JointLimits limits_;
  ipc::Participant participant_;
  ipc::Reader<ipc::JointCommand> commands_;
  ipc::Reader<ipc::TipError> tip_errors_;
  ipc::Writer<ipc::JointState> joint_state_;
  ipc::Writer<ipc::TipMeasurement> tip_;
  ipc::Writer<ipc::MarkerMeasurement> markers_;
  double period_s_;
  robot::JointVector q_command_rad_;    ///< the newest command (the start pose before the first)
  std::uint32_t command_sequence_ = 0;  ///< its sequence number (0: none yet)
  /// When the robot is at the newest command: a period after its stamp (wall clock, s).
  double command_reached_wall_s_ = 0.0;
  bool controller_steps_ = false;    ///< the newest command's state is APPROACH or INSERTING
  double c_ = 0.0;                   ///< the progress the controller follows
  runtime::ErrorStatistics errors_;  ///< the true errors while the controller steps
  runtime::CycleCounts counts_;
  std::uint32_t tip_sequence_ = 0;
  std::uint32_t marker_sequence_ = 0;
  double last_tip_t_s_ = -1.0;  ///< the plant's time of the newest tip reading published
  double last_markers_t_s_ = -1.0;
  unsigned hits_ = 0;  ///< bit i: obstacle i was entered
  int faults_ = 0;
  std::string first_fault_;
  int refused_ = 0;  ///< commands and tip errors refused (not finite, out of range)
};

}  // namespace needlesteer::tools
