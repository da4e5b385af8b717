#include "config/closed_loop_reader.hpp"

#include <string>

#include "config/scenario_geometry.hpp"

namespace needlesteer::config {

FeedbackConfig read_feedback(TableReader table, const GelConfig& gel) {
  FeedbackConfig feedback;
  feedback.mode =
      table.choice<FeedbackMode>("mode", {{"none", FeedbackMode::none},
                                          {"tip", FeedbackMode::tip},
                                          {"tip_and_markers", FeedbackMode::tip_and_markers}});
  feedback.tip_noise_rms_m = table.number("tip_noise_rms_m", Range::left_open(0.0, 0.05));
  feedback.marker_noise_rms_m = table.number("marker_noise_rms_m", Range::left_open(0.0, 0.05));
  feedback.model_drift_m_per_sqrt_s =
      table.number("model_drift_m_per_sqrt_s", Range::left_open(0.0, 1.0));
  feedback.max_age_s = table.number("max_age_s", Range::left_open(0.0, 60.0));
  feedback.outlier_jump_m = table.number("outlier_jump_m", Range::left_open(0.0, 1.0));
  feedback.stiffness_adaptation_rate =
      table.number("stiffness_adaptation_rate", Range::closed(0.0, 0.2));
  if (feedback.mode == FeedbackMode::tip_and_markers && gel.markers_G_m.empty()) {
    table.fail("mode", "\"tip_and_markers\" needs gel.markers_m (the tracked markers)");
  }
  table.finish();
  return feedback;
}

namespace {

SensorConfig read_sensor(TableReader& table) {
  SensorConfig sensor;
  sensor.rate_Hz = table.number("rate_Hz", Range::closed(0.0, 1000.0));
  sensor.latency_s = table.number("latency_s", Range::closed(0.0, 1.0));
  sensor.noise_rms_m = table.number("noise_rms_m", Range::closed(0.0, 0.05));
  sensor.dropout_probability = table.number("dropout_probability", Range::left_closed(0.0, 1.0));
  return sensor;
}

}  // namespace

std::vector<Eigen::Vector3d> read_markers(TableReader& gel_table, const GelConfig& gel) {
  std::vector<Eigen::Vector3d> points = gel_table.points("markers_m", 0);
  if (points.size() > static_cast<std::size_t>(kMaxMarkers)) {
    gel_table.fail("markers_m", "at most " + std::to_string(kMaxMarkers) + " markers (" +
                                    std::to_string(points.size()) + " given)");
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (gel.is_box() && !box_contains(gel.size_m, points[i])) {
      gel_table.fail_element("markers_m", i,
                             "outside the gel: allowed [0, gel.size_m] on every axis");
    }
  }
  return points;
}

PlantConfig read_plant(TableReader table, const GelConfig& gel) {
  PlantConfig plant;
  plant.seed = static_cast<std::uint64_t>(table.integer("seed", Range::closed(0, 2147483647)));
  plant.joint_lag_s = table.number("joint_lag_s", Range::closed(0.0, 10.0));
  plant.joint_noise_rad = table.number("joint_noise_rad", Range::closed(0.0, 0.1));
  TableReader tracker = table.table("tip_tracker");
  plant.tip_tracker = read_sensor(tracker);
  plant.tip_axis_noise_rad = tracker.number("axis_noise_rad", Range::closed(0.0, 0.5));
  tracker.finish();
  TableReader markers = table.table("markers");
  plant.markers = read_sensor(markers);
  if (plant.markers.enabled() && gel.markers_G_m.empty()) {
    markers.fail("rate_Hz", "markers need gel.markers_m (or rate_Hz = 0: no markers)");
  }
  markers.finish();
  table.finish();
  return plant;
}

}  // namespace needlesteer::config
