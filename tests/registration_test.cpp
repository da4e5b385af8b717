// Registration of the model to measurements: the registration rows against a cantilever
// computed by hand, the held registration forces of the inverse step's other solves, and the
// tracked point's Kalman gain, its latency compensation and its refusals.
#include <cmath>
#include <filesystem>
#include <limits>

#include <catch2/catch.hpp>

#include "config/fem_adapter.hpp"
#include "config/scenario_loader.hpp"
#include "config/start_pose.hpp"
#include "fem/inverse/gel_pose.hpp"
#include "fem/inverse/registration.hpp"
#include "fem/sim/insertion_step.hpp"

using namespace needlesteer;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

// The default scenario at its start pose: the tip 5 mm above the gel, only chi acts.
struct FreeNeedle {
  FreeNeedle()
      : scenario(config::load_scenario(std::nullopt, {"gel.target_nodes=300"})),
        start(config::require_reachable_start(scenario)),
        model(
            config::make_insertion_model(scenario, start, config::make_gel_mesh(scenario.gel, ""))),
        data(model) {}

  [[nodiscard]] Eigen::Vector3d tip_axis() const {
    return data.needle.nodes.back().R * model.needle.elements.back().R0.col(0);
  }
  // The registration's world force on the tip (its constraint's, by id).
  [[nodiscard]] Eigen::Vector3d registration_force() const {
    for (const auto& [id, force] : data.forces) {
      if (id == fem::kTipRegistrationId) {
        return force.head<3>();
      }
    }
    FAIL("no registration force");
    return Eigen::Vector3d::Zero();
  }

  config::Scenario scenario;
  config::StartPose start;
  fem::InsertionModel model;
  fem::InsertionData data;
};

}  // namespace

TEST_CASE("Registration rows: a free needle's tip pulled across by delta takes 3 EI delta / L^3",
          "[registration]") {
  FreeNeedle free;
  const Eigen::Vector3d tip = free.data.needle.tip();
  const Eigen::Vector3d axis = free.tip_axis();
  const Eigen::Vector3d across = axis.unitOrthogonal();
  const double delta_m = GENERATE(1e-4, 5e-4);
  // Along the axis the target is ignored: the steel does not stretch.
  free.data.registration.p_WTip = tip + delta_m * across + 2e-3 * axis;
  const fem::StepReport report = fem::step(free.model, free.data, free.start.ik.q_rad);
  REQUIRE(report.ok);
  REQUIRE(report.nlcp.converged);
  CHECK(report.constraint_rows == 6 + 2);  // chi and the tip's two rows across its axis
  const Eigen::Vector3d moved = free.data.needle.tip() - tip;
  CHECK_THAT(moved.dot(across), WithinAbs(delta_m, 1e-9));
  // Along the axis only the bent beam's shortening, (6/5) delta^2 / L: 0.1 um at 0.1 mm.
  CHECK(std::abs(moved.dot(axis)) < 1.5 * delta_m * delta_m / free.model.needle.length_m);
  // The cantilever under a tip load (Euler-Bernoulli): P = 3 E I delta / L^3, across the axis.
  const double L = free.model.needle.length_m;
  const double EI = free.model.needle.section.bending_stiffness_Nm2();
  const Eigen::Vector3d force = free.registration_force();
  CHECK_THAT(force.dot(across), WithinRel(3.0 * EI * delta_m / (L * L * L), 0.01));
  CHECK_THAT(force.dot(axis), WithinAbs(0.0, 1e-12));
}

TEST_CASE("Registration held: the robot's solves keep the registration's force fixed",
          "[registration]") {
  FreeNeedle free;
  const Eigen::Vector3d across = free.tip_axis().unitOrthogonal();
  free.data.registration.p_WTip = free.data.needle.tip() + 3e-4 * across;
  fem::StepReport report;
  REQUIRE(fem::linearize(free.model, free.data, free.start.ik.q_rad, report));
  fem::ConstraintVector lambda = free.data.lambda;
  REQUIRE(fem::solve_for_robot(free.model, free.data, free.start.ik.q_rad, lambda,
                               fem::Registration::solved)
              .converged);
  const fem::ConstraintVector registered = lambda;
  // Joint 1 turned a little: chi's rows re-solved, the registration's two multipliers untouched.
  robot::JointVector q = free.start.ik.q_rad;
  q[0] += 0.01;
  REQUIRE(
      fem::solve_for_robot(free.model, free.data, q, lambda, fem::Registration::held).converged);
  CHECK(lambda.tail<2>() == registered.tail<2>());
  CHECK((lambda.head<6>() - registered.head<6>()).norm() > 1e-6);
}

