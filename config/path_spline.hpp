#pragma once
// The planned path through its waypoints: an interpolating cubic B-spline (chord-length
// parameters, Eigen's spline module), clamped to leave along the first segment and arrive along
// the last, sampled about every spacing_m. The controller reads the
// path's tangent (theta1 and the look-ahead of the objective): on the waypoints' polyline it would
// jump at every vertex, by 20 degrees and more on the shipped scenarios, and command a jerk there
// that no needle can follow. Two waypoints give their straight segment.
#include <vector>

#include <Eigen/Core>

namespace needlesteer::config {

/// The samples start and end at the first and last waypoint; the spline passes through every
/// waypoint (at its chord-length parameter), the samples' polyline within its chord error.
/// Throws std::invalid_argument with fewer than 2 waypoints or a non-positive spacing.
std::vector<Eigen::Vector3d> sample_path_spline(const std::vector<Eigen::Vector3d>& waypoints,
                                                double spacing_m);

/// The spacing of the samples the programs use (m): the polyline through them is within 1 um of
/// the spline on the shipped paths (h^2 kappa / 8, kappa up to 5 /m).
inline constexpr double kPathSampleSpacing_m = 1e-3;

}  // namespace needlesteer::config
