#include "fem/inverse/gel_pose.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Geometry>

namespace needlesteer::fem {

namespace {

// Up to kMaxMarkers columns, fixed at compile time: Umeyama's method allocates nothing on them.
using MarkerColumns = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxMarkers>;

// The 99 % quantile of the chi-square distribution with 3 degrees of freedom: a translation (or
// rotation) vector whose squared length, in units of its standard deviation per axis, exceeds it
// is not the noise's.
constexpr double kChiSquare3Dof99 = 11.34;

bool stands_out(double squared_norm, double sigma_per_axis) {
  return squared_norm > kChiSquare3Dof99 * sigma_per_axis * sigma_per_axis;
}

}  // namespace

GelPoseEstimate::GelPoseEstimate(std::array<Eigen::Vector3d, kMaxMarkers> p_M, int count)
    : p_M_(std::move(p_M)), count_(count) {
  for (Eigen::Vector3d& sum : sum_W_) {
    sum.setZero();
  }
}

void GelPoseEstimate::add(const MarkerMeasurement& markers) {
  for (int i = 0; i < count_; ++i) {
    sum_W_[static_cast<std::size_t>(i)] += markers.p_W[static_cast<std::size_t>(i)];
  }
  ++readings_;
}

Eigen::Vector3d GelPoseEstimate::mean_W(int i) const {
  return sum_W_[static_cast<std::size_t>(i)] / static_cast<double>(readings_);
}

std::optional<Eigen::Isometry3d> GelPoseEstimate::X_WM(int min_readings, double noise_rms_m) const {
  if (count_ == 0 || readings_ < std::max(min_readings, 1)) {
    return std::nullopt;
  }
  MarkerColumns model(3, count_);
  MarkerColumns measured(3, count_);
  for (int i = 0; i < count_; ++i) {
    model.col(i) = p_M_[static_cast<std::size_t>(i)];
    measured.col(i) = mean_W(i);
  }
  // The mean of n readings of k markers: sigma / sqrt(n k) per axis at their centroid; a rotation
  // seen over their spread r (RMS distance from the centroid): that over r.
  const double sigma_axis_m = noise_rms_m / std::sqrt(3.0 * readings_ * count_);
  const Eigen::Vector3d centroid_M = model.rowwise().mean();
  const double spread_m = std::sqrt((model.colwise() - centroid_M).squaredNorm() / count_);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (count_ >= 3 && spread_m > 0.0) {
    const Eigen::Matrix4d fit = Eigen::umeyama(model, measured, false);
    const Eigen::AngleAxisd turn(Eigen::Matrix3d(fit.topLeftCorner<3, 3>()));
    if (stands_out(turn.angle() * turn.angle(), sigma_axis_m / spread_m)) {
      X.linear() = fit.topLeftCorner<3, 3>();
    }
  }
  // The translation that carries the centroid (after the rotation kept) onto the measured one.
  const Eigen::Vector3d centroid_W = measured.rowwise().mean();
  if (stands_out((centroid_W - centroid_M).squaredNorm(), sigma_axis_m) ||
      !X.linear().isIdentity(0.0)) {
    X.translation() = centroid_W - X.linear() * centroid_M;
  }
  return X;
}

}  // namespace needlesteer::fem
