// Corotational beams (validation.md section 1): rigid motions, the tangent against finite
// differences, small- and large-deflection cantilevers.
#include <random>

#include <Eigen/Geometry>

#include <catch2/catch.hpp>

#include "allocation_counter.hpp"
#include "fem/needle/beam_autodiff.hpp"
#include "fem/needle/corotational_beam.hpp"
#include "fem/needle/rotation_jacobian.hpp"

using namespace needlesteer::fem;

namespace {

// 20 G steel needle section (the default scenario's).
const BeamSection kSection = BeamSection::circular_tube(0.000454, 0.0003015, 200e9, 0.29);

Eigen::Matrix3d random_rotation(std::mt19937& rng, double max_angle = 3.1) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> angle(-max_angle, max_angle);
  const Eigen::Vector3d axis(normal(rng), normal(rng), normal(rng));
  return Eigen::AngleAxisd(angle(rng), axis.normalized()).toRotationMatrix();
}

BeamElementRest rest_along_z(double length) {
  BeamElementRest rest;
  rest.length_m = length;
  // Column 0 along the beam (z), then x and y.
  rest.R0 << 0, 1, 0, 0, 0, 1, 1, 0, 0;
  return rest;
}

struct Pair {
  BeamNodeState n1;
  BeamNodeState n2;
};

Pair moved(const Pair& p, const BeamVector& d) {
  Pair q = p;
  q.n1.x += d.segment<3>(0);
  q.n1.R = rotate_by_spin(d.segment<3>(3), p.n1.R);
  q.n2.x += d.segment<3>(6);
  q.n2.R = rotate_by_spin(d.segment<3>(9), p.n2.R);
  return q;
}

}  // namespace

TEST_CASE("Rigid motions of a beam element give zero force", "[needle]") {
  const BeamElementRest rest = rest_along_z(0.005);
  std::mt19937 rng(1);
  for (int sample = 0; sample < 100; ++sample) {
    const Eigen::Matrix3d Q = random_rotation(rng);
    const Eigen::Vector3d t(0.1, -0.2, 0.3);
    Pair p;
    p.n1.x = t;
    p.n2.x = t + Q * Eigen::Vector3d(0, 0, rest.length_m);
    p.n1.R = Q;
    p.n2.R = Q;
    const BeamVector g = beam_element_force(kSection, rest, p.n1, p.n2);
    // Force scale EA / L * L ~ 1e4 N: rounding leaves 1e-16 of that.
    CHECK(g.norm() < 1e-9);
    CHECK(beam_element_energy(kSection, rest, p.n1, p.n2) < 1e-20);
  }
}

namespace {

// A deformed element in a random orientation: its chord off the rest axis by about 0.06 rad, its
// nodes' rotations up to local_angle (rad) from the frame.
Pair deformed_pair(std::mt19937& rng, double local_angle) {
  std::normal_distribution<double> normal;
  const Eigen::Matrix3d Q = random_rotation(rng);
  Pair p;
  p.n1.x = Eigen::Vector3d(0.01, 0.02, 0.03);
  const Eigen::Vector3d chord(0.0003 * normal(rng), 0.0003 * normal(rng),
                              0.005 * (1 + 0.01 * normal(rng)));
  p.n2.x = p.n1.x + Q * chord;
  p.n1.R = Q * random_rotation(rng, local_angle);
  p.n2.R = Q * random_rotation(rng, local_angle);
  return p;
}

// Entries span EA/L (1e7 N/m) down to EI/L (1 N m): compare 3x3 blocks, each with its own scale.
void check_blocks_match(const BeamMatrix& K, const BeamMatrix& K_ref, double tolerance) {
  for (int bi = 0; bi < 4; ++bi) {
    for (int bj = 0; bj < 4; ++bj) {
      const Eigen::Matrix3d block = K.block<3, 3>(3 * bi, 3 * bj);
      const Eigen::Matrix3d block_ref = K_ref.block<3, 3>(3 * bi, 3 * bj);
      const double scale = std::max(block_ref.cwiseAbs().maxCoeff(), 1e-3);
      CHECK((block - block_ref).cwiseAbs().maxCoeff() <= tolerance * scale);
    }
  }
}

}  // namespace

