// Corotational tetrahedra against references (validation.md section 2): rigid motions give no
// force, the patch test, the tangent against finite differences, and a prism in uniaxial tension.
#include <random>

#include <Eigen/Geometry>

#include <catch2/catch.hpp>

#include "fem/gel/gel_statics.hpp"
#include "fem/mesh/boundary.hpp"
#include "fem/mesh/box_mesh.hpp"

using namespace needlesteer::fem;

namespace {

constexpr double kE = 20e3;
constexpr double kNu = 0.45;

Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  const Eigen::Vector3d axis(normal(rng), normal(rng), normal(rng));
  std::uniform_real_distribution<double> angle(-3.1, 3.1);
  return Eigen::AngleAxisd(angle(rng), axis.normalized()).toRotationMatrix();
}

std::array<Eigen::Vector3d, 4> random_tet(std::mt19937& rng) {
  std::uniform_real_distribution<double> coordinate(-0.005, 0.005);
  std::array<Eigen::Vector3d, 4> X{Eigen::Vector3d::Zero(), Eigen::Vector3d(0.01, 0, 0),
                                   Eigen::Vector3d(0, 0.01, 0), Eigen::Vector3d(0, 0, 0.01)};
  for (auto& p : X) {
    p += Eigen::Vector3d(coordinate(rng), coordinate(rng), coordinate(rng)) * 0.3;
  }
  return X;
}

TetVector stack(const std::array<Eigen::Vector3d, 4>& x) {
  TetVector v;
  for (int a = 0; a < 4; ++a) {
    v.segment<3>(3 * a) = x[static_cast<std::size_t>(a)];
  }
  return v;
}

std::array<Eigen::Vector3d, 4> unstack(const TetVector& v) {
  return {v.segment<3>(0), v.segment<3>(3), v.segment<3>(6), v.segment<3>(9)};
}

TetVector force_at(const TetRestShape& rest, const Lame& lame, const TetVector& x) {
  const Eigen::Matrix3d F = deformation_gradient(rest, unstack(x));
  return internal_force(rest, lame, polar_rotation(F), F);
}

// Central differences of the internal force: truncation ~h^2 f''' and rounding ~1e-16 |f| / h.
TetMatrix finite_difference_tangent(const TetRestShape& rest, const Lame& lame,
                                    const TetVector& x) {
  constexpr double h = 1e-8;  // 1e-6 of the element size
  TetMatrix K;
  for (int j = 0; j < 12; ++j) {
    TetVector plus = x;
    TetVector minus = x;
    plus[j] += h;
    minus[j] -= h;
    K.col(j) = (force_at(rest, lame, plus) - force_at(rest, lame, minus)) / (2 * h);
  }
  return K;
}

// Nodes on the box faces (within tol of a face).
std::vector<DirichletBox> box_faces(const Eigen::Vector3d& size) {
  const double t = 1e-9;
  std::vector<DirichletBox> faces;
  for (int axis = 0; axis < 3; ++axis) {
    for (const double at : {0.0, size[axis]}) {
      Eigen::Vector3d lo = -Eigen::Vector3d::Constant(t);
      Eigen::Vector3d hi = size + Eigen::Vector3d::Constant(t);
      lo[axis] = at - t;
      hi[axis] = at + t;
      faces.push_back({Eigen::AlignedBox3d(lo, hi), {true, true, true}});
    }
  }
  return faces;
}

}  // namespace

TEST_CASE("Rigid motions of a corotational tetrahedron give zero force", "[gel]") {
  const Lame lame = Lame::from_young_poisson(kE, kNu);
  std::mt19937 rng(1);
  for (int sample = 0; sample < 200; ++sample) {
    const auto X = random_tet(rng);
    const TetRestShape rest = make_rest_shape(X);
    const Eigen::Matrix3d Q = random_rotation(rng);
    const Eigen::Vector3d t(0.3, -0.2, 0.1);
    std::array<Eigen::Vector3d, 4> x;
    for (int a = 0; a < 4; ++a) {
      x[static_cast<std::size_t>(a)] = Q * X[static_cast<std::size_t>(a)] + t;
    }
    const Eigen::Matrix3d F = deformation_gradient(rest, x);
    const Eigen::Matrix3d R = polar_rotation(F);
    CHECK((R - Q).norm() < 1e-10);
    // Force scale E * V / size ~ 20e3 * 1.7e-7 / 0.01 = 3e-1 N; rounding leaves ~1e-16 of it.
    CHECK(internal_force(rest, lame, R, F).norm() < 1e-12);
  }
}

