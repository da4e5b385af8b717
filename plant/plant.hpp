#pragma once
// The plant (ARCHITECTURE.md section 5b): a robot cell simulated from its own scenario, whose
// parameters may differ from the controller's model. A robot driver follows the joint commands
// (with the scenario's first-order lag), the deformable simulation steps to where the robot is
// (an insertion session driven by given joints), and simulated sensors report what a real cell
// measures: the joint encoders, a tip tracker (position and axis direction) and tracked gel
// markers, each with its rate, latency, Gaussian noise and dropouts ([plant] in the scenario),
// seeded. The plant's own errors against its own path are the true errors (what a patient gets).
// `needlesteer run --plant` runs it lock-step with the controller; `needlesteer plant` over DDS.
#include <array>
#include <optional>

#include "config/scenario.hpp"
#include "fem/inverse/registration.hpp"
#include "plant/sensor_noise.hpp"
#include "runtime/insertion_session.hpp"

namespace needlesteer::plant {

/// What the sensors report at one time (a reading is absent when not due, or lost).
struct PlantReadings {
  double t_s = 0.0;
  robot::JointVector q_rad = robot::JointVector::Zero();  ///< the encoders, now
  std::optional<fem::TipMeasurement> tip;
  std::optional<fem::MarkerMeasurement> markers;
};

class Plant {
 public:
  /// start: the robot's joints at the start (null: the scenario's own start pose), e.g. where the
  /// controller's model starts.
  explicit Plant(const config::Scenario& scenario, const config::StartPose* start = nullptr);

  /// The driver follows q_command_rad until t_s, the simulation steps to the robot's joints then;
  /// c only scores the plant's true errors against its own path. The simulation's result (a failed
  /// step leaves the state as it was, with the fault).
  const runtime::CycleResult& follow(double t_s, const robot::JointVector& q_command_rad, double c);
  /// What the sensors report at t_s: the joints now, and the tracker's and markers' readings due at
  /// t_s, of the state their latency earlier.
  PlantReadings sense(double t_s);

  [[nodiscard]] const runtime::InsertionSession& session() const { return session_; }
  [[nodiscard]] const robot::JointVector& q_rad() const { return q_rad_; }
  [[nodiscard]] const runtime::CycleResult& last() const { return last_; }
  /// The true tip (position and axis) now.
  [[nodiscard]] fem::TipMeasurement true_tip(double t_s) const;

 private:
  // The true state at one time, for the readings of a later one (latency).
  struct Truth {
    double t_s = 0.0;
    fem::TipMeasurement tip;
    fem::MarkerMeasurement markers;
  };
  static constexpr int kHistory = 128;  ///< 3.2 s at 40 Hz: the longest latency allowed is 1 s

  void record(double t_s);
  [[nodiscard]] const Truth& truth_at(double t_s) const;
  [[nodiscard]] bool due(const config::SensorConfig& sensor, double& next_due_s, double t_s) const;

  const config::PlantConfig config_;
  runtime::InsertionSession session_;
  std::array<fem::MaterialPoint, fem::kMaxMarkers> marker_points_{};
  int marker_count_ = 0;
  robot::JointVector q_rad_;
  double t_s_ = 0.0;
  runtime::CycleResult last_;
  std::array<Truth, kHistory> history_{};
  int newest_ = -1;
  int count_ = 0;
  SensorNoise joint_noise_;
  SensorNoise tip_noise_;
  SensorNoise marker_noise_;
  double tip_due_s_ = 0.0;
  double markers_due_s_ = 0.0;
};

}  // namespace needlesteer::plant
