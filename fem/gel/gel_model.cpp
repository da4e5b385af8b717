#include "fem/gel/gel_model.hpp"

#include <algorithm>

#include "fem/mesh/mesh_quality.hpp"

namespace needlesteer::fem {

namespace {

std::array<Eigen::Vector3d, 4> element_positions(const Eigen::Matrix3Xd& x, const Tet& t) {
  return {x.col(t[0]), x.col(t[1]), x.col(t[2]), x.col(t[3])};
}

// Element e's deformation gradient and rotation at x; its internal force added into f_int.
struct ElementState {
  Eigen::Matrix3d F;
  Eigen::Matrix3d R;
};

ElementState add_element_force(const GelModel& model, const Eigen::Matrix3Xd& x, std::size_t e,
                               Eigen::VectorXd& f_int) {
  const Tet& t = model.mesh.tets[e];
  ElementState state;
  state.F = deformation_gradient(model.rest[e], element_positions(x, t));
  state.R = polar_rotation(state.F);
  const TetVector f = internal_force(model.rest[e], model.lame, state.R, state.F);
  for (std::size_t a = 0; a < 4; ++a) {
    f_int.segment<3>(3 * t[a]) += f.segment<3>(3 * static_cast<Eigen::Index>(a));
  }
  return state;
}

int element_dof(const Tet& t, int local) {
  return 3 * t[static_cast<std::size_t>(local / 3)] + local % 3;
}

}  // namespace

GelModel make_gel_model(TetMesh mesh, double young_modulus_Pa, double poisson_ratio,
                        const std::vector<DirichletBox>& fixed) {
  check_mesh(mesh, "gel mesh");
  GelModel model;
  model.lame = Lame::from_young_poisson(young_modulus_Pa, poisson_ratio);
  model.rest.reserve(mesh.tets.size());
  for (const Tet& t : mesh.tets) {
    model.rest.push_back(make_rest_shape(element_positions(mesh.rest_positions_G_m, t)));
  }
  model.free_index.assign(3 * static_cast<std::size_t>(mesh.node_count()), 0);
  int fixed_count = 0;
  for (NodeIndex n = 0; n < mesh.node_count(); ++n) {
    for (const DirichletBox& region : fixed) {
      if (!region.box_G_m.contains(mesh.node(n))) {
        continue;
      }
      for (std::size_t c = 0; c < 3; ++c) {
        auto& index = model.free_index[3 * static_cast<std::size_t>(n) + c];
        if (region.components[c] && index == 0) {
          index = -1;
          ++fixed_count;
        }
      }
    }
  }
  if (fixed_count == 0) {
    throw MeshError("gel mesh: no node lies in a fixed region: the gel would float");
  }
  for (int& index : model.free_index) {
    index = index < 0 ? -1 : model.free_count++;
  }
  model.mesh = std::move(mesh);
  return model;
}

GelAssembly::GelAssembly(const GelModel& model) {
  std::vector<Eigen::Triplet<double, int>> entries;
  entries.reserve(model.mesh.tets.size() * 78);
  for (const Tet& t : model.mesh.tets) {
    for (int i = 0; i < 12; ++i) {
      for (int j = 0; j < 12; ++j) {
        const int r = model.free_index[static_cast<std::size_t>(element_dof(t, i))];
        const int c = model.free_index[static_cast<std::size_t>(element_dof(t, j))];
        if (r >= 0 && c >= 0 && r >= c) {
          entries.emplace_back(r, c, 0.0);
        }
      }
    }
  }
  pattern_.resize(model.free_count, model.free_count);
  pattern_.setFromTriplets(entries.begin(), entries.end());
  pattern_.makeCompressed();
  // Scatter: for each element entry, its position in the compressed value array.
  scatter_.assign(model.mesh.tets.size() * 144, -1);
  for (std::size_t e = 0; e < model.mesh.tets.size(); ++e) {
    for (int i = 0; i < 12; ++i) {
      for (int j = 0; j < 12; ++j) {
        const int r =
            model.free_index[static_cast<std::size_t>(element_dof(model.mesh.tets[e], i))];
        const int c =
            model.free_index[static_cast<std::size_t>(element_dof(model.mesh.tets[e], j))];
        if (r < 0 || c < 0 || r < c) {
          continue;
        }
        const int* begin = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[c];
        const int* end = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[c + 1];
        scatter_[e * 144 + static_cast<std::size_t>(12 * i + j)] =
            static_cast<int>(std::lower_bound(begin, end, r) - pattern_.innerIndexPtr());
      }
    }
  }
}

void GelAssembly::internal_forces(const GelModel& model, const Eigen::Matrix3Xd& x,
                                  Eigen::VectorXd& f_int) {
  f_int.setZero(model.dof_count());
  for (std::size_t e = 0; e < model.mesh.tets.size(); ++e) {
    add_element_force(model, x, e, f_int);
  }
}

void GelAssembly::assemble(const GelModel& model, const Eigen::Matrix3Xd& x, Tangent tangent,
                           SymmetricLower& K, Eigen::VectorXd& f_int) const {
  f_int.setZero(model.dof_count());
  std::fill(K.valuePtr(), K.valuePtr() + K.nonZeros(), 0.0);
  double* values = K.valuePtr();
  for (std::size_t e = 0; e < model.mesh.tets.size(); ++e) {
    const ElementState state = add_element_force(model, x, e, f_int);
    const TetMatrix Ke = tangent == Tangent::consistent
                             ? consistent_stiffness(model.rest[e], model.lame, state.R, state.F)
                             : corotated_stiffness(model.rest[e], model.lame, state.R);
    const int* scatter = scatter_.data() + e * 144;
    for (int i = 0; i < 12; ++i) {
      for (int j = 0; j < 12; ++j) {
        const int slot = scatter[12 * i + j];
        if (slot >= 0) {
          values[slot] += Ke(i, j);
        }
      }
    }
  }
}

}  // namespace needlesteer::fem
