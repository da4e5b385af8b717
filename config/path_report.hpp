#pragma once
// How hard a scenario's path is, before any mesh exists (needlesteer start-pose and run print it,
// summary.json records it): the path's largest curvature at rest against the needle's yield
// curvature, its total turning, and each obstacle's clearance from the needle's surface, for a
// needle on the path at rest and for one pushed straight from the entry point to the path's end.
#include <vector>

#include "config/scenario.hpp"
#include "fem/inverse/path_shape.hpp"

namespace needlesteer::config {

/// sigma_y / (E r_outer) (1/m): the curvature beyond which the needle's bending stress passes its
/// yield stress, so that it stays bent.
double needle_yield_curvature_per_m(const NeedleConfig& needle);

struct ObstacleReport {
  double path_clearance_m = 0.0;      ///< from a needle on the path at rest (< 0: it touches)
  double straight_clearance_m = 0.0;  ///< from a needle straight from the entry to the path's end
};

struct PathReport {
  fem::PathShape shape;
  double needle_yield_curvature_per_m = 0.0;
  std::vector<ObstacleReport> obstacles;
};

PathReport path_report(const Scenario& scenario);

}  // namespace needlesteer::config
