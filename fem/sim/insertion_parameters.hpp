#pragma once
// What the insertion model is built from, in fem's own terms (config/fem_adapter.hpp makes them
// from a scenario): the gel's material and fixed regions, the needle, the robot and where it holds
// the needle, the needle-gel interaction, and the start pose.
#include <vector>

#include <Eigen/Geometry>

#include "fem/gel/gel_model.hpp"
#include "fem/needle/needle_model.hpp"
#include "robot/serial_chain.hpp"

namespace needlesteer::fem {

struct GelParameters {
  double young_modulus_Pa = 0.0;
  double poisson_ratio = 0.0;
  std::vector<DirichletBox> fixed;  ///< in G
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
};

struct NeedleParameters {
  double length_m = 0.0;
  double outer_radius_m = 0.0;
  double inner_radius_m = 0.0;  ///< 0: solid section
  double young_modulus_Pa = 0.0;
  double poisson_ratio = 0.0;
  double yield_stress_Pa = 0.0;  ///< a bending stress beyond it bends the needle for good: fault
  int elements = 0;
};

/// Needle-gel interaction (ARCHITECTURE.md section 1).
struct InteractionParameters {
  double puncture_force_N = 0.0;          ///< p_f
  double tip_friction_coefficient = 0.0;  ///< mu_s, Coulomb friction of the tip on the surface
  double shaft_friction_N = 0.0;          ///< mu_n, axial stick/slip threshold of one anchor
  double anchor_spacing_m = 0.0;          ///< d_n
};

struct InsertionParameters {
  GelParameters gel;
  NeedleParameters needle;
  robot::SerialChain chain = robot::SerialChain::rv1a();
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();  ///< robot base in world
  Eigen::Isometry3d X_EB = Eigen::Isometry3d::Identity();  ///< needle base in flange
  InteractionParameters interaction;
  robot::JointVector q_start_rad = robot::JointVector::Zero();  ///< the needle at rest there
  Eigen::Vector3d p_WEntry = Eigen::Vector3d::Zero();           ///< entry point at rest
  Eigen::Vector3d u_WPath = Eigen::Vector3d::UnitZ();           ///< path's first tangent
};

/// The gel model with its material and fixed regions (mesh in G).
GelModel make_gel_model(const GelParameters& gel, TetMesh mesh);

/// The needle at rest with its base at X_WB.
NeedleModel make_needle_model(const NeedleParameters& needle, const Eigen::Isometry3d& X_WB);

}  // namespace needlesteer::fem
