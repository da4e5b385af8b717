#pragma once
// The needle's finite-element model: a chain of corotational beams, node 0 at the needle base B,
// the last node at the tip, straight along +z of B at rest. Node rotations are relative to the
// rest placement (identity at rest).
#include <vector>

#include <Eigen/Geometry>

#include "fem/needle/corotational_beam.hpp"

namespace needlesteer::fem {

struct NeedleModel {
  BeamSection section;
  double length_m = 0.0;
  std::vector<BeamElementRest> elements;  ///< element e joins nodes e and e + 1
  Eigen::Isometry3d X_WB_rest = Eigen::Isometry3d::Identity();

  [[nodiscard]] int node_count() const { return static_cast<int>(elements.size()) + 1; }
};

struct NeedleState {
  std::vector<BeamNodeState> nodes;
  [[nodiscard]] const Eigen::Vector3d& tip() const { return nodes.back().x; }
};

/// Straight needle of `elements` equal beams along +z of X_WB_rest.
NeedleModel make_needle_model(double length_m, const BeamSection& section, int elements,
                              const Eigen::Isometry3d& X_WB_rest);

/// The rest state (straight, at X_WB_rest).
NeedleState rest_state(const NeedleModel& model);

/// The needle moved rigidly so that its base is at X_WB (rotations relative to the rest pose).
NeedleState rigidly_placed(const NeedleModel& model, const Eigen::Isometry3d& X_WB);

/// The largest bending stress (Pa) along the needle, E kappa r at the outer fibre, and the
/// element where it is.
struct BendingStress {
  double stress_Pa = 0.0;
  int element = 0;
};
BendingStress needle_max_bending_stress(const NeedleModel& model, const NeedleState& state);

/// Tip direction (unit) of a state: the tip node's triad applied to the rest axis.
Eigen::Vector3d tip_direction(const NeedleModel& model, const NeedleState& state);

/// Internal generalised forces (6 per node: force, moment) of the whole needle.
Eigen::VectorXd needle_internal_forces(const NeedleModel& model, const NeedleState& state);

/// Elastic energy of the whole needle (J).
double needle_energy(const NeedleModel& model, const NeedleState& state);

}  // namespace needlesteer::fem