TEST_CASE("Consistent tangent matches finite differences of the internal force", "[gel]") {
  const Lame lame = Lame::from_young_poisson(kE, kNu);
  std::mt19937 rng(2);
  std::normal_distribution<double> normal;
  for (int sample = 0; sample < 100; ++sample) {
    const auto X = random_tet(rng);
    const TetRestShape rest = make_rest_shape(X);
    Eigen::Matrix3d A;
    for (int i = 0; i < 9; ++i) {
      A.data()[i] = 0.15 * normal(rng);  // strains of ~15 % on top of a large rotation
    }
    const Eigen::Matrix3d F_target = random_rotation(rng) * (Eigen::Matrix3d::Identity() + A);
    std::array<Eigen::Vector3d, 4> x;
    for (int a = 0; a < 4; ++a) {
      x[static_cast<std::size_t>(a)] = F_target * X[static_cast<std::size_t>(a)];
    }
    const Eigen::Matrix3d F = deformation_gradient(rest, x);
    const Eigen::Matrix3d R = polar_rotation(F);
    const TetMatrix K = consistent_stiffness(rest, lame, R, F);
    const TetMatrix K_fd = finite_difference_tangent(rest, lame, stack(x));
    INFO("sample " << sample);
    // Rounding of the differences: 1e-16 * |f| / h ~ 1e-9 against entries ~ E V / L^2 ~ 30.
    CHECK((K - K_fd).cwiseAbs().maxCoeff() <= 1e-6 * K.cwiseAbs().maxCoeff());
    CHECK((K - K.transpose()).cwiseAbs().maxCoeff() <= 1e-10 * K.cwiseAbs().maxCoeff());
  }
}

TEST_CASE("The paper's stiffness (eq. 1) is exact at strain-free rotated states", "[gel]") {
  const Lame lame = Lame::from_young_poisson(kE, kNu);
  std::mt19937 rng(3);
  const auto X = random_tet(rng);
  const TetRestShape rest = make_rest_shape(X);
  const Eigen::Matrix3d Q = random_rotation(rng);
  std::array<Eigen::Vector3d, 4> x;
  for (int a = 0; a < 4; ++a) {
    x[static_cast<std::size_t>(a)] = Q * X[static_cast<std::size_t>(a)];
  }
  const TetMatrix K =
      corotated_stiffness(rest, lame, polar_rotation(deformation_gradient(rest, x)));
  const TetMatrix K_fd = finite_difference_tangent(rest, lame, stack(x));
  CHECK((K - K_fd).cwiseAbs().maxCoeff() <= 1e-6 * K.cwiseAbs().maxCoeff());
}

TEST_CASE("Inverted and flat elements give finite forces and tangents", "[gel]") {
  const Lame lame = Lame::from_young_poisson(kE, kNu);
  std::mt19937 rng(4);
  const auto X = random_tet(rng);
  const TetRestShape rest = make_rest_shape(X);
  for (const double squash : {0.0, -0.5}) {  // flat, then inverted through its last axis
    const Eigen::Matrix3d F = Eigen::Vector3d(1.0, 1.0, squash).asDiagonal();
    std::array<Eigen::Vector3d, 4> x;
    for (int a = 0; a < 4; ++a) {
      x[static_cast<std::size_t>(a)] = F * X[static_cast<std::size_t>(a)];
    }
    const Eigen::Matrix3d Fx = deformation_gradient(rest, x);
    const Eigen::Matrix3d R = polar_rotation(Fx);
    CHECK(R.determinant() == Approx(1.0));
    CHECK(internal_force(rest, lame, R, Fx).allFinite());
    CHECK(consistent_stiffness(rest, lame, R, Fx).allFinite());
    // The restoring force pushes an inverted element back: the work of f on the inversion
    // direction has the sign of the volume change needed.
    const TetVector f = internal_force(rest, lame, R, Fx);
    double work = 0.0;
    for (int a = 0; a < 4; ++a) {
      work += f.segment<3>(3 * a).z() * X[static_cast<std::size_t>(a)].z();
    }
    CHECK(work < 0.0);
  }
}

TEST_CASE("Patch test: an affine field on the boundary is reproduced inside", "[gel]") {
  const Eigen::Vector3d size(0.04, 0.03, 0.05);
  TetMesh mesh = make_box_mesh(size, choose_box_resolution(size, 600));
  const GelModel model = make_gel_model(mesh, kE, kNu, box_faces(size));
  REQUIRE(model.free_count > 0);
  Eigen::Matrix3d A;
  A << 0.05, 0.02, -0.01, 0.03, -0.04, 0.02, 0.01, 0.015, 0.06;  // a general 5 % strain
  const Eigen::Matrix3d Q =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d b(0.01, -0.02, 0.005);
  const Eigen::Matrix3Xd affine =
      ((Q * (Eigen::Matrix3d::Identity() + A)) * model.mesh.rest_positions_G_m).colwise() + b;
  Eigen::Matrix3Xd x_start = model.mesh.rest_positions_G_m;
  for (std::size_t dof = 0; dof < model.free_index.size(); ++dof) {
    if (model.free_index[dof] < 0) {
      x_start.data()[dof] = affine.data()[dof];  // prescribed boundary positions
    }
  }
  StaticOptions options;
  options.residual_tolerance_N = 1e-12;
  const StaticResult result =
      solve_gel_static(model, x_start, Eigen::VectorXd::Zero(model.dof_count()), options);
  INFO(result.failure);
  REQUIRE(result.converged);
  // Exact up to the Newton tolerance: 1e-12 N over a stiffness ~E h ~ 100 N/m is 1e-14 m.
  CHECK((result.x - affine).cwiseAbs().maxCoeff() < 1e-11);
  CHECK(result.iterations <= 8);
}

