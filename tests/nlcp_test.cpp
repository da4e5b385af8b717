// The constraint solver (eq. 11) against independent references: active-set enumeration for
// frictionless problems, analytic single contacts, and the Coulomb and Signorini conditions
// checked directly on random coupled problems.
#include <limits>
#include <random>

#include <Eigen/Dense>

#include <catch2/catch.hpp>

#include "allocation_counter.hpp"
#include "fem/constraint/nlcp_solver.hpp"

using namespace needlesteer::fem;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A random compliance W = A A^T + 0.05 I (SPD, condition ~10^2), in m/N around 1e-3.
Eigen::MatrixXd random_compliance(int m, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  const Eigen::MatrixXd A = Eigen::MatrixXd::NullaryExpr(m, m, [&] { return normal(rng); });
  return 1e-3 * (A * A.transpose() / m + 0.05 * Eigen::MatrixXd::Identity(m, m));
}

Eigen::VectorXd random_violation(int m, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  return Eigen::VectorXd::NullaryExpr(m, [&] { return 1e-3 * normal(rng); });
}

// Frictionless reference: the unique LCP solution (W is a P-matrix) by trying every active set
// of the unilateral rows; bilateral rows are always active.
Eigen::VectorXd enumerate_active_sets(const Eigen::MatrixXd& W, const Eigen::VectorXd& b,
                                      const std::vector<bool>& unilateral) {
  const int m = static_cast<int>(b.size());
  for (int mask = 0; mask < (1 << m); ++mask) {
    std::vector<int> active;
    bool valid = true;
    for (int i = 0; i < m; ++i) {
      const bool on = ((mask >> i) & 1) != 0;
      if (!unilateral[static_cast<std::size_t>(i)] && !on) {
        valid = false;
      }
      if (on) {
        active.push_back(i);
      }
    }
    if (!valid) {
      continue;
    }
    ConstraintVector lambda = ConstraintVector::Zero(m);
    if (!active.empty()) {
      const auto n = static_cast<int>(active.size());
      Eigen::MatrixXd Waa(n, n);
      Eigen::VectorXd ba(n);
      for (int i = 0; i < n; ++i) {
        ba[i] = b[active[static_cast<std::size_t>(i)]];
        for (int j = 0; j < n; ++j) {
          Waa(i, j) = W(active[static_cast<std::size_t>(i)], active[static_cast<std::size_t>(j)]);
        }
      }
      const Eigen::VectorXd la = -Waa.ldlt().solve(ba);
      for (int i = 0; i < n; ++i) {
        lambda[active[static_cast<std::size_t>(i)]] = la[i];
      }
    }
    const Eigen::VectorXd delta = b + W * lambda;
    bool feasible = true;
    for (int i = 0; i < m; ++i) {
      if (unilateral[static_cast<std::size_t>(i)] && (lambda[i] < -1e-14 || delta[i] < -1e-14)) {
        feasible = false;
      }
    }
    if (feasible) {
      return lambda;
    }
  }
  FAIL("no feasible active set");
  return {};
}

}  // namespace

TEST_CASE("Frictionless problems match active-set enumeration", "[nlcp]") {
  std::mt19937 rng(21);
  for (int sample = 0; sample < 200; ++sample) {
    const int m = 2 + sample % 7;  // 2 .. 8 rows
    const Eigen::MatrixXd W = random_compliance(m, rng);
    const Eigen::VectorXd b = random_violation(m, rng);
    std::vector<ConstraintBlock> blocks;
    std::vector<bool> unilateral;
    for (int i = 0; i < m; ++i) {
      const bool is_unilateral = (i + sample) % 3 != 0;
      unilateral.push_back(is_unilateral);
      ConstraintBlock block;
      block.first_row = i;
      block.kind = is_unilateral ? BlockKind::bounded : BlockKind::bilateral;
      block.lower = 0.0;  // Signorini row: lambda in [0, inf)
      block.upper = kInf;
      blocks.push_back(block);
    }
    NlcpOptions options;
    options.tolerance_m = 1e-13;
    options.max_iterations = 20000;
    ConstraintVector lambda = ConstraintVector::Zero(m);
    ConstraintVector delta;
    const NlcpResult result = solve_nlcp(W, b, blocks, options, lambda, delta);
    INFO("sample " << sample << ", " << result.iterations << " sweeps");
    REQUIRE(result.converged);
    const Eigen::VectorXd reference = enumerate_active_sets(W, b, unilateral);
    // Violation 1e-13 m over compliances >= 5e-5 m/N bounds the multiplier error near 1e-8 N
    // (times the condition number); multipliers are ~1 N.
    CHECK((lambda - reference).cwiseAbs().maxCoeff() < 1e-6);
    CHECK((delta - (b + W * lambda)).norm() < 1e-15);
  }
}

