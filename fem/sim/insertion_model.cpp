#include "fem/sim/insertion_model.hpp"

#include <algorithm>
#include <sstream>

#include "config/config_error.hpp"
#include "fem/mesh/boundary.hpp"
#include "fem/sim/scenario_models.hpp"

namespace needlesteer::fem {

Eigen::Isometry3d InsertionModel::needle_base(const robot::JointVector& q_rad) const {
  return X_WR * chain.flange_pose(q_rad) * X_EB;
}

namespace {

// The first beam's block of its base node at rest (the stiffness of that node with the next one
// held), times kGhostScale: a short, stiff "ghost beam" holding the needle's base, see
// InsertionModel::base_stiffness. Stiffer means weaker coupling between chi and the other rows
// in W (faster Gauss-Seidel), and a ghost stiff enough to leave the needle's buckling load at
// Euler's within 1 % (insertion_tests); the price is a large share of chi's multiplier, which is
// discarded.
constexpr double kGhostScale = 1e4;

BlockTridiagonal::Block first_beam_base_block(const NeedleModel& needle) {
  const NeedleState rest = rest_state(needle);
  BeamVector g;
  BeamMatrix K;
  beam_element_tangent(needle.section, needle.elements.front(), rest.nodes[0], rest.nodes[1], g, K);
  const BlockTridiagonal::Block block = K.topLeftCorner<6, 6>();
  return 0.5 * kGhostScale * (block + block.transpose());
}

}  // namespace

namespace {

// The shaft holds an anchor every anchor spacing: as many as the constraint space has room for.
void require_anchor_room(const config::Scenario& scenario) {
  const double length_m = scenario.needle.length_m;
  const double spacing_m = scenario.interaction.anchor_spacing_m;
  if (length_m / spacing_m + 1.0 > kMaxAnchors) {
    std::ostringstream message;
    message << "interaction.anchor_spacing_m = " << spacing_m
            << ": the needle (needle.length_m = " << length_m << ") would hold "
            << static_cast<int>(length_m / spacing_m) + 1 << " anchors; a step holds at most "
            << kMaxAnchors << " (allowed: anchor_spacing_m >= needle.length_m / " << kMaxAnchors - 1
            << " = " << length_m / (kMaxAnchors - 1) << ")";
    throw config::ConfigError(message.str());
  }
}

}  // namespace

Anchor contact_anchor(const InsertionModel& model, const TipContact& contact, int id) {
  Anchor anchor;
  anchor.id = id;
  anchor.tet = model.surface.owner_tets[contact.surface.triangle];
  const Tet& tet = model.gel.mesh.tets[anchor.tet];
  for (int k = 0; k < 3; ++k) {
    const auto* const local =
        std::find(tet.begin(), tet.end(), contact.triangle[static_cast<std::size_t>(k)]);
    anchor.barycentric[local - tet.begin()] = contact.surface.barycentric[k];
  }
  return anchor;
}

InsertionModel make_insertion_model(const config::Scenario& scenario, TetMesh mesh,
                                    const InsertionOptions& options) {
  require_anchor_room(scenario);
  InsertionModel model;
  model.gel = make_gel_model(scenario.gel, std::move(mesh));
  model.surface = extract_boundary(model.gel.mesh);
  model.gel_rest_W = scenario.gel.X_WG * model.gel.mesh.rest_positions_G_m;
  model.chain = scenario.robot.chain;
  model.X_WR = scenario.robot.X_WR;
  model.X_EB = scenario.robot.X_EB;
  model.needle = make_needle_model(scenario.needle, model.needle_base(scenario.start.ik.q_rad));
  model.interaction = scenario.interaction;
  model.needle_yield_stress_Pa = scenario.needle.yield_stress_Pa;
  model.p_WEntry = scenario.start.p_WEntry;
  model.u_WPath = scenario.start.u_WPath;
  model.base_stiffness = first_beam_base_block(model.needle);
  model.options = options;
  return model;
}

InsertionData::InsertionData(const InsertionModel& model)
    : needle(rest_state(model.needle)),
      needle_next(needle),
      x_gel(model.gel_rest_W),
      gel_tangent(model.gel),
      K_needle(model.needle.node_count()),
      rest_locator(model.gel.mesh, model.gel_rest_W),
      surface_locator(model.surface, model.gel_rest_W) {
  anchors.reserve(kMaxAnchors);
  forces.reserve(kMaxConstraintRows);
  needle_workspace.reserve(6 * static_cast<Eigen::Index>(model.needle.node_count()));
  gel_workspace.reserve(model.gel.free_count);
  dx_gel_all.setZero(model.gel.dof_count());
}

}  // namespace needlesteer::fem
