#include "runtime/measurement_feedback.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Geometry>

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

// The gel's pose is registered from the first reading of the markers on, and refined by every
// later one: the approach is short (5 mm standoff: a few periods), and one reading's noise,
// averaged over the markers, is already a fraction of the misplacement it corrects.
constexpr int kGelPoseReadings = 1;

// The online stiffness estimate stays within a factor of 4 of the scenario's (materials.md: a
// phantom's modulus is known to tens of percent, not to a factor of 4).
constexpr double kLeastComplianceScale = 0.25;
constexpr double kMostComplianceScale = 4.0;
// A step's ratio counts once the markers' displacements exceed 3 times their noise (RMS), and
// within a factor of 2 (one noisy step must not move the estimate far).
constexpr double kStiffnessSignal = 9.0;
constexpr double kLogRatioBound = 0.693;

fem::MarkerMeasurement in_model_frame(const fem::MarkerMeasurement& markers,
                                      const Eigen::Isometry3d& X_MW) {
  fem::MarkerMeasurement out = markers;
  for (int i = 0; i < markers.count; ++i) {
    out.p_W[static_cast<std::size_t>(i)] = X_MW * markers.p_W[static_cast<std::size_t>(i)];
  }
  return out;
}

void move_rigidly(fem::NeedleState& needle, const Eigen::Isometry3d& D) {
  for (fem::BeamNodeState& node : needle.nodes) {
    node.x = D * node.x;
    node.R = D.linear() * node.R;
  }
}

}  // namespace

MeasurementFeedback::MeasurementFeedback(const config::Scenario& scenario,
                                         const fem::InsertionModel& model)
    : tip_(settings(scenario.feedback, scenario.feedback.tip_noise_rms_m)),
      gel_pose_(marker_rest_M_, 0),
      max_age_s_(scenario.feedback.max_age_s),
      outlier_jump_m_(scenario.feedback.outlier_jump_m),
      last_pose_reading_t_s_(-std::numeric_limits<double>::infinity()),
      stiffness_rate_(scenario.feedback.stiffness_adaptation_rate),
      marker_noise_rms_m_(scenario.feedback.marker_noise_rms_m),
      mode_(scenario.feedback.mode) {
  markers_.fill(
      fem::TrackedPoint(settings(scenario.feedback, scenario.feedback.marker_noise_rms_m)));
  for (const Eigen::Vector3d& p_G : scenario.gel.markers_G_m) {
    const fem::MaterialPoint point =
        fem::embed_point(model.gel.mesh, model.gel_rest_W, scenario.gel.X_WG * p_G);
    const auto at = static_cast<std::size_t>(marker_count_);
    marker_points_[at] = {fem::marker_registration_id(marker_count_), point.tet, point.barycentric};
    marker_rest_M_[at] = fem::anchor_position(model.gel.mesh, model.gel_rest_W, marker_points_[at]);
    ++marker_count_;
  }
  gel_pose_ = fem::GelPoseEstimate(marker_rest_M_, marker_count_);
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
  return count(tip_.measure(tip.t_s, X_MW_ * tip.p_WTip, now_s));
}

fem::MeasurementVerdict MeasurementFeedback::measure_markers(const fem::MarkerMeasurement& markers,
                                                             double now_s) {
  if (!uses_markers(mode_)) {
    return fem::MeasurementVerdict::unused;
  }
  if (markers.count != marker_count_) {
    return count(fem::MeasurementVerdict::wrong_count);
  }
  if (!gel_pose_frozen_) {
    return count(measure_gel_pose(markers, now_s));
  }
  const fem::MarkerMeasurement markers_M = in_model_frame(markers, X_MW_);
  fem::MeasurementVerdict first_refusal = fem::MeasurementVerdict::accepted;
  for (int i = 0; i < marker_count_; ++i) {
    const auto at = static_cast<std::size_t>(i);
    const fem::MeasurementVerdict verdict =
        count(markers_[at].measure(markers.t_s, markers_M.p_W[at], now_s));
    if (first_refusal == fem::MeasurementVerdict::accepted) {
      first_refusal = verdict;
    }
  }
  return first_refusal;
}

