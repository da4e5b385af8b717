#include "fem/sim/insertion_model.hpp"

#include <algorithm>
#include <stdexcept>

#include "fem/mesh/boundary.hpp"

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

double anchors_needed(double needle_length_m, double anchor_spacing_m) {
  return needle_length_m / anchor_spacing_m + 1.0;
}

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

InsertionModel make_insertion_model(const InsertionParameters& parameters, TetMesh mesh,
                                    const InsertionOptions& options) {
  if (anchors_needed(parameters.needle.length_m, parameters.interaction.anchor_spacing_m) >
      kMaxAnchors) {
    throw std::invalid_argument("the needle would hold more anchors than a step has room for");
  }
  InsertionModel model;
  model.gel = make_gel_model(parameters.gel, std::move(mesh));
  model.surface = extract_boundary(model.gel.mesh);
  model.gel_rest_W = parameters.gel.X_WG * model.gel.mesh.rest_positions_G_m;
  model.chain = parameters.chain;
  model.X_WR = parameters.X_WR;
  model.X_EB = parameters.X_EB;
  model.needle = make_needle_model(parameters.needle, model.needle_base(parameters.q_start_rad));
  model.interaction = parameters.interaction;
  model.needle_yield_stress_Pa = parameters.needle.yield_stress_Pa;
  model.p_WEntry = parameters.p_WEntry;
  model.u_WPath = parameters.u_WPath;
  model.base_stiffness = first_beam_base_block(model.needle);
  model.options = options;
  return model;
}

Eigen::Isometry3d needle_base(const InsertionModel& model, const InsertionData& data,
                              const robot::JointVector& q_rad) {
  return data.X_MW * model.needle_base(q_rad);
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
