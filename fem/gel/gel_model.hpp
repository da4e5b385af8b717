#pragma once
// The gel's finite-element model (immutable after construction): mesh, rest shapes, material and
// Dirichlet conditions, plus the assembly of its tangent stiffness into a sparse matrix whose
// pattern is built once and filled through precomputed scatter indices.
#include <vector>

#include <Eigen/Geometry>

#include "fem/gel/corotational_tet.hpp"
#include "fem/mesh/tet_mesh.hpp"
#include "fem/solve/sparse_cholesky.hpp"

namespace needlesteer::fem {

/// Nodes whose rest position lies in box_G_m have the marked displacement components fixed.
struct DirichletBox {
  Eigen::AlignedBox3d box_G_m;
  std::array<bool, 3> components{true, true, true};
};

struct GelModel {
  TetMesh mesh;
  std::vector<TetRestShape> rest;
  Lame lame;
  /// Per dof (3 per node, node-major): its index among the free dofs, or -1 when fixed.
  std::vector<int> free_index;
  int free_count = 0;

  [[nodiscard]] Eigen::Index dof_count() const { return 3 * mesh.rest_positions_G_m.cols(); }
};

/// Builds the model; throws MeshError for a bad mesh or when the Dirichlet boxes hold no node.
GelModel make_gel_model(TetMesh mesh, double young_modulus_Pa, double poisson_ratio,
                        const std::vector<DirichletBox>& fixed);

enum class Tangent {
  corotated,   ///< R K0 R^T, the paper's eq. (1)
  consistent,  ///< the exact derivative of the internal force (quadratic Newton convergence)
};

class GelAssembly {
 public:
  explicit GelAssembly(const GelModel& model);

  /// K (free dofs, lower triangle, the pattern's shape) and f_int (all dofs) at positions x.
  /// Allocation-free once K and f_int have their sizes.
  void assemble(const GelModel& model, const Eigen::Matrix3Xd& x, Tangent tangent,
                SymmetricLower& K, Eigen::VectorXd& f_int) const;
  /// f_int only.
  static void internal_forces(const GelModel& model, const Eigen::Matrix3Xd& x,
                              Eigen::VectorXd& f_int);

  /// The sparsity pattern (zero values): copy it once to get a matrix to assemble into.
  [[nodiscard]] const SymmetricLower& pattern() const { return pattern_; }

 private:
  SymmetricLower pattern_;
  std::vector<int> scatter_;  // 144 per element, index into pattern_'s values or -1
};

}  // namespace needlesteer::fem