TEST_CASE("Tracked point: the Kalman gain from the noise and the drift, by hand",
          "[registration]") {
  const fem::TrackedPointSettings settings{.noise_rms_m = 3e-4 * std::sqrt(3.0),  // 0.3 mm per axis
                                           .drift_m_per_sqrt_s = 1e-3 * std::sqrt(3.0),
                                           .outlier_jump_m = 5e-3,
                                           .max_age_s = 0.2};
  fem::TrackedPoint point(settings);
  const Eigen::Vector3d p_model(0.1, 0.2, 0.3);
  point.record_model(0.0, p_model);
  point.record_model(0.025, p_model);
  // The first: P0 = (10 mm)^2 against R = (0.3 mm)^2.
  const Eigen::Vector3d offset(1e-3, 0.0, 0.0);
  REQUIRE(point.measure(0.025, p_model + offset, 0.03) == fem::MeasurementVerdict::accepted);
  const double R = 9e-8;
  const double K1 = 1e-4 / (1e-4 + R);
  CHECK_THAT(point.gain(), WithinRel(K1, 1e-12));
  const Eigen::Vector3d target = *point.target(p_model);
  CHECK_THAT(target.x(), WithinAbs(p_model.x() + K1 * 1e-3, 1e-15));
  CHECK(point.target(p_model).has_value());  // a target every step once registered
  // The second, 25 ms later: P = (1 - K1) P0 + q dt.
  point.record_model(0.05, target);
  REQUIRE(point.measure(0.05, p_model + offset, 0.05) == fem::MeasurementVerdict::accepted);
  const double P = (1.0 - K1) * 1e-4 + 1e-6 * 0.025;
  CHECK_THAT(point.gain(), WithinRel(P / (P + R), 1e-12));
}

TEST_CASE("Tracked point: a late measurement is compared with the model's state it describes",
          "[registration]") {
  fem::TrackedPoint point;
  // The model moves 1 mm per 25 ms along y; a measurement 50 ms late of where it was then.
  for (int k = 0; k <= 4; ++k) {
    point.record_model(0.025 * k, Eigen::Vector3d(0.0, 1e-3 * k, 0.0));
  }
  REQUIRE(point.measure(0.05, Eigen::Vector3d(0.0, 2e-3, 0.0), 0.1) ==
          fem::MeasurementVerdict::accepted);
  CHECK(point.innovation().norm() < 1e-12);
  // Between two recorded states: interpolated.
  REQUIRE(point.measure(0.0625, Eigen::Vector3d(0.0, 2.5e-3, 0.0), 0.1) ==
          fem::MeasurementVerdict::accepted);
  CHECK(point.innovation().norm() < 1e-12);
}

TEST_CASE("Tracked point: NaN, infinite, future, stale and jumping measurements are refused",
          "[registration]") {
  fem::TrackedPoint point({.outlier_jump_m = 5e-3, .max_age_s = 0.2});
  const Eigen::Vector3d p(0.1, 0.0, 0.2);
  point.record_model(1.0, p);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(point.measure(1.0, Eigen::Vector3d(nan, 0.0, 0.2), 1.0) ==
        fem::MeasurementVerdict::not_finite);
  CHECK(point.measure(1.0, Eigen::Vector3d(inf, 0.0, 0.2), 1.0) ==
        fem::MeasurementVerdict::not_finite);
  CHECK(point.measure(nan, p, 1.0) == fem::MeasurementVerdict::not_finite);
  CHECK(point.measure(1.5, p, 1.0) == fem::MeasurementVerdict::from_the_future);
  CHECK(point.measure(0.7, p, 1.0) == fem::MeasurementVerdict::stale);  // older than max_age_s
  CHECK(!point.registered());
  REQUIRE(point.measure(0.95, p, 1.0) == fem::MeasurementVerdict::accepted);
  CHECK(point.measure(0.95, p, 1.0) == fem::MeasurementVerdict::stale);  // not newer
  // A 6 mm jump the model did not make: an outlier; 4 mm: accepted.
  CHECK(point.measure(0.96, p + Eigen::Vector3d(6e-3, 0.0, 0.0), 1.0) ==
        fem::MeasurementVerdict::outlier);
  CHECK(point.consecutive_refusals() == 2);  // the repeated one and the jump
  CHECK(point.measure(0.97, p + Eigen::Vector3d(4e-3, 0.0, 0.0), 1.0) ==
        fem::MeasurementVerdict::accepted);
  CHECK(point.consecutive_refusals() == 0);
  CHECK(point.accepted() == 2);
}