TEST_CASE("A single decoupled contact matches the analytic Coulomb solution", "[nlcp]") {
  const double mu = 0.4;
  Eigen::Matrix3d W = Eigen::Vector3d(2e-3, 1e-3, 1e-3).asDiagonal();
  std::vector<ConstraintBlock> blocks{{BlockKind::contact, 0, 3, mu, 0.0, 0.0}};
  std::mt19937 rng(4);
  std::normal_distribution<double> normal;
  for (int sample = 0; sample < 100; ++sample) {
    const Eigen::Vector3d b(1e-3 * normal(rng), 1e-3 * normal(rng), 1e-3 * normal(rng));
    ConstraintVector lambda = ConstraintVector::Zero(3);
    ConstraintVector delta;
    const NlcpResult result = solve_nlcp(W, b, blocks, {}, lambda, delta);
    REQUIRE(result.converged);
    // Independent: normal by itself; tangent sticks if it can, else slides at mu lambda_n.
    const double ln = std::max(0.0, -b[0] / W(0, 0));
    const Eigen::Vector2d stick = -b.tail<2>() / W(1, 1);
    const Eigen::Vector2d lt =
        stick.norm() <= mu * ln ? stick : Eigen::Vector2d(-mu * ln * b.tail<2>().normalized());
    CHECK(lambda[0] == Approx(ln).margin(1e-9));
    CHECK((lambda.tail<2>() - lt).norm() < 1e-9);
  }
}

TEST_CASE("Coupled frictional problems satisfy Signorini and Coulomb", "[nlcp]") {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> friction(0.0, 1.0);
  for (int sample = 0; sample < 100; ++sample) {
    const int contacts = 1 + sample % 3;
    const bool bilateral = sample % 2 == 1;  // plus an optional 2-row bilateral block
    const int m = 3 * contacts + (bilateral ? 2 : 0);
    const Eigen::MatrixXd W = random_compliance(m, rng);
    const Eigen::VectorXd b = random_violation(m, rng);
    std::vector<ConstraintBlock> blocks;
    blocks.reserve(static_cast<std::size_t>(contacts) + 1);
    for (int c = 0; c < contacts; ++c) {
      blocks.push_back({BlockKind::contact, 3 * c, 3, friction(rng), 0.0, 0.0});
    }
    if (bilateral) {
      blocks.push_back({BlockKind::bilateral, 3 * contacts, 2, 0.0, 0.0, 0.0});
    }
    ConstraintVector lambda = ConstraintVector::Zero(m);
    ConstraintVector delta;
    NlcpOptions options;
    options.tolerance_m = 1e-12;
    options.max_iterations = 20000;
    const NlcpResult result = solve_nlcp(W, b, blocks, options, lambda, delta);
    INFO("sample " << sample << ", " << result.iterations << " sweeps");
    REQUIRE(result.converged);
    const Eigen::VectorXd d = b + W * lambda;  // recomputed here, independently of the solver
    constexpr double tol = 1e-10;              // m; and N for forces (W ~ 1e-3 m/N)
    for (int c = 0; c < contacts; ++c) {
      const double mu = blocks[static_cast<std::size_t>(c)].friction;
      const double ln = lambda[3 * c];
      const double dn = d[3 * c];
      const Eigen::Vector2d lt = lambda.segment<2>(3 * c + 1);
      const Eigen::Vector2d dt = d.segment<2>(3 * c + 1);
      CHECK(ln >= -tol);
      CHECK(dn >= -tol);
      CHECK(std::abs(ln * dn) <= tol * 1.0);
      CHECK(lt.norm() <= mu * ln + 1e-7);  // in the cone
      if (lt.norm() < mu * ln - 1e-7) {
        CHECK(dt.norm() <= 1e-9);  // sticking
      } else if (ln > 1e-7 && dt.norm() > 1e-9) {
        CHECK(dt.normalized().dot(lt.normalized()) == Approx(-1.0).margin(1e-4));  // sliding
      }
    }
    if (bilateral) {
      CHECK(d.tail<2>().norm() <= 1e-12);
    }
  }
}

