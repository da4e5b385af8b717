// Constraint compliance W = H K^-1 H^T (eq. 10) against dense inverses.
#include <random>

#include <Eigen/Dense>

#include <catch2/catch.hpp>

#include "fem/constraint/compliance.hpp"
#include "fem/gel/gel_model.hpp"
#include "fem/mesh/box_mesh.hpp"
#include "fem/needle/needle_statics.hpp"

using namespace needlesteer::fem;

TEST_CASE("Gel compliance of anchor-like rows matches a dense inverse",
          "[constraint][compliance]") {
  const Eigen::Vector3d size(0.04, 0.03, 0.05);
  const std::vector<DirichletBox> bottom{
      {Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, -1e-9), Eigen::Vector3d(1, 1, 1e-9)),
       {true, true, true}}};
  const GelModel model =
      make_gel_model(make_box_mesh(size, choose_box_resolution(size, 200)), 20e3, 0.45, bottom);
  const GelAssembly assembly(model);
  SymmetricLower K = assembly.pattern();
  Eigen::VectorXd f;
  assembly.assemble(model, model.mesh.rest_positions_G_m, Tangent::corotated, K, f);
  SparseCholesky cholesky;
  cholesky.analyze(K);
  REQUIRE(cholesky.factorize(K).ok);

  // 9 rows: 3 anchors (all directions) at random material points, including fixed-node tets.
  std::mt19937 rng(12);
  std::uniform_int_distribution<std::size_t> pick(0, model.mesh.tet_count() - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Triplet<double, int>> entries;
  for (int anchor = 0; anchor < 3; ++anchor) {
    const Tet& t = model.mesh.tets[pick(rng)];
    Eigen::Vector4d w(unit(rng), unit(rng), unit(rng), unit(rng));
    w /= w.sum();
    for (int c = 0; c < 3; ++c) {
      for (int a = 0; a < 4; ++a) {
        entries.emplace_back(3 * anchor + c, 3 * t[static_cast<std::size_t>(a)] + c, w[a]);
      }
    }
  }
  ConstraintJacobian H(9, model.dof_count());
  H.setFromTriplets(entries.begin(), entries.end());
  ComplianceWorkspace workspace;
  ConstraintMatrix W;
  gel_compliance(view_of(H), model.free_index, cholesky, workspace, W);

  // Dense reference over the free dofs.
  const Eigen::MatrixXd K_dense = Eigen::MatrixXd(K).selfadjointView<Eigen::Lower>();
  Eigen::MatrixXd H_free = Eigen::MatrixXd::Zero(9, model.free_count);
  for (int k = 0; k < H.outerSize(); ++k) {
    for (ConstraintJacobian::InnerIterator it(H, k); it; ++it) {
      const int free = model.free_index[static_cast<std::size_t>(it.col())];
      if (free >= 0) {
        H_free(it.row(), free) += it.value();
      }
    }
  }
  const Eigen::MatrixXd W_ref = H_free * K_dense.llt().solve(H_free.transpose());
  CHECK((W - W_ref).norm() <= 1e-10 * W_ref.norm());
  CHECK((W - W.transpose()).norm() == 0.0);
  CHECK(W.llt().info() == Eigen::Success);
}

TEST_CASE("Needle compliance matches a dense inverse of the block-tridiagonal tangent",
          "[constraint][compliance]") {
  const NeedleModel model =
      make_needle_model(0.12, BeamSection::circular_tube(0.000454, 0.0003015, 200e9, 0.29), 10,
                        Eigen::Isometry3d::Identity());
  BlockTridiagonal K(model.node_count() - 1);
  Eigen::VectorXd g;
  assemble_needle_tangent(model, rest_state(model), K, g);
  const int n = 6 * K.block_count();
  Eigen::MatrixXd K_dense(n, n);
  for (int j = 0; j < n; ++j) {
    K_dense.col(j) = K.multiply(Eigen::VectorXd::Unit(n, j));
  }
  REQUIRE(K.factorize());
  // Lateral rows at the tip and at a shaft point halfway between two nodes.
  ConstraintJacobian H(3, n);
  std::vector<Eigen::Triplet<double, int>> entries{
      {0, n - 6, 1.0}, {1, n - 5, 1.0}, {2, 6 * 4 + 0, 0.5}, {2, 6 * 5 + 0, 0.5}};
  H.setFromTriplets(entries.begin(), entries.end());
  ComplianceWorkspace workspace;
  ConstraintMatrix W;
  needle_compliance(view_of(H), K, workspace, W);
  const Eigen::MatrixXd Hd = Eigen::MatrixXd(H);
  const Eigen::MatrixXd W_ref = Hd * K_dense.partialPivLu().solve(Hd.transpose());
  CHECK((W - W_ref).norm() <= 1e-9 * W_ref.norm());
  // Tip compliance of a cantilever: L^3 / (3 E I).
  const double EI = model.section.bending_stiffness_Nm2();
  CHECK(W(0, 0) == Approx(std::pow(0.12, 3) / (3 * EI)).epsilon(1e-9));
}
