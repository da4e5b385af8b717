#include "fem/needle/needle_statics.hpp"

namespace needlesteer::fem {

void assemble_needle_tangent(const NeedleModel& model, const NeedleState& state,
                             BlockTridiagonal& K, Eigen::VectorXd& g) {
  g.setZero(6 * model.node_count());
  K.set_zero();
  // Node j is block j - first_node: with the base clamped its row and column are dropped.
  const int first_node = model.node_count() - K.block_count();
  BeamVector g_e;
  BeamMatrix K_e;
  for (int e = 0; e < static_cast<int>(model.elements.size()); ++e) {
    const auto k = static_cast<std::size_t>(e);
    beam_element_tangent(model.section, model.elements[k], state.nodes[k], state.nodes[k + 1], g_e,
                         K_e);
    g.segment<12>(6 * e) += g_e;
    const int i = e - first_node;  // block of node e (negative: clamped)
    if (i >= 0) {
      K.diagonal(i) += K_e.topLeftCorner<6, 6>();
      K.upper(i) += K_e.topRightCorner<6, 6>();
      K.lower(i) += K_e.bottomLeftCorner<6, 6>();
    }
    K.diagonal(i + 1) += K_e.bottomRightCorner<6, 6>();
  }
}

namespace {

void apply_step(const Eigen::VectorXd& delta_free, NeedleState& state) {
  for (std::size_t i = 1; i < state.nodes.size(); ++i) {
    const Eigen::Index at = 6 * static_cast<Eigen::Index>(i - 1);
    state.nodes[i].x += delta_free.segment<3>(at);
    state.nodes[i].R = rotate_by_spin(delta_free.segment<3>(at + 3), state.nodes[i].R);
  }
}

}  // namespace

NeedleStaticResult solve_needle_static(const NeedleModel& model, const NeedleState& start,
                                       const Eigen::VectorXd& f_ext,
                                       const NeedleStaticOptions& options) {
  NeedleStaticResult result;
  result.state = start;
  const int free_nodes = model.node_count() - 1;
  BlockTridiagonal K(free_nodes);
  Eigen::VectorXd g;
  for (int step = 1; step <= options.load_steps; ++step) {
    const double load_factor = static_cast<double>(step) / options.load_steps;
    for (int it = 0;; ++it) {
      assemble_needle_tangent(model, result.state, K, g);
      Eigen::VectorXd r = (load_factor * f_ext - g).tail(6 * free_nodes);
      result.residual_norms.push_back(r.norm());
      if (r.norm() <= options.residual_tolerance) {
        break;
      }
      if (it == options.max_iterations) {
        result.failure = "load step " + std::to_string(step) + ": no convergence in " +
                         std::to_string(options.max_iterations) + " Newton iterations";
        return result;
      }
      if (!K.factorize()) {
        result.failure = "load step " + std::to_string(step) + ": singular needle tangent";
        return result;
      }
      K.solve(r);
      apply_step(r, result.state);
      ++result.iterations;
      if (r.lpNorm<Eigen::Infinity>() <= options.increment_tolerance) {
        break;  // the residual is at its rounding floor (axial stiffness EA/L is large)
      }
    }
  }
  result.converged = true;
  return result;
}

}  // namespace needlesteer::fem
