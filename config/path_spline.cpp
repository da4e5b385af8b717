#include "config/path_spline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <unsupported/Eigen/Splines>

namespace needlesteer::config {

std::vector<Eigen::Vector3d> sample_path_spline(const std::vector<Eigen::Vector3d>& waypoints,
                                                double spacing_m) {
  if (waypoints.size() < 2 || !(spacing_m > 0.0)) {
    throw std::invalid_argument("a path spline needs two waypoints and a positive spacing");
  }
  Eigen::Matrix3Xd points(3, static_cast<Eigen::Index>(waypoints.size()));
  double chord_m = 0.0;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    points.col(static_cast<Eigen::Index>(i)) = waypoints[i];
    chord_m += i > 0 ? (waypoints[i] - waypoints[i - 1]).norm() : 0.0;
  }
  using Spline = Eigen::Spline<double, 3>;
  Eigen::RowVectorXd parameters;
  Eigen::ChordLengths(points, parameters);
  const Eigen::Index last = points.cols() - 1;
  Spline spline;
  if (last == 1) {
    spline = Eigen::SplineFitting<Spline>::Interpolate(points, 1, parameters);
  } else {
    // Clamped ends: the spline leaves the first waypoint along the first segment and reaches the
    // last along the last one. Left free, a cubic through an S starts 12 degrees off the first
    // segment on complex.toml (the wrong side of the vertical), and the first tangent is the
    // direction the needle enters along.
    // With u close to the arc-length fraction, dp/du is the unit tangent times the length.
    Eigen::Matrix3Xd derivatives(3, 2);
    derivatives.col(0) = (points.col(1) - points.col(0)).normalized() * chord_m;
    derivatives.col(1) = (points.col(last) - points.col(last - 1)).normalized() * chord_m;
    const Eigen::Vector2i ends(0, static_cast<int>(last));
    spline = Eigen::SplineFitting<Spline>::InterpolateWithDerivatives(points, derivatives, ends, 3,
                                                                      parameters);
  }
  // Chord-length parameters make u close to the fraction of arc length: uniform u, near-uniform
  // spacing (the path's arc length is measured on the samples themselves).
  const int intervals = std::max(1, static_cast<int>(std::ceil(chord_m / spacing_m)));
  std::vector<Eigen::Vector3d> samples;
  samples.reserve(static_cast<std::size_t>(intervals) + 1);
  for (int k = 0; k <= intervals; ++k) {
    samples.emplace_back(spline(static_cast<double>(k) / intervals));
  }
  samples.front() = waypoints.front();
  samples.back() = waypoints.back();
  return samples;
}

}  // namespace needlesteer::config
