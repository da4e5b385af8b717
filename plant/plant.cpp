#include "plant/plant.hpp"

#include <cmath>

#include "fem/inverse/embedded_path.hpp"

namespace needlesteer::plant {

namespace {

// Each sensor's own engine, from the plant's seed.
constexpr std::uint64_t kJointStream = 1;
constexpr std::uint64_t kTipStream = 2;
constexpr std::uint64_t kMarkerStream = 3;

std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t stream) {
  return seed * 0x9E3779B97F4A7C15ULL + stream;
}

// The plant is driven by given joints and measures itself: it closes no loop of its own.
config::Scenario open_loop(config::Scenario scenario) {
  scenario.feedback.mode = config::FeedbackMode::none;
  return scenario;
}

}  // namespace

Plant::Plant(const config::Scenario& scenario, const config::StartPose* start)
    : config_(scenario.plant),
      session_(open_loop(scenario), runtime::Controller::replay, start),
      q_rad_(session_.q_rad()),
      joint_noise_(stream_seed(config_.seed, kJointStream)),
      tip_noise_(stream_seed(config_.seed, kTipStream)),
      marker_noise_(stream_seed(config_.seed, kMarkerStream)) {
  const fem::InsertionModel& model = session_.model();
  for (const Eigen::Vector3d& p_G : scenario.gel.markers_G_m) {
    marker_points_[static_cast<std::size_t>(marker_count_++)] =
        fem::embed_point(model.gel.mesh, model.gel_rest_W, scenario.gel.X_WG * p_G);
  }
  last_.q_rad = q_rad_;
  record(0.0);
}

fem::TipMeasurement Plant::true_tip(double t_s) const {
  const fem::InsertionModel& model = session_.model();
  const fem::BeamNodeState& tip = session_.data().needle.nodes.back();
  return {t_s, tip.x, tip.R * model.needle.elements.back().R0.col(0)};
}

void Plant::record(double t_s) {
  newest_ = (newest_ + 1) % kHistory;
  Truth& truth = history_[static_cast<std::size_t>(newest_)];
  count_ = std::min(count_ + 1, kHistory);
  truth.t_s = t_s;
  truth.tip = true_tip(t_s);
  truth.markers.t_s = t_s;
  truth.markers.count = marker_count_;
  for (int i = 0; i < marker_count_; ++i) {
    const auto at = static_cast<std::size_t>(i);
    truth.markers.p_W[at] =
        fem::anchor_position(session_.model().gel.mesh, session_.data().x_gel, marker_points_[at]);
  }
}

// The newest recorded state at or before t_s (the oldest kept when t_s is before all of them).
const Plant::Truth& Plant::truth_at(double t_s) const {
  for (int back = 0; back < count_; ++back) {
    const Truth& truth = history_[static_cast<std::size_t>((newest_ - back + kHistory) % kHistory)];
    if (truth.t_s <= t_s + 1e-9) {
      return truth;
    }
  }
  return history_[static_cast<std::size_t>((newest_ - count_ + 1 + kHistory) % kHistory)];
}

const runtime::CycleResult& Plant::follow(double t_s, const robot::JointVector& q_command_rad,
                                          double c) {
  const double dt_s = t_s - t_s_;
  const double follows =
      config_.joint_lag_s > 0.0 ? 1.0 - std::exp(-dt_s / config_.joint_lag_s) : 1.0;
  q_rad_ += follows * (q_command_rad - q_rad_);
  t_s_ = t_s;
  session_.set_time(t_s);
  last_ = session_.cycle(c, q_rad_);
  record(t_s);
  return last_;
}

bool Plant::due(const config::SensorConfig& sensor, double& next_due_s, double t_s) const {
  if (!sensor.enabled() || t_s + 1e-9 < next_due_s) {
    return false;
  }
  next_due_s += 1.0 / sensor.rate_Hz;
  if (next_due_s <= t_s) {  // a late caller: the next reading from now, never a burst
    next_due_s = t_s + 1.0 / sensor.rate_Hz;
  }
  return true;
}

PlantReadings Plant::sense(double t_s) {
  PlantReadings readings;
  readings.t_s = t_s;
  readings.q_rad = q_rad_;
  for (int j = 0; j < robot::kJointCount; ++j) {
    readings.q_rad[j] += joint_noise_.gaussian(config_.joint_noise_rad);
  }
  if (due(config_.tip_tracker, tip_due_s_, t_s) &&
      !tip_noise_.drops(config_.tip_tracker.dropout_probability)) {
    // Sampled latency_s ago: the state then (the newest at or before), stamped then.
    fem::TipMeasurement tip = truth_at(t_s - config_.tip_tracker.latency_s).tip;
    tip.t_s = t_s - config_.tip_tracker.latency_s;
    tip.p_WTip += tip_noise_.position_error(config_.tip_tracker.noise_rms_m);
    tip.u_WTip = tip_noise_.turned(tip.u_WTip, config_.tip_axis_noise_rad);
    readings.tip = tip;
  }
  if (marker_count_ > 0 && due(config_.markers, markers_due_s_, t_s) &&
      !marker_noise_.drops(config_.markers.dropout_probability)) {
    fem::MarkerMeasurement markers = truth_at(t_s - config_.markers.latency_s).markers;
    markers.t_s = t_s - config_.markers.latency_s;
    for (int i = 0; i < markers.count; ++i) {
      markers.p_W[static_cast<std::size_t>(i)] +=
          marker_noise_.position_error(config_.markers.noise_rms_m);
    }
    readings.markers = markers;
  }
  return readings;
}

}  // namespace needlesteer::plant
