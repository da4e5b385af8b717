#include "fem/inverse/registration.hpp"

#include <cmath>
#include <limits>

namespace needlesteer::fem {

namespace {

// A time stamp this far ahead of the reader's clock is still "now": two clocks of one machine
// (the sensor's process and the reader's) read a little apart.
constexpr double kClockSkew_s = 2e-3;

// Before the first measurement the discrepancy is unknown: the first pulls the model onto itself.
constexpr double kInitialVariance_m2 = 1e-4;  // (10 mm)^2 per axis

}  // namespace

const char* verdict_text(MeasurementVerdict verdict) {
  switch (verdict) {
    case MeasurementVerdict::accepted:
      return "accepted";
    case MeasurementVerdict::not_finite:
      return "not finite";
    case MeasurementVerdict::from_the_future:
      return "time stamp in the future";
    case MeasurementVerdict::stale:
      return "stale time stamp";
    case MeasurementVerdict::outlier:
      return "outlier: a jump the model's motion does not explain";
    case MeasurementVerdict::wrong_count:
      return "not the scenario's markers (another count than gel.markers_m)";
    case MeasurementVerdict::unused:
      return "unused: open loop";
  }
  return "?";
}

MeasurementVerdict check_reading(double t_s, const Eigen::Vector3d& p_W, double now_s,
                                 double last_t_s, double max_age_s) {
  if (!std::isfinite(t_s) || !p_W.allFinite()) {
    return MeasurementVerdict::not_finite;
  }
  if (t_s > now_s + kClockSkew_s) {
    return MeasurementVerdict::from_the_future;
  }
  if (t_s <= last_t_s || t_s < now_s - max_age_s) {
    return MeasurementVerdict::stale;
  }
  return MeasurementVerdict::accepted;
}

TrackedPoint::TrackedPoint(const TrackedPointSettings& settings)
    : settings_(settings),
      variance_m2_(kInitialVariance_m2),
      last_accepted_t_s_(-std::numeric_limits<double>::infinity()) {}

void TrackedPoint::record_model(double t_s, const Eigen::Vector3d& p_model_W,
                                const Eigen::Vector3d& u_axis_W) {
  newest_ = (newest_ + 1) % kHistory;
  history_[static_cast<std::size_t>(newest_)] = {t_s, p_model_W, u_axis_W};
  count_ = std::min(count_ + 1, kHistory);
}

void TrackedPoint::move_history(const Eigen::Isometry3d& D) {
  for (Sample& sample : history_) {
    sample.p_W = D * sample.p_W;
    sample.u_axis_W = D.linear() * sample.u_axis_W;
  }
}

// Linear between the recorded positions around t_s (the axis of the later); the oldest (newest)
// before (after) them.
TrackedPoint::Sample TrackedPoint::model_at(double t_s) const {
  Sample later = history_[static_cast<std::size_t>(newest_)];
  if (t_s >= later.t_s) {
    return later;
  }
  for (int back = 1; back < count_; ++back) {
    const Sample& earlier =
        history_[static_cast<std::size_t>((newest_ - back + kHistory) % kHistory)];
    if (earlier.t_s <= t_s) {
      const double s = (t_s - earlier.t_s) / (later.t_s - earlier.t_s);
      return {t_s, earlier.p_W + s * (later.p_W - earlier.p_W), later.u_axis_W};
    }
    later = earlier;
  }
  return later;
}

MeasurementVerdict TrackedPoint::refuse(MeasurementVerdict verdict) {
  ++consecutive_refusals_;
  return verdict;
}

MeasurementVerdict TrackedPoint::measure(double t_s, const Eigen::Vector3d& p_measured_W,
                                         double now_s) {
  const MeasurementVerdict verdict =
      check_reading(t_s, p_measured_W, now_s, last_accepted_t_s_, settings_.max_age_s);
  if (verdict != MeasurementVerdict::accepted) {
    return refuse(verdict);
  }
  if (count_ == 0) {
    return refuse(MeasurementVerdict::stale);  // nothing of the model to compare with yet
  }
  const Sample model = model_at(t_s);
  Eigen::Vector3d innovation = p_measured_W - model.p_W;
  innovation -= innovation.dot(model.u_axis_W) * model.u_axis_W;
  if (accepted_ > 0 && (innovation - innovation_).norm() > settings_.outlier_jump_m) {
    return refuse(MeasurementVerdict::outlier);
  }
  const double R_m2 = settings_.noise_rms_m * settings_.noise_rms_m / 3.0;
  const double q_m2_per_s = settings_.drift_m_per_sqrt_s * settings_.drift_m_per_sqrt_s / 3.0;
  const double dt_s = accepted_ > 0 ? t_s - last_accepted_t_s_ : 0.0;
  const double predicted_m2 = variance_m2_ + q_m2_per_s * dt_s;
  gain_ = predicted_m2 / (predicted_m2 + R_m2);
  variance_m2_ = (1.0 - gain_) * predicted_m2;
  const Eigen::Vector3d correction = gain_ * innovation;
  pending_ += correction;
  // The model will be where the correction puts it: later measurements are compared with that.
  for (Sample& sample : history_) {
    sample.p_W += correction;
  }
  innovation_ = innovation - correction;
  last_accepted_t_s_ = t_s;
  ++accepted_;
  consecutive_refusals_ = 0;
  return MeasurementVerdict::accepted;
}

std::optional<Eigen::Vector3d> TrackedPoint::target(const Eigen::Vector3d& p_model_now_W) {
  if (accepted_ == 0) {
    return std::nullopt;
  }
  const Eigen::Vector3d p = p_model_now_W + pending_;
  pending_.setZero();
  return p;
}

}  // namespace needlesteer::fem
