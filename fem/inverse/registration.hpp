#pragma once
// Registration of the model to measurements (ARCHITECTURE.md section 5b, docs/controller.md,
// "Closed loop"): a tracked point (the needle's tip, or a marker on the gel) is measured, late
// (the time stamp says when) and noisy; the model predicts where it is. Per point, a Kalman filter
// of the discrepancy between the two, with the FE model as its process model:
//   innovation   nu = p_measured(t) - p_model(t), the model's position at the measurement's time
//                (its recent positions are kept, so a late measurement is compared with the state
//                it describes); for the tip, across the needle only (record_model);
//   gain         K = P / (P + R): P the discrepancy's variance, grown by q dt between measurements
//                (q from model_drift), R the sensor's (noise^2 / 3 per axis);
//   correction   K nu, added to the model's position: the target the registration rows pull the
//                model onto (fem/constraint/registration_rows.hpp). The rows hold every accepted
//                correction from then on (the target is always the model's position plus the new
//                correction), so the model keeps what it learnt and a steady mismatch is followed
//                without a lag, while the noise reaches it only through the gain.
// A measurement is refused (and counted) when it is not finite, from the future, older than the
// newest accepted or than max_age_s, or an outlier: its innovation jumps more than outlier_jump_m
// from the last accepted one's, a jump the model's own motion does not explain.
// Everything is fixed-size: real-time safe.
#include <array>
#include <optional>

#include <Eigen/Geometry>

#include "fem/constraint/constraint_space.hpp"

namespace needlesteer::fem {

/// A tip tracker's reading: where the needle's tip was at t_s, and its axis direction (in W).
struct TipMeasurement {
  double t_s = 0.0;
  Eigen::Vector3d p_WTip = Eigen::Vector3d::Zero();
  Eigen::Vector3d u_WTip = Eigen::Vector3d::UnitZ();
};

/// The tracked gel markers' positions at t_s (in W), in the order the scenario lists them.
struct MarkerMeasurement {
  double t_s = 0.0;
  int count = 0;
  std::array<Eigen::Vector3d, kMaxMarkers> p_W{};
};

struct TrackedPointSettings {
  double noise_rms_m = 5e-4;         ///< the sensor's noise (RMS of the 3D error)
  double drift_m_per_sqrt_s = 1e-3;  ///< how fast the truth may drift from the model (RMS, 3D)
  double outlier_jump_m = 5e-3;
  double max_age_s = 0.2;
};

enum class MeasurementVerdict {
  accepted,
  not_finite,
  from_the_future,
  stale,  ///< older than max_age_s, or not newer than the newest accepted
  outlier,
  wrong_count,  ///< markers: not as many as the scenario's gel.markers_m
  unused,       ///< the controller runs open loop (feedback.mode = "none")
};

/// A phrase for the status ("outlier: jumped beyond the model's motion", ...).
const char* verdict_text(MeasurementVerdict verdict);

/// What every measurement must be before it is weighed: finite, not from the future (now_s the
/// reader's clock), newer than the newest accepted (last_t_s) and not older than max_age_s.
/// accepted when it is.
MeasurementVerdict check_reading(double t_s, const Eigen::Vector3d& p_W, double now_s,
                                 double last_t_s, double max_age_s);

class TrackedPoint {
 public:
  explicit TrackedPoint(const TrackedPointSettings& settings = {});

  /// Where the model has the point at t_s (after each committed step, for the time its command is
  /// reached). Times must increase. u_axis_W: a unit direction along which the point is not
  /// registered (the needle's tip axis: no force on the tip explains an axial offset, the steel
  /// does not stretch), zero for none.
  void record_model(double t_s, const Eigen::Vector3d& p_model_W,
                    const Eigen::Vector3d& u_axis_W = Eigen::Vector3d::Zero());
  /// The model's recorded positions carried by D (the frame they are in was registered anew:
  /// fem/inverse/gel_pose.hpp), so that later measurements, read in the new frame, meet them.
  void move_history(const Eigen::Isometry3d& D);
  /// A measurement of the point at t_s (its time stamp); now_s is the reader's clock.
  MeasurementVerdict measure(double t_s, const Eigen::Vector3d& p_measured_W, double now_s);
  /// The registration target of this step: the model's position now plus the corrections of the
  /// measurements since the last target (consumed: the rows hold it from now on); none before the
  /// first accepted measurement.
  std::optional<Eigen::Vector3d> target(const Eigen::Vector3d& p_model_now_W);

  [[nodiscard]] bool registered() const { return accepted_ > 0; }
  /// The newest accepted measurement's time stamp (-infinity before the first).
  [[nodiscard]] double last_accepted_t_s() const { return last_accepted_t_s_; }
  [[nodiscard]] int consecutive_refusals() const { return consecutive_refusals_; }
  [[nodiscard]] int accepted() const { return accepted_; }
  /// The gain of the newest accepted measurement.
  [[nodiscard]] double gain() const { return gain_; }
  /// The newest accepted innovation (measured minus modelled, m).
  [[nodiscard]] const Eigen::Vector3d& innovation() const { return innovation_; }

 private:
  struct Sample {
    double t_s = 0.0;
    Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
    Eigen::Vector3d u_axis_W = Eigen::Vector3d::Zero();
  };
  static constexpr int kHistory = 64;  ///< 1.6 s at 40 Hz: longer than any accepted latency

  [[nodiscard]] Sample model_at(double t_s) const;
  MeasurementVerdict refuse(MeasurementVerdict verdict);

  TrackedPointSettings settings_;
  std::array<Sample, kHistory> history_{};
  int newest_ = -1;
  int count_ = 0;
  double variance_m2_;  ///< P, per axis
  Eigen::Vector3d pending_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d innovation_ = Eigen::Vector3d::Zero();
  double last_accepted_t_s_;
  double gain_ = 0.0;
  int accepted_ = 0;
  int consecutive_refusals_ = 0;
};

}  // namespace needlesteer::fem