TEST_CASE("The inverse left Jacobian of SO(3) and its derivative match finite differences",
          "[needle]") {
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  // Both sides of the series' switch at 0.5 rad, small angles and a large one.
  for (const double angle : {0.0, 1e-4, 0.1, 0.49, 0.51, 1.5, 2.8}) {
    const Eigen::Vector3d axis =
        Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    const Eigen::Vector3d theta = angle * axis;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    const Eigen::Matrix3d J_inv = inverse_left_jacobian(theta);
    const Eigen::Vector3d m(0.3, -1.1, 0.7);
    const Eigen::Matrix3d D = inverse_left_jacobian_transpose_derivative(theta, m);
    Eigen::Matrix3d J_inv_fd;
    Eigen::Matrix3d D_fd;
    const double h = 1e-6;
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d phi = h * Eigen::Vector3d::Unit(j);
      J_inv_fd.col(j) = (log_rotation<double>(rotate_by_spin(phi, R)) -
                         log_rotation<double>(rotate_by_spin(-phi, R))) /
                        (2 * h);
      D_fd.col(j) = (inverse_left_jacobian(theta + phi).transpose() * m -
                     inverse_left_jacobian(theta - phi).transpose() * m) /
                    (2 * h);
    }
    INFO("angle " << angle << "\nJ_inv\n"
                  << J_inv << "\nfd\n"
                  << J_inv_fd << "\nD\n"
                  << D << "\nfd\n"
                  << D_fd);
    CHECK((J_inv - J_inv_fd).cwiseAbs().maxCoeff() < 1e-8);
    CHECK((D - D_fd).cwiseAbs().maxCoeff() < 1e-8);
  }
}

TEST_CASE("Closed-form beam tangent matches automatic differentiation of the energy", "[needle]") {
  const BeamElementRest rest = rest_along_z(0.005);
  std::mt19937 rng(3);
  // Needle elements bend by a few hundredths of a radian; 0.8 rad takes the local rotations past
  // the series' switch of rotation_jacobian.cpp.
  for (const double local_angle : {0.02, 0.2, 0.8}) {
    for (int sample = 0; sample < 30; ++sample) {
      const Pair p = deformed_pair(rng, local_angle);
      BeamVector g;
      BeamMatrix K;
      beam_element_tangent(kSection, rest, p.n1, p.n2, g, K);
      BeamVector g_ad;
      BeamMatrix K_ad;
      beam_element_tangent_autodiff(kSection, rest, p.n1, p.n2, g_ad, K_ad);
      INFO("local angle " << local_angle << " sample " << sample << "\nK\n"
                          << K << "\nK_ad\n"
                          << K_ad);
      CHECK((g - g_ad).norm() <= 1e-10 * g_ad.norm());
      CHECK((beam_element_force(kSection, rest, p.n1, p.n2) - g_ad).norm() <= 1e-10 * g_ad.norm());
      CHECK((beam_element_force_autodiff(kSection, rest, p.n1, p.n2) - g_ad).norm() <=
            1e-12 * g_ad.norm());
      // The two agree to rounding: both are exact.
      check_blocks_match(K, K_ad, 1e-9);
    }
  }
}