namespace {

// Four markers on a 40 mm square (a gel's top face) and one off it.
std::array<Eigen::Vector3d, fem::kMaxMarkers> square_markers_M() {
  std::array<Eigen::Vector3d, fem::kMaxMarkers> p{};
  p[0] = {0.22, -0.05, 0.04};
  p[1] = {0.26, -0.05, 0.04};
  p[2] = {0.26, -0.01, 0.04};
  p[3] = {0.22, -0.01, 0.04};
  p[4] = {0.24, -0.03, 0.00};
  return p;
}

fem::MarkerMeasurement placed(const std::array<Eigen::Vector3d, fem::kMaxMarkers>& p_M, int count,
                              const Eigen::Isometry3d& X_WM, const Eigen::Vector3d& noise_W) {
  fem::MarkerMeasurement m;
  m.count = count;
  for (int i = 0; i < count; ++i) {
    m.p_W[static_cast<std::size_t>(i)] = X_WM * p_M[static_cast<std::size_t>(i)] + noise_W;
  }
  return m;
}

}  // namespace

TEST_CASE("Gel pose: the markers' mean readings give the gel's rotation and translation",
          "[registration]") {
  const auto p_M = square_markers_M();
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();
  X_WM.linear() = Eigen::AngleAxisd(0.02, Eigen::Vector3d(0.2, 0.1, 1.0).normalized()).matrix();
  X_WM.translation() = Eigen::Vector3d(0.003, -0.001, 0.0005);
  fem::GelPoseEstimate estimate(p_M, 5);
  // Readings whose noise averages out: +n and -n alternately.
  const Eigen::Vector3d n(3e-4, -2e-4, 1e-4);
  for (int k = 0; k < 8; ++k) {
    REQUIRE_FALSE(estimate.X_WM(9).has_value());
    estimate.add(placed(p_M, 5, X_WM, k % 2 == 0 ? n : Eigen::Vector3d(-n)));
  }
  const std::optional<Eigen::Isometry3d> found = estimate.X_WM(8);
  REQUIRE(found.has_value());
  CHECK((found->translation() - X_WM.translation()).norm() < 1e-12);
  CHECK((found->linear() - X_WM.linear()).norm() < 1e-12);
}

TEST_CASE("Gel pose: with fewer than three markers, the translation of their mean",
          "[registration]") {
  const auto p_M = square_markers_M();
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();
  X_WM.translation() = Eigen::Vector3d(-0.002, 0.001, 0.0);
  fem::GelPoseEstimate estimate(p_M, 2);
  estimate.add(placed(p_M, 2, X_WM, Eigen::Vector3d(1e-4, 0.0, 0.0)));
  const std::optional<Eigen::Isometry3d> found = estimate.X_WM(1);
  REQUIRE(found.has_value());
  CHECK((found->translation() - Eigen::Vector3d(-0.0019, 0.001, 0.0)).norm() < 1e-12);
  CHECK(found->linear().isIdentity(0.0));
  CHECK_FALSE(fem::GelPoseEstimate(p_M, 0).X_WM(1).has_value());
}

TEST_CASE("Gel pose: what the readings' noise alone would give is not a pose", "[registration]") {
  const auto p_M = square_markers_M();
  const double noise_rms_m = 1e-3;
  // Four readings of a gel where the model has it, each off by about the noise's per-axis RMS
  // (0.58 mm): their mean, 0.14 mm, is the noise of 16 readings, not a misplacement.
  const std::array<Eigen::Vector3d, 4> noise{
      Eigen::Vector3d(5.8e-4, 0.0, 0.0), Eigen::Vector3d(0.0, 5.8e-4, 0.0),
      Eigen::Vector3d(0.0, 0.0, 5.8e-4), Eigen::Vector3d(0.0, 0.0, 0.0)};
  fem::GelPoseEstimate at_rest(p_M, 4);
  for (const Eigen::Vector3d& n : noise) {
    at_rest.add(placed(p_M, 4, Eigen::Isometry3d::Identity(), n));
  }
  CHECK(at_rest.X_WM(1, noise_rms_m)->isApprox(Eigen::Isometry3d::Identity(), 0.0));
  // The same readings of a gel 3 mm off: the translation stands out (20 times its noise); the
  // rotation (none) does not.
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();
  X_WM.translation() = Eigen::Vector3d(0.003, 0.0, 0.0);
  fem::GelPoseEstimate misplaced(p_M, 4);
  for (const Eigen::Vector3d& n : noise) {
    misplaced.add(placed(p_M, 4, X_WM, n));
  }
  const Eigen::Isometry3d found = *misplaced.X_WM(1, noise_rms_m);
  CHECK(found.linear().isIdentity(0.0));
  CHECK((found.translation() - Eigen::Vector3d(0.003145, 0.000145, 0.000145)).norm() < 1e-9);
}
