#include "runtime/measurement_feedback.hpp"

#include <limits>

#include "fem/inverse/embedded_path.hpp"

namespace needlesteer::runtime {

namespace {

fem::TrackedPointSettings settings(const config::FeedbackConfig& feedback, double noise_rms_m) {
  return {.noise_rms_m = noise_rms_m,
          .drift_m_per_sqrt_s = feedback.model_drift_m_per_sqrt_s,
          .outlier_jump_m = feedback.outlier_jump_m,
          .max_age_s = feedback.max_age_s};
}

bool uses_markers(config::FeedbackMode mode) {
  return mode == config::FeedbackMode::tip_and_markers;
}

}  // namespace

MeasurementFeedback::MeasurementFeedback(const config::Scenario& scenario,
                                         const fem::InsertionModel& model)
    : mode_(scenario.feedback.mode),
      max_age_s_(scenario.feedback.max_age_s),
      tip_(settings(scenario.feedback, scenario.feedback.tip_noise_rms_m)) {
  markers_.fill(
      fem::TrackedPoint(settings(scenario.feedback, scenario.feedback.marker_noise_rms_m)));
  for (const Eigen::Vector3d& p_G : scenario.gel.markers_G_m) {
    const fem::MaterialPoint point =
        fem::embed_point(model.gel.mesh, model.gel_rest_W, scenario.gel.X_WG * p_G);
    marker_points_[static_cast<std::size_t>(marker_count_)] = {
        fem::marker_registration_id(marker_count_), point.tet, point.barycentric};
    ++marker_count_;
  }
}

fem::MeasurementVerdict MeasurementFeedback::count(fem::MeasurementVerdict verdict) {
  if (verdict != fem::MeasurementVerdict::accepted && verdict != fem::MeasurementVerdict::unused) {
    ++refused_;
    last_refusal_ = fem::verdict_text(verdict);
  }
  return verdict;
}

fem::MeasurementVerdict MeasurementFeedback::measure_tip(const fem::TipMeasurement& tip,
                                                         double now_s) {
  if (!enabled()) {
    return fem::MeasurementVerdict::unused;
  }
  return count(tip_.measure(tip.t_s, tip.p_WTip, now_s));
}

fem::MeasurementVerdict MeasurementFeedback::measure_markers(const fem::MarkerMeasurement& markers,
                                                             double now_s) {
  if (!uses_markers(mode_)) {
    return fem::MeasurementVerdict::unused;
  }
  if (markers.count != marker_count_) {
    return count(fem::MeasurementVerdict::wrong_count);
  }
  fem::MeasurementVerdict first_refusal = fem::MeasurementVerdict::accepted;
  for (int i = 0; i < marker_count_; ++i) {
    const auto at = static_cast<std::size_t>(i);
    const fem::MeasurementVerdict verdict =
        count(markers_[at].measure(markers.t_s, markers.p_W[at], now_s));
    if (first_refusal == fem::MeasurementVerdict::accepted) {
      first_refusal = verdict;
    }
  }
  return first_refusal;
}

const char* MeasurementFeedback::stale_reason(double now_s) const {
  if (!enabled()) {
    return nullptr;
  }
  if (!tip_.registered()) {
    return "closed loop: no tip measurement yet (feedback.mode needs the tracker)";
  }
  if (now_s - tip_.last_accepted_t_s() > max_age_s_) {
    return "closed loop: the tip measurement is stale (older than feedback.max_age_s)";
  }
  return nullptr;
}

void MeasurementFeedback::attach(fem::InsertionData& data) const {
  fem::RegistrationTargets& targets = data.registration;
  targets.marker_count = uses_markers(mode_) ? marker_count_ : 0;
  for (int i = 0; i < targets.marker_count; ++i) {
    targets.markers[static_cast<std::size_t>(i)] = marker_points_[static_cast<std::size_t>(i)];
  }
}

void MeasurementFeedback::set_targets(const fem::InsertionModel& model, fem::InsertionData& data) {
  fem::RegistrationTargets& targets = data.registration;
  targets.clear_targets();
  if (!enabled()) {
    return;
  }
  targets.p_WTip = tip_.target(data.needle.tip());
  for (int i = 0; i < targets.marker_count; ++i) {
    const auto at = static_cast<std::size_t>(i);
    targets.p_WMarker[at] =
        markers_[at].target(fem::anchor_position(model.gel.mesh, data.x_gel, marker_points_[at]));
  }
}

void MeasurementFeedback::record(const fem::InsertionModel& model, const fem::InsertionData& data,
                                 double t_s) {
  if (!enabled()) {
    return;
  }
  const fem::BeamNodeState& tip = data.needle.nodes.back();
  tip_.record_model(t_s, tip.x, tip.R * model.needle.elements.back().R0.col(0));
  for (int i = 0; i < marker_count_; ++i) {
    const auto at = static_cast<std::size_t>(i);
    markers_[at].record_model(t_s,
                              fem::anchor_position(model.gel.mesh, data.x_gel, marker_points_[at]));
  }
}

FeedbackStatus MeasurementFeedback::status(double now_s) const {
  FeedbackStatus s;
  s.mode = mode_;
  s.tip_age_s = tip_.registered() ? now_s - tip_.last_accepted_t_s()
                                  : std::numeric_limits<double>::infinity();
  s.accepted = tip_.accepted();
  s.refused = refused_;
  s.last_refusal = last_refusal_;
  s.gain = tip_.gain();
  s.innovation_m = tip_.innovation().norm();
  return s;
}

}  // namespace needlesteer::runtime
