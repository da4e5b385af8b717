#pragma once
// The controller's side of the closed loop (feedback.mode, ARCHITECTURE.md section 5b): the
// tracked tip's and markers' measurements checked and weighed against the model
// (fem/inverse/registration.hpp), the registration targets of each step set in the model's data,
// and the judgement whether the loop can close now (a stale measurement: HOLD). Built with the
// session; every call after that is real-time safe.
#include <array>

#include "config/scenario.hpp"
#include "fem/inverse/gel_pose.hpp"
#include "fem/inverse/registration.hpp"
#include "fem/sim/insertion_model.hpp"

namespace needlesteer::runtime {

/// What the status shows of the closed loop.
struct FeedbackStatus {
  config::FeedbackMode mode = config::FeedbackMode::none;
  double tip_age_s = 0.0;         ///< of the newest accepted tip measurement (inf: none yet)
  int accepted = 0;               ///< tip measurements accepted
  int refused = 0;                ///< measurements (tip and markers) refused
  const char* last_refusal = "";  ///< why the newest refused one was ("" none)
  double gain = 0.0;              ///< the tip's registration gain
  double innovation_m = 0.0;      ///< |measured - modelled tip| after the newest correction
  double gel_shift_m = 0.0;       ///< how far the markers moved the gel from the scenario's place
  double gel_turn_rad = 0.0;      ///< and turned it
  double gel_stiffness_factor = 1.0;  ///< the online estimate against the scenario's (1: none)
};

class MeasurementFeedback {
 public:
  /// The markers (scenario.gel.markers_m) embedded in the model's gel.
  MeasurementFeedback(const config::Scenario& scenario, const fem::InsertionModel& model);

  [[nodiscard]] bool enabled() const { return mode_ != config::FeedbackMode::none; }

  fem::MeasurementVerdict measure_tip(const fem::TipMeasurement& tip, double now_s);
  /// Each marker checked on its own; the verdict of the first refused (accepted: none refused).
  fem::MeasurementVerdict measure_markers(const fem::MarkerMeasurement& markers, double now_s);

  /// A reason (static text) when the loop cannot close at now_s: no tip measurement yet, or the
  /// newest accepted is older than feedback.max_age_s; nullptr when it can.
  [[nodiscard]] const char* stale_reason(double now_s) const;
  /// The markers' material points into data.registration, once, before the first linearisation
  /// (the async worker computes their compliance from then on).
  void attach(fem::InsertionData& data) const;
  /// Before the needle touches the gel (tip_and_markers): the gel's pose from the markers read so
  /// far, the robot placed in the model's frame by it (data.X_MW; the needle carried along).
  /// Frozen from the first contact on: then the markers register the gel's deformation.
  void register_gel_pose(fem::InsertionData& data);
  /// After a committed step (tip_and_markers, feedback.stiffness_adaptation_rate > 0, punctured):
  /// the gel's compliance scale (data.gel_compliance_scale) moved so that the markers'
  /// gel's displacement at the markers, unpulled by their rows, is the measured one.
  void adapt_gel_stiffness(const fem::InsertionModel& model, fem::InsertionData& data) const;
  /// This step's registration targets into data.registration (the corrections consumed).
  void set_targets(const fem::InsertionModel& model, fem::InsertionData& data);
  /// The model's tip and markers as the last committed step (or hold) left them, for the time t_s
  /// at which the robot is where the step commanded.
  void record(const fem::InsertionModel& model, const fem::InsertionData& data, double t_s);

  [[nodiscard]] FeedbackStatus status(double now_s) const;

 private:
  fem::MeasurementVerdict count(fem::MeasurementVerdict verdict);
  /// A reading of the markers at rest, for the gel's pose: checked, then averaged.
  fem::MeasurementVerdict measure_gel_pose(const fem::MarkerMeasurement& markers, double now_s);

  // Largest alignment first (no padding).
  Eigen::Isometry3d X_MW_ = Eigen::Isometry3d::Identity();  ///< as in fem::InsertionData
  fem::TrackedPoint tip_;
  std::array<fem::TrackedPoint, fem::kMaxMarkers> markers_;
  std::array<fem::Anchor, fem::kMaxMarkers> marker_points_{};
  std::array<Eigen::Vector3d, fem::kMaxMarkers> marker_rest_M_{};
  fem::GelPoseEstimate gel_pose_;
  double max_age_s_;
  double outlier_jump_m_;
  double last_pose_reading_t_s_;
  double stiffness_rate_;
  double marker_noise_rms_m_;
  const char* last_refusal_ = "";
  config::FeedbackMode mode_;
  int marker_count_ = 0;
  int refused_ = 0;
  bool gel_pose_frozen_ = false;
};

}  // namespace needlesteer::runtime