TEST_CASE("Beam tangent matches finite differences of the force", "[needle]") {
  const BeamElementRest rest = rest_along_z(0.005);
  std::mt19937 rng(2);
  for (int sample = 0; sample < 50; ++sample) {
    const Pair p = deformed_pair(rng, 0.2);
    BeamVector g;
    BeamMatrix K;
    beam_element_tangent(kSection, rest, p.n1, p.n2, g, K);
    CHECK((g - beam_element_force(kSection, rest, p.n1, p.n2)).norm() <= 1e-12 * g.norm());
    BeamMatrix K_fd;
    for (int j = 0; j < 12; ++j) {
      const double h = j % 6 < 3 ? 1e-9 : 1e-7;  // metres, radians
      BeamVector d = BeamVector::Zero();
      d[j] = h;
      const Pair plus = moved(p, d);
      const Pair minus = moved(p, -d);
      K_fd.col(j) = (beam_element_force(kSection, rest, plus.n1, plus.n2) -
                     beam_element_force(kSection, rest, minus.n1, minus.n2)) /
                    (2 * h);
    }
    INFO("sample " << sample << "\nK\n" << K << "\nK_fd\n" << K_fd);
    check_blocks_match(K, K_fd, 1e-5);
  }
}

#include <Eigen/Dense>

#include "fem/needle/needle_statics.hpp"

namespace {

constexpr double kLength = 0.12;

struct Cantilever {
  double w_over_L = 0.0;
  double u_over_L = 0.0;
  double tip_rotation = 0.0;
  int iterations = 0;
  BendingStress stress;
};

// The needle clamped at its base (along z of a rotated, shifted base frame), dead tip load P
// along x of the base frame, P = alpha E I / L^2.
Cantilever cantilever(double alpha, int elements, int load_steps) {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  X_WB.translation() << 0.3, 0.0, 0.2;
  const NeedleModel model = make_needle_model(kLength, kSection, elements, X_WB);
  const double P = alpha * kSection.bending_stiffness_Nm2() / (kLength * kLength);
  Eigen::VectorXd f_ext = Eigen::VectorXd::Zero(6 * model.node_count());
  f_ext.segment<3>(6 * (model.node_count() - 1)) = P * X_WB.linear().col(0);
  NeedleStaticOptions options;
  options.load_steps = load_steps;
  options.residual_tolerance = 1e-9 * std::max(P, 1e-3);
  const NeedleStaticResult result = solve_needle_static(model, rest_state(model), f_ext, options);
  INFO(result.failure);
  REQUIRE(result.converged);
  const Eigen::Vector3d tip_B = X_WB.inverse() * result.state.tip();
  const Eigen::Vector3d axis_B = X_WB.linear().transpose() * tip_direction(model, result.state);
  return {tip_B.x() / kLength, (kLength - tip_B.z()) / kLength, std::atan2(axis_B.x(), axis_B.z()),
          result.iterations, needle_max_bending_stress(model, result.state)};
}

}  // namespace

TEST_CASE("A rigidly moved needle has no internal force", "[needle]") {
  const NeedleModel model = make_needle_model(kLength, kSection, 24, Eigen::Isometry3d::Identity());
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() =
      Eigen::AngleAxisd(2.0, Eigen::Vector3d(0.3, 1, -0.2).normalized()).toRotationMatrix();
  X_WB.translation() << 0.1, 0.2, -0.3;
  const NeedleState state = rigidly_placed(model, X_WB);
  // Rounding of positions (1e-16 x 0.4 m) times the axial stiffness EA/L0 (1.4e7 N/m) is 1e-9 N.
  CHECK(needle_internal_forces(model, state).norm() < 1e-8);
  CHECK((state.tip() - X_WB * Eigen::Vector3d(0, 0, kLength)).norm() < 1e-15);
}

TEST_CASE("Block-tridiagonal solver agrees with a dense LU", "[needle][solve]") {
  std::mt19937 rng(9);
  std::normal_distribution<double> normal;
  BlockTridiagonal A(7);
  for (int i = 0; i < 7; ++i) {
    A.diagonal(i) = BlockTridiagonal::Block::NullaryExpr([&] { return normal(rng); }) +
                    20.0 * BlockTridiagonal::Block::Identity();
    if (i < 6) {
      A.lower(i) = BlockTridiagonal::Block::NullaryExpr([&] { return normal(rng); });
      A.upper(i) = BlockTridiagonal::Block::NullaryExpr([&] { return normal(rng); });
    }
  }
  Eigen::MatrixXd dense(42, 42);
  for (int j = 0; j < 42; ++j) {
    dense.col(j) = A.multiply(Eigen::VectorXd::Unit(42, j));
  }
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(42, -1, 2);
  Eigen::VectorXd x = b;
  REQUIRE(A.factorize());
  A.solve(x);
  CHECK((x - dense.partialPivLu().solve(b)).norm() < 1e-12 * x.norm());
}