TEST_CASE("Prism in uniaxial tension with roller supports: u = F L / (E A), contraction -nu",
          "[gel]") {
  const double L = 0.1;
  const double a = 0.02;
  const Eigen::Vector3d size(L, a, a);
  const double t = 1e-9;
  // Rollers: each symmetry plane holds only its normal component.
  const std::vector<DirichletBox> rollers{
      {Eigen::AlignedBox3d(Eigen::Vector3d(-t, -t, -t), Eigen::Vector3d(t, a + t, a + t)),
       {true, false, false}},
      {Eigen::AlignedBox3d(Eigen::Vector3d(-t, -t, -t), Eigen::Vector3d(L + t, t, a + t)),
       {false, true, false}},
      {Eigen::AlignedBox3d(Eigen::Vector3d(-t, -t, -t), Eigen::Vector3d(L + t, a + t, t)),
       {false, false, true}},
  };
  for (const int target : {600, 1500}) {
    const GelModel model =
        make_gel_model(make_box_mesh(size, choose_box_resolution(size, target)), kE, kNu, rollers);
    // A uniform traction on x = L, as consistent nodal loads: a third of each triangle's force.
    const double force_N = kE * a * a * 1e-3;  // 0.1 % strain
    Eigen::VectorXd f_ext = Eigen::VectorXd::Zero(model.dof_count());
    for (const Triangle& tri : extract_boundary(model.mesh).triangles) {
      const Eigen::Vector3d p0 = model.mesh.node(tri[0]);
      const Eigen::Vector3d p1 = model.mesh.node(tri[1]);
      const Eigen::Vector3d p2 = model.mesh.node(tri[2]);
      if (std::min({p0.x(), p1.x(), p2.x()}) > L - t) {
        const double area = 0.5 * (p1 - p0).cross(p2 - p0).norm();
        for (const NodeIndex n : tri) {
          f_ext[3 * n] += force_N * area / (a * a) / 3.0;
        }
      }
    }
    StaticOptions options;
    options.residual_tolerance_N = 1e-10 * force_N;  // rounding leaves ~1e-11 of the load
    const StaticResult result =
        solve_gel_static(model, model.mesh.rest_positions_G_m, f_ext, options);
    INFO(result.failure);
    REQUIRE(result.converged);
    const double strain = force_N / (kE * a * a);
    const Eigen::Matrix3Xd u = result.x - model.mesh.rest_positions_G_m;
    for (NodeIndex n = 0; n < model.mesh.node_count(); ++n) {
      const Eigen::Vector3d X = model.mesh.node(n);
      // Homogeneous state: u = (strain x, -nu strain y, -nu strain z), to solver tolerance.
      const Eigen::Vector3d expected(strain * X.x(), -kNu * strain * X.y(), -kNu * strain * X.z());
      CHECK((u.col(n) - expected).norm() < 1e-10 * strain * L);
    }
  }
}

#include "allocation_counter.hpp"

TEST_CASE("Gel assembly fills the prebuilt pattern without allocating", "[gel][realtime]") {
  const Eigen::Vector3d size(0.08, 0.06, 0.10);
  const std::vector<DirichletBox> bottom{
      {Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, -1e-9), Eigen::Vector3d(1, 1, 1e-9)),
       {true, true, true}}};
  const GelModel model =
      make_gel_model(make_box_mesh(size, choose_box_resolution(size, 600)), kE, kNu, bottom);
  const GelAssembly assembly(model);
  SymmetricLower K = assembly.pattern();
  Eigen::VectorXd f_int(model.dof_count());
  Eigen::Matrix3Xd x = model.mesh.rest_positions_G_m;
  x.row(2) *= 0.98;  // a 2 % compression
  assembly.assemble(model, x, Tangent::consistent, K, f_int);
  const Eigen::Index nonzeros = K.nonZeros();
  const needlesteer::testing::AllocationScope scope;
  assembly.assemble(model, x, Tangent::consistent, K, f_int);
  assembly.assemble(model, x, Tangent::corotated, K, f_int);
  CHECK(scope.allocations() == 0);
  CHECK(K.nonZeros() == nonzeros);
  CHECK(f_int.norm() > 0.0);
}
