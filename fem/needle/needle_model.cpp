#include "fem/needle/needle_model.hpp"

namespace needlesteer::fem {

NeedleModel make_needle_model(double length_m, const BeamSection& section, int elements,
                              const Eigen::Isometry3d& X_WB_rest) {
  NeedleModel model;
  model.section = section;
  model.length_m = length_m;
  model.X_WB_rest = X_WB_rest;
  BeamElementRest rest;
  rest.length_m = length_m / elements;
  // Element frame: e1 along the needle (z of B), e2 = x of B, e3 = y of B.
  const Eigen::Matrix3d& R_WB = X_WB_rest.linear();
  rest.R0 << R_WB.col(2), R_WB.col(0), R_WB.col(1);
  model.elements.assign(static_cast<std::size_t>(elements), rest);
  return model;
}

NeedleState rest_state(const NeedleModel& model) { return rigidly_placed(model, model.X_WB_rest); }

NeedleState rigidly_placed(const NeedleModel& model, const Eigen::Isometry3d& X_WB) {
  NeedleState state;
  const Eigen::Matrix3d R = X_WB.linear() * model.X_WB_rest.linear().transpose();
  const double h = model.length_m / static_cast<double>(model.elements.size());
  for (int i = 0; i < model.node_count(); ++i) {
    state.nodes.push_back({X_WB * Eigen::Vector3d(0.0, 0.0, h * i), R});
  }
  return state;
}

BendingStress needle_max_bending_stress(const NeedleModel& model, const NeedleState& state) {
  BendingStress largest;
  for (std::size_t e = 0; e < model.elements.size(); ++e) {
    const double stress =
        model.section.young_modulus_Pa * model.section.outer_radius_m *
        beam_element_max_curvature(model.elements[e], state.nodes[e], state.nodes[e + 1]);
    if (stress > largest.stress_Pa) {
      largest = {stress, static_cast<int>(e)};
    }
  }
  return largest;
}

Eigen::Vector3d tip_direction(const NeedleModel& model, const NeedleState& state) {
  return state.nodes.back().R * model.elements.back().R0.col(0);
}

Eigen::VectorXd needle_internal_forces(const NeedleModel& model, const NeedleState& state) {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(6 * model.node_count());
  for (std::size_t e = 0; e < model.elements.size(); ++e) {
    g.segment<12>(6 * static_cast<Eigen::Index>(e)) +=
        beam_element_force(model.section, model.elements[e], state.nodes[e], state.nodes[e + 1]);
  }
  return g;
}

double needle_energy(const NeedleModel& model, const NeedleState& state) {
  double energy = 0.0;
  for (std::size_t e = 0; e < model.elements.size(); ++e) {
    energy +=
        beam_element_energy(model.section, model.elements[e], state.nodes[e], state.nodes[e + 1]);
  }
  return energy;
}

}  // namespace needlesteer::fem