TEST_CASE("Small-deflection cantilever: w = P L^3 / (3 E I), rotation P L^2 / (2 E I)",
          "[needle][cantilever]") {
  // Cubic bending shape functions make a tip-loaded cantilever exact at small load; the
  // geometric nonlinearity at alpha = 1e-4 changes w by ~alpha^2 relative.
  const double alpha = 1e-4;
  const Cantilever c = cantilever(alpha, 12, 1);
  CHECK(c.w_over_L == Approx(alpha / 3.0).epsilon(1e-6));
  CHECK(c.tip_rotation == Approx(alpha / 2.0).epsilon(1e-6));
  // The moment P (L - s) is linear, which the cubic elements hold exactly: the largest bending
  // stress is at the clamp, P L r / I.
  const double P = alpha * kSection.bending_stiffness_Nm2() / (kLength * kLength);
  CHECK(c.stress.element == 0);
  CHECK(c.stress.stress_Pa ==
        Approx(P * kLength * kSection.outer_radius_m / kSection.second_moment_m4).epsilon(1e-5));
}

TEST_CASE("Large-deflection cantilever matches the elastica within 0.5 % (Mattiasson 1981)",
          "[needle][cantilever]") {
  struct Reference {
    double alpha, w_over_L, u_over_L;
  };
  for (const Reference ref : {Reference{1, 0.30172, 0.05643}, Reference{2, 0.49346, 0.16064},
                              Reference{5, 0.71379, 0.38763}, Reference{10, 0.81061, 0.55500}}) {
    const Cantilever c = cantilever(ref.alpha, 24, 10);
    INFO("alpha " << ref.alpha << ": w/L " << c.w_over_L << " u/L " << c.u_over_L << ", "
                  << c.iterations << " Newton iterations");
    CHECK(c.w_over_L == Approx(ref.w_over_L).epsilon(0.005));
    CHECK(c.u_over_L == Approx(ref.u_over_L).epsilon(0.005));
    if (ref.alpha == 1) {
      CHECK(c.tip_rotation == Approx(0.46135).epsilon(0.005));
    }
  }
}

TEST_CASE("The needle tangent assembly and its solve allocate nothing", "[needle][realtime]") {
  const NeedleModel model = make_needle_model(kLength, kSection, 24, Eigen::Isometry3d::Identity());
  NeedleState state = rest_state(model);
  for (std::size_t i = 1; i < state.nodes.size(); ++i) {  // a bent, twisted needle
    const double s = static_cast<double>(i) / 24.0;
    state.nodes[i].x += Eigen::Vector3d(0.01 * s * s, -0.004 * s, 0.0);
    state.nodes[i].R =
        rotate_by_spin(Eigen::Vector3d(0.1 * s, 0.2 * s, 0.05 * s), state.nodes[i].R);
  }
  BlockTridiagonal K(model.node_count() - 1);
  Eigen::VectorXd g(6 * model.node_count());
  Eigen::VectorXd x(6 * (model.node_count() - 1));
  assemble_needle_tangent(model, state, K, g);  // warm-up
  double sink = 0.0;
  const needlesteer::testing::AllocationScope scope;
  for (int k = 0; k < 10; ++k) {
    assemble_needle_tangent(model, state, K, g);
    REQUIRE(K.factorize());
    x = g.tail(x.size());
    K.solve(x);
    sink += x.norm() + needle_max_bending_stress(model, state).stress_Pa;
  }
  CHECK(scope.allocations() == 0);
  CHECK(sink > 0.0);
}
