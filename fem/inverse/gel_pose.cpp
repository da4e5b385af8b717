#include "fem/inverse/gel_pose.hpp"

#include <Eigen/Geometry>

namespace needlesteer::fem {

namespace {

// Up to kMaxMarkers columns, fixed at compile time: Umeyama's method allocates nothing on them.
using MarkerColumns = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxMarkers>;

}  // namespace

GelPoseEstimate::GelPoseEstimate(const std::array<Eigen::Vector3d, kMaxMarkers>& p_M, int count)
    : p_M_(p_M), count_(count) {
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

std::optional<Eigen::Isometry3d> GelPoseEstimate::X_WM(int min_readings) const {
  if (count_ == 0 || readings_ < std::max(min_readings, 1)) {
    return std::nullopt;
  }
  MarkerColumns model(3, count_);
  MarkerColumns measured(3, count_);
  for (int i = 0; i < count_; ++i) {
    model.col(i) = p_M_[static_cast<std::size_t>(i)];
    measured.col(i) = mean_W(i);
  }
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (count_ >= 3) {
    X.matrix() = Eigen::umeyama(model, measured, false);
  } else {
    X.translation() = measured.rowwise().mean() - model.rowwise().mean();
  }
  return X;
}

}  // namespace needlesteer::fem