fem::MeasurementVerdict MeasurementFeedback::measure_gel_pose(const fem::MarkerMeasurement& markers,
                                                              double now_s) {
  for (int i = 0; i < marker_count_; ++i) {
    const Eigen::Vector3d& p_W = markers.p_W[static_cast<std::size_t>(i)];
    const fem::MeasurementVerdict verdict =
        fem::check_reading(markers.t_s, p_W, now_s, last_pose_reading_t_s_, max_age_s_);
    if (verdict != fem::MeasurementVerdict::accepted) {
      return verdict;
    }
    // The gel stands still: a reading far from the mean of the others is the sensor's mistake.
    if (gel_pose_.readings() > 0 && (p_W - gel_pose_.mean_W(i)).norm() > outlier_jump_m_) {
      return fem::MeasurementVerdict::outlier;
    }
  }
  gel_pose_.add(markers);
  last_pose_reading_t_s_ = markers.t_s;
  return fem::MeasurementVerdict::accepted;
}

void MeasurementFeedback::register_gel_pose(fem::InsertionData& data) {
  if (!uses_markers(mode_) || gel_pose_frozen_) {
    return;
  }
  if (data.phase != fem::ContactPhase::approach) {
    gel_pose_frozen_ = true;  // the gel deforms from now on: its markers register that instead
    return;
  }
  const std::optional<Eigen::Isometry3d> X_WM =
      gel_pose_.X_WM(kGelPoseReadings, marker_noise_rms_m_);
  if (!X_WM) {
    return;
  }
  const Eigen::Isometry3d X_MW = X_WM->inverse();
  const Eigen::Isometry3d D = X_MW * X_MW_.inverse();  // the model's robot (and needle) moves so
  move_rigidly(data.needle, D);
  tip_.move_history(D);
  X_MW_ = X_MW;
  data.X_MW = X_MW;
}

void MeasurementFeedback::adapt_gel_stiffness(const fem::InsertionModel& model,
                                              fem::InsertionData& data) const {
  if (!uses_markers(mode_) || stiffness_rate_ <= 0.0 ||
      data.phase != fem::ContactPhase::punctured) {
    return;
  }
  // Where the gel's deformation is driven by the needle's forces, its displacement scales with its
  // compliance. The markers' rows hold the model's gel where the real one is: a marker's
  // displacement from rest, u, is the real one, and u - m, m the motion its own row's pull adds
  // (m = -W_ii lambda_i: the rows are along the world axes, on the gel side), is what the model's
  // gel would do unpulled. Their ratio, in least squares over the markers, is the real gel's
  // compliance against the model's; the model's moves towards it by the rate per step. Where the
  // displacement is prescribed instead (the contact phase: the needle pushes the surface through
  // a given depth) the ratio is 1 whatever the stiffness, and nothing moves.
  double u_dot_v = 0.0;
  double v_dot_v = 0.0;
  for (const fem::ConstraintRecord& record : data.rows.records()) {
    const int i = fem::registered_marker(record.id);
    if (record.kind != fem::ConstraintKind::registration || i < 0 || i >= marker_count_) {
      continue;
    }
    const auto at = static_cast<std::size_t>(i);
    const Eigen::Vector3d u_M =
        fem::anchor_position(model.gel.mesh, data.x_gel, marker_points_[at]) - marker_rest_M_[at];
    const Eigen::Vector3d m_M = -data.W.block<3, 3>(record.first_row, record.first_row) *
                                data.lambda.segment<3>(record.first_row);
    const Eigen::Vector3d v_M = u_M - m_M;
    u_dot_v += u_M.dot(v_M);
    v_dot_v += v_M.squaredNorm();
  }
  // Only displacements well above the markers' noise say anything.
  if (v_dot_v <= marker_count_ * kStiffnessSignal * marker_noise_rms_m_ * marker_noise_rms_m_ ||
      u_dot_v <= 0.0) {
    return;
  }
  const double log_ratio = std::clamp(std::log(u_dot_v / v_dot_v), -kLogRatioBound, kLogRatioBound);
  data.gel_compliance_scale =
      std::clamp(data.gel_compliance_scale * std::exp(stiffness_rate_ * log_ratio),
                 kLeastComplianceScale, kMostComplianceScale);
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
  // At the markers' centroid: X_MW's own translation is the robot base's, far from the gel.
  Eigen::Vector3d centroid_M = Eigen::Vector3d::Zero();
  for (int i = 0; i < marker_count_; ++i) {
    centroid_M += marker_rest_M_[static_cast<std::size_t>(i)] / marker_count_;
  }
  s.gel_shift_m = (X_MW_.inverse() * centroid_M - centroid_M).norm();
  s.gel_turn_rad = Eigen::AngleAxisd(X_MW_.linear()).angle();
  return s;
}

}  // namespace needlesteer::runtime