TEST_CASE("A bounded row saturates at its threshold and slips", "[nlcp]") {
  const Eigen::MatrixXd W = Eigen::MatrixXd::Constant(1, 1, 2e-3);
  const std::vector<ConstraintBlock> blocks{{BlockKind::bounded, 0, 1, 0.0, -0.5, 0.5}};
  ConstraintVector lambda = ConstraintVector::Zero(1);
  ConstraintVector delta;
  // Sticking would need 1.5 N > 0.5 N: saturates at 0.5 N and 2 mm - 1 mm slip remain.
  const NlcpResult result =
      solve_nlcp(W, Eigen::VectorXd::Constant(1, -3e-3), blocks, {}, lambda, delta);
  CHECK(result.converged);
  CHECK(lambda[0] == Approx(0.5));
  CHECK(delta[0] == Approx(-2e-3));
  // Below the threshold it sticks.
  lambda.setZero();
  solve_nlcp(W, Eigen::VectorXd::Constant(1, -0.5e-3), blocks, {}, lambda, delta);
  CHECK(lambda[0] == Approx(0.25));
  CHECK(std::abs(delta[0]) < 1e-12);
}

TEST_CASE("Warm start, redundant rows and no allocation", "[nlcp]") {
  std::mt19937 rng(5);
  Eigen::MatrixXd W = random_compliance(4, rng);
  // Rows 2 and 3 duplicate rows 0 and 1: a rank-deficient bilateral block.
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(4, 2);
  H << 1, 0, 0, 1, 1, 0, 0, 1;
  W = H * W.topLeftCorner<2, 2>() * H.transpose();
  Eigen::VectorXd b(4);
  b << 1e-3, -2e-3, 1e-3, -2e-3;  // consistent duplicates
  const std::vector<ConstraintBlock> blocks{{BlockKind::bilateral, 0, 4, 0.0, 0.0, 0.0}};
  ConstraintVector lambda = ConstraintVector::Zero(4);
  ConstraintVector delta = ConstraintVector::Zero(4);
  NlcpOptions options;
  const NlcpResult first = solve_nlcp(W, b, blocks, options, lambda, delta);
  CHECK(first.converged);
  CHECK(delta.norm() < 1e-9);
  const needlesteer::testing::AllocationScope scope;
  const NlcpResult again = solve_nlcp(W, b, blocks, options, lambda, delta);
  CHECK(scope.allocations() == 0);
  CHECK(again.iterations == 0);  // warm-started at the solution
}

TEST_CASE("The disc minimiser agrees with a fine search of the boundary", "[nlcp]") {
  std::mt19937 rng(6);
  std::normal_distribution<double> normal;
  for (int sample = 0; sample < 100; ++sample) {
    Eigen::Matrix2d B;
    B << normal(rng), normal(rng), normal(rng), normal(rng);
    const Eigen::Matrix2d A = B * B.transpose() + 0.1 * Eigen::Matrix2d::Identity();
    const Eigen::Vector2d c(normal(rng), normal(rng));
    const double radius = 0.3;
    const Eigen::Vector2d x = minimize_on_disc(A, c, radius);
    const auto f = [&](const Eigen::Vector2d& y) { return 0.5 * y.dot(A * y) + c.dot(y); };
    double best = f(Eigen::Vector2d::Zero());
    for (int k = 0; k < 20000; ++k) {
      const double t = 2 * M_PI * k / 20000;
      best = std::min(best, f(radius * Eigen::Vector2d(std::cos(t), std::sin(t))));
    }
    const Eigen::Vector2d inside = -A.ldlt().solve(c);
    if (inside.norm() <= radius) {
      best = std::min(best, f(inside));
    }
    CHECK(x.norm() <= radius * (1 + 1e-12));
    CHECK(f(x) <= best + 1e-9);
  }
}
