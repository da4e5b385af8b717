// The inverse controller's parts: the objective's angle rows and blend against hand
// computations, the finite-difference Jacobian of the tip rows against the robot's analytic
// Jacobian (rigid needle and gel), and the limited joint step.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <vector>

#include <catch2/catch.hpp>

#include "config/fem_adapter.hpp"
#include "config/scenario_loader.hpp"
#include "config/start_pose.hpp"
#include "fem/inverse/finite_difference.hpp"
#include "fem/inverse/inverse_step.hpp"
#include "fem/inverse/joint_scale.hpp"
#include "fem/inverse/path_shape.hpp"
#include "fem/mesh/box_mesh.hpp"
#include "robot/inverse_kinematics.hpp"

using namespace needlesteer;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using needlesteer::fem::choose_box_resolution;
using needlesteer::fem::make_box_mesh;
using needlesteer::fem::TetMesh;

TEST_CASE("Objective: the angle rows and their blend, by hand", "[inverse]") {
  const double a = 0.3;
  fem::ObjectiveInputs in;
  in.p_tip = Eigen::Vector3d(0.01, 0.0, 0.0);
  in.p_target = Eigen::Vector3d(0.01, 0.002, -0.001);
  in.u_tip = Eigen::Vector3d(0.0, 0.0, -1.0);
  in.u_path = Eigen::Vector3d(0.0, std::sin(a), -std::cos(a));  // theta1 = a
  in.p_base = Eigen::Vector3d::Zero();
  in.u_base = Eigen::Vector3d(1.0, 0.0, 0.0);
  in.p_entry = Eigen::Vector3d(1.0, 1.0, 0.0);  // theta2 = 45 degrees
  const double d = 0.02;
  const double weight = 0.005;
  const fem::ObjectiveWeights weights{d, weight, 0.0};

  in.inserted_depth_m = 0.0;  // outside: theta1 only
  fem::Objective o = fem::evaluate_objective(in, weights);
  CHECK_THAT(o.theta1_rad, WithinAbs(a, 1e-15));
  CHECK_THAT(o.theta2_rad, WithinAbs(M_PI / 4.0, 1e-15));
  CHECK(o.w2 == 0.0);
  CHECK_THAT(o.T[3], WithinAbs(weight * a, 1e-17));
  CHECK((o.T.head<3>() - Eigen::Vector3d(0.0, 0.002, -0.001)).norm() < 1e-18);

  in.inserted_depth_m = 0.25 * d;  // a quarter of the way: 3/4 theta1 + 1/4 theta2
  o = fem::evaluate_objective(in, weights);
  CHECK_THAT(o.w2, WithinAbs(0.25, 1e-15));
  CHECK_THAT(o.T[3], WithinAbs(weight * (0.75 * a + 0.25 * M_PI / 4.0), 1e-16));

  in.inserted_depth_m = 3.0 * d;  // deeper than d: theta2 only
  o = fem::evaluate_objective(in, weights);
  CHECK(o.w2 == 1.0);
  CHECK_THAT(o.T[3], WithinAbs(weight * M_PI / 4.0, 1e-16));

  // The look-ahead: the tip rows compare the points L ahead along the tip and along the path.
  const double L = 0.01;
  o = fem::evaluate_objective(in, fem::ObjectiveWeights{d, weight, L});
  const Eigen::Vector3d ahead_of_target = in.p_target + L * in.u_path;
  const Eigen::Vector3d ahead_of_tip = in.p_tip + L * in.u_tip;
  CHECK((o.T.head<3>() - (ahead_of_target - ahead_of_tip)).norm() < 1e-17);
  CHECK((o.e - Eigen::Vector3d(0.0, 0.002, -0.001)).norm() < 1e-18);  // e is still t - n
  CHECK_THAT((o.T.head<3>() - o.e).norm(), WithinAbs(2.0 * L * std::sin(a / 2.0), 1e-17));

  // Accurate near 0 and near pi, where acos of a dot product is not.
  CHECK_THAT(fem::angle_between(Eigen::Vector3d::UnitX(), Eigen::Vector3d(1.0, 1e-9, 0.0)),
             WithinAbs(1e-9, 1e-22));
  CHECK_THAT(fem::angle_between(Eigen::Vector3d::UnitX(), Eigen::Vector3d(-1.0, 1e-9, 0.0)),
             WithinAbs(M_PI - 1e-9, 1e-15));
}

TEST_CASE("Objective: the pursuit rows and their weight, by hand", "[inverse]") {
  fem::ObjectiveInputs in;
  in.p_tip = Eigen::Vector3d(0.0, 0.0, 0.05);
  in.u_tip = Eigen::Vector3d(0.0, 0.0, -1.0);
  in.p_target = Eigen::Vector3d(0.001, 0.0, 0.05);  // 1 mm to the side
  in.u_path = Eigen::Vector3d(0.0, 0.0, -1.0);
  in.p_pursuit = Eigen::Vector3d(0.006, 0.0, 0.025);  // the path 25 mm on turns 6 mm to +x
  in.inserted_depth_m = 0.03;
  const double Lp = 0.025;
  const fem::ObjectiveWeights weights{0.02, 0.005, 0.005, Lp};
  const Eigen::Vector3d tangent_rows(0.001, 0.0, 0.0);  // u_path = u_tip: e alone
  const Eigen::Vector3d pursuit_rows(0.006, 0.0, 0.0);  // p_pursuit - (n + Lp u_tip)
  for (const double w : {0.0, 0.25, 1.0}) {
    CAPTURE(w);
    in.pursuit_weight = w;
    const fem::Objective o = fem::evaluate_objective(in, weights);
    CHECK((o.T.head<3>() - ((1.0 - w) * tangent_rows + w * pursuit_rows)).norm() < 1e-18);
    CHECK((o.e - Eigen::Vector3d(0.001, 0.0, 0.0)).norm() < 1e-18);  // e is still t - n
    // Half-way through the blend depth (20 mm) the pursuit counts half.
    in.inserted_depth_m = 0.01;
    const fem::Objective shallow = fem::evaluate_objective(in, weights);
    CHECK(shallow.wp == 0.5 * w);
    CHECK((shallow.T.head<3>() - ((1.0 - 0.5 * w) * tangent_rows + 0.5 * w * pursuit_rows)).norm() <
          1e-18);
    in.inserted_depth_m = 0.03;
  }
  // Along the needle the pursuit rows read e, not p_pursuit: the bend's chord puts p_pursuit 2 mm
  // short of n + Lp u_tip, t lies 1 mm ahead of the tip.
  in.p_pursuit = Eigen::Vector3d(0.006, 0.0, 0.027);
  in.p_target = Eigen::Vector3d(0.001, 0.0, 0.049);
  in.pursuit_weight = 1.0;
  CHECK((fem::evaluate_objective(in, weights).T.head<3>() - Eigen::Vector3d(0.006, 0.0, -0.001))
            .norm() < 1e-17);
  // On a straight path followed along its tangent the pursuit rows vanish, as the tangent rows do.
  in.p_target = in.p_tip;
  in.p_pursuit = in.p_tip + Lp * in.u_tip;
  in.pursuit_weight = 1.0;
  CHECK(fem::evaluate_objective(in, weights).T.head<3>().norm() < 1e-18);

  // The weight: 0 up to the needle's yield curvature (7.6 /m for the 18 G steel needle), linear
  // to 1 at twice it.
  const double kappa_y = 965e6 / (200e9 * 0.000635);
  CHECK(fem::pursuit_weight(6.2, kappa_y) == 0.0);  // the simple path's sharpest bend
  CHECK(fem::pursuit_weight(kappa_y, kappa_y) == 0.0);
  CHECK_THAT(fem::pursuit_weight(1.5 * kappa_y, kappa_y), WithinAbs(0.5, 1e-15));
  CHECK(fem::pursuit_weight(31.0, kappa_y) == 1.0);  // the complex path's second bend
}

TEST_CASE("Embedded path: its rest curvature, and its extension beyond the end", "[inverse]") {
  const Eigen::Vector3d size(0.08, 0.06, 0.1);
  const TetMesh mesh = make_box_mesh(size, choose_box_resolution(size, 300));
  // A quarter circle of radius 40 mm in the x-z plane sampled every degree, then a straight 20 mm.
  const double R = 0.04;
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i <= 90; ++i) {
    const double a = M_PI / 180.0 * i;
    points.emplace_back(0.075 - R + R * std::cos(a), 0.03, 0.09 - R * std::sin(a));
  }
  for (int i = 1; i <= 4; ++i) {
    points.emplace_back(0.035 - 0.005 * i, 0.03, 0.05);
  }
  const fem::EmbeddedPath path(mesh, mesh.rest_positions_G_m, points);
  const double arc_m = path.length_m();
  const double quarter_m = M_PI / 2.0 * R;
  // The chords' turning over their length: 1 / R to second order in the 1-degree step.
  CHECK_THAT(path.max_rest_curvature_per_m(0.0, 0.5 * quarter_m / arc_m), WithinRel(1.0 / R, 1e-4));
  CHECK(path.max_rest_curvature_per_m((quarter_m + 0.003) / arc_m, 1.0) < 1e-9);  // the straight
  // A window reads the vertices inside it only. The first vertex (an end: 0), not the second
  // (0.7 mm on, 1 / R):
  CHECK(path.max_rest_curvature_per_m(0.0, 0.0003 / arc_m) == 0.0);
  // the junction of arc and straight alone, which turns by half a degree over half of the last
  // chord and the first straight segment:
  const double chord_m = 2.0 * R * std::sin(M_PI / 360.0);
  CHECK_THAT(
      path.max_rest_curvature_per_m((quarter_m - 0.0003) / arc_m, (quarter_m + 0.001) / arc_m),
      WithinRel((M_PI / 360.0) / (0.5 * (chord_m + 0.005)), 1e-9));
  // no vertex (between two of the straight's), a reversed window, one past the end:
  CHECK(path.max_rest_curvature_per_m((quarter_m + 0.0051) / arc_m, (quarter_m + 0.006) / arc_m) ==
        0.0);
  CHECK(path.max_rest_curvature_per_m(0.5, 0.4) == 0.0);
  CHECK_THAT(path.max_rest_curvature_per_m(0.5 * quarter_m / arc_m, 1.5), WithinRel(1.0 / R, 1e-4));
  // Past the end: along the last tangent (-x), by the arc length beyond c = 1.
  const auto at_rest = [&](const fem::MaterialPoint& p) {
    return fem::anchor_position(mesh, mesh.rest_positions_G_m, p);
  };
  const Eigen::Vector3d beyond = path.extended_at(1.0 + 0.01 / arc_m, at_rest);
  CHECK((beyond - Eigen::Vector3d(0.005, 0.03, 0.05)).norm() < 1e-12);
  CHECK((path.extended_at(1.0, at_rest) - Eigen::Vector3d(0.015, 0.03, 0.05)).norm() < 1e-12);
}

namespace {

// Joints within +-1 rad, fast enough (10 rad/s) that only max_step_rad limits a step.
robot::JointLimits unit_limits() {
  robot::JointLimits limits;
  limits.lower_rad.setConstant(-1.0);
  limits.upper_rad.setConstant(1.0);
  limits.speed_max_rad_s.setConstant(10.0);
  return limits;
}

struct RigidSetup {
  explicit RigidSetup(const std::optional<std::filesystem::path>& file = std::nullopt)
      : scenario(config::load_scenario(file, {"gel.target_nodes=600"})),
        model(config::make_insertion_model(scenario, config::require_reachable_start(scenario),
                                           config::make_gel_mesh(scenario.gel, ""))),
        path(config::scenario_path(scenario, model)) {}
  // The path points into the model's mesh: not copied, not moved (returned as a prvalue only).
  RigidSetup(const RigidSetup&) = delete;
  RigidSetup& operator=(const RigidSetup&) = delete;

  config::Scenario scenario;
  fem::InsertionModel model;
  fem::EmbeddedPath path;
};

// The analytic Jacobian of the tip rows for a rigid needle: e + L (u_path - u_tip) = t + L u_path
// - (n + L u_tip), minus the robot's geometric Jacobian of the point L ahead of the tip along the
// needle (the target and the path do not move with the robot).
Eigen::Matrix<double, 3, 6> analytic_tip_rows(const fem::InsertionModel& model,
                                              const robot::JointVector& q, double lookahead_m) {
  const robot::LinkFrames frames = model.chain.forward_kinematics(q);
  const Eigen::Isometry3d X_RB = frames.back() * model.X_EB;
  const Eigen::Vector3d p_RTip =
      X_RB * Eigen::Vector3d(0.0, 0.0, model.needle.length_m + lookahead_m);
  const robot::Jacobian J = robot::SerialChain::geometric_jacobian(frames, p_RTip);
  return -model.X_WR.linear() * J.topRows<3>();
}

}  // namespace

TEST_CASE("Rigid needle and gel: the finite-difference tip rows match the robot's Jacobian",
          "[inverse]") {
  const RigidSetup setup;
  fem::InverseOptions options = config::inverse_options(setup.scenario);
  robot::JointVector q = config::require_reachable_start(setup.scenario).ik.q_rad;
  q += (robot::JointVector() << 0.05, -0.03, 0.04, 0.1, -0.05, 0.2).finished();
  const auto T_of = [&](const robot::JointVector& q_i) {
    return fem::rigid_objective(setup.model, setup.path, 0.3, q_i, options).T;
  };
  for (const double lookahead_m : {0.0, 0.01}) {
    CAPTURE(lookahead_m);
    options.weights.lookahead_m = lookahead_m;
    const Eigen::Matrix<double, 3, 6> analytic = analytic_tip_rows(setup.model, q, lookahead_m);
    // Forward differences are first-order: error about |d2n/dq2| dq / 2 (0.3 m lever); central
    // ones second-order: |d3n/dq3| dq^2 / 6.
    for (const double dq : {1e-7, setup.scenario.controller.dq_rad, 0.1}) {
      CAPTURE(dq);
      const fem::ObjectiveJacobian forward =
          fem::finite_difference_jacobian(T_of, q, T_of(q), dq, fem::FiniteDifferences::forward);
      CHECK((forward.topRows<3>() - analytic).cwiseAbs().maxCoeff() < 0.3 * dq + 1e-7);
      const fem::ObjectiveJacobian central =
          fem::finite_difference_jacobian(T_of, q, T_of(q), dq, fem::FiniteDifferences::central);
      CHECK((central.topRows<3>() - analytic).cwiseAbs().maxCoeff() < 0.1 * dq * dq + 1e-7);
    }
  }
}

namespace {

RigidSetup complex_setup() {
  return RigidSetup(std::filesystem::path(NEEDLESTEER_SOURCE_DIR) /
                    "config/scenarios/s_curve_limit.toml");
}

// The complex path's sharpest bend (31 /m, four times the needle's 7.6 /m) is 46 mm along it:
// the progress 10 mm before it, whose 25 mm window holds it.
double before_complex_bend(const RigidSetup& complex) {
  return (0.046 - 0.010) / complex.path.length_m();
}

}  // namespace

TEST_CASE("Path goal: the pursuit's path weight where the path ahead bends beyond the needle",
          "[inverse]") {
  const RigidSetup complex = complex_setup();
  const fem::InverseOptions options = config::inverse_options(complex.scenario);
  CHECK(fem::path_goal(complex.path, before_complex_bend(complex), options).pursuit_weight == 1.0);
  // The last 10 % of the complex path bend within the needle's reach.
  CHECK(fem::path_goal(complex.path, 0.9, options).pursuit_weight == 0.0);

  // The simple path never bends beyond the needle's reach: 0 all along.
  const RigidSetup simple;
  const fem::InverseOptions simple_options = config::inverse_options(simple.scenario);
  double largest = 0.0;
  for (int i = 0; i <= 100; ++i) {
    largest =
        std::max(largest, fem::path_goal(simple.path, 0.01 * i, simple_options).pursuit_weight);
  }
  CHECK(largest == 0.0);
}

TEST_CASE("Objective along a run: the pursuit rows in the gel only, and off with pursuit_m = 0",
          "[inverse]") {
  const RigidSetup complex = complex_setup();
  fem::InverseOptions options = config::inverse_options(complex.scenario);
  const double c = before_complex_bend(complex);
  // The rigid needle at the start pose (5 mm above the entry), then 30 mm in (deeper than the 20
  // mm over which the pursuit comes in).
  const robot::JointVector q_out = config::require_reachable_start(complex.scenario).ik.q_rad;
  robot::IkTarget deeper;
  deeper.axis_only = true;
  deeper.X_RT = config::require_reachable_start(complex.scenario).X_RTip *
                Eigen::Translation3d(0.0, 0.0, 0.035);
  const robot::IkResult in = robot::solve_ik(
      complex.scenario.robot.chain,
      config::tip_in_flange(complex.scenario.robot, complex.scenario.needle), deeper, q_out);
  REQUIRE(in.converged);
  CHECK(fem::rigid_objective(complex.model, complex.path, c, q_out, options).wp == 0.0);
  CHECK(fem::rigid_objective(complex.model, complex.path, c, in.q_rad, options).wp == 1.0);
  options.weights.pursuit_m = 0.0;
  CHECK(fem::rigid_objective(complex.model, complex.path, c, in.q_rad, options).wp == 0.0);
}

TEST_CASE(
    "Joint step: damped least squares, within the step and speed limits, clamped to the range",
    "[inverse]") {
  robot::JointLimits limits = unit_limits();
  fem::ObjectiveJacobian J = fem::ObjectiveJacobian::Zero();
  J(0, 0) = 1.0;  // T0 = q0, T1 = q1 + q2, T2 = 2 q3, T3 = q5
  J(1, 1) = 1.0;
  J(1, 2) = 1.0;
  J(2, 3) = 2.0;
  J(3, 5) = 1.0;
  const Eigen::Vector4d T(0.001, 0.002, 0.004, -0.003);
  fem::JointStepLimits step{.damping = 0.0, .max_step_rad = 1.0, .period_s = 0.025};
  robot::JointVector dq =
      fem::joint_step(J, T, robot::JointVector::Zero(), limits, step).value().dq_rad;
  // The minimum-norm solution of J dq = -T.
  const robot::JointVector expected =
      (robot::JointVector() << -0.001, -0.001, -0.001, -0.002, 0.0, 0.003).finished();
  CHECK((dq - expected).cwiseAbs().maxCoeff() < 1e-15);
  CHECK((J * dq + T).norm() < 1e-15);

  // At the upper limit of joint 5: it stays there.
  robot::JointVector q = robot::JointVector::Zero();
  q[5] = 1.0;
  dq = fem::joint_step(J, T, q, limits, step).value().dq_rad;
  CHECK(dq[5] == 0.0);
  CHECK_THAT(dq[3], WithinAbs(expected[3], 1e-15));

  step.damping = 1e-3;  // damping shortens the step
  CHECK(fem::joint_step(J, T, robot::JointVector::Zero(), limits, step).value().dq_rad.norm() <
        expected.norm());
}

TEST_CASE("Joint step: over the limits, the damping rises and sheds the weak directions first",
          "[inverse]") {
  robot::JointLimits limits = unit_limits();
  fem::ObjectiveJacobian J = fem::ObjectiveJacobian::Zero();
  J(0, 0) = 1.0;   // a strong direction: 1 m/rad
  J(1, 1) = 0.01;  // a weak one: 10 mm/rad, which asks for 0.1 rad per mm
  J(2, 2) = 1.0;
  J(3, 3) = 1.0;
  const Eigen::Vector4d T(0.001, 0.001, 0.0, 0.0);
  fem::JointStepLimits step{.damping = 0.0, .max_step_rad = 0.002, .period_s = 0.025};
  robot::JointVector dq =
      fem::joint_step(J, T, robot::JointVector::Zero(), limits, step).value().dq_rad;
  // Scaling the whole step (0.1 rad down to 0.002) would leave the strong joint 2 % of its
  // step; the Levenberg-Marquardt step keeps almost all of it, the weak joint at the limit.
  CHECK_THAT(std::abs(dq[1]), WithinAbs(0.002, 1e-9));
  CHECK(dq[0] < -0.99 * 0.001);
  CHECK(dq[0] > -0.001);
  // It is the damped step of some damping mu: dq_i = -J_ii T_i / (J_ii^2 + mu) on a diagonal J.
  const double mu = -J(1, 1) * T[1] / dq[1] - J(1, 1) * J(1, 1);
  CHECK_THAT(dq[0], WithinAbs(-T[0] / (1.0 + mu), 1e-12));

  // Strong directions only (the robot in free space): the damping stops at (0.1 sigma_max)^2 and
  // the rest is scaled, so the tip still moves along -T; the damping alone would bend its motion
  // towards the gradient (here by about 30 degrees).
  J(1, 1) = 0.5;
  const Eigen::Vector4d far(0.01, 0.01, 0.0, 0.0);
  dq = fem::joint_step(J, far, robot::JointVector::Zero(), limits, step).value().dq_rad;
  CHECK(dq.cwiseAbs().maxCoeff() <= 0.002 + 1e-12);
  CHECK(fem::angle_between((J * dq).head<3>(), -far.head<3>()) < 0.03);
  J(1, 1) = 0.01;

  step.max_step_rad = 1.0;  // the speed limit binds the same way: 0.08 rad/s over 25 ms
  limits.speed_max_rad_s.setConstant(0.08);
  dq = fem::joint_step(J, T, robot::JointVector::Zero(), limits, step).value().dq_rad;
  CHECK_THAT(std::abs(dq[1]), WithinAbs(0.002, 1e-9));
  CHECK(dq.cwiseAbs().maxCoeff() <= 0.002 + 1e-12);
}

TEST_CASE("Joint step: its pace is the share of the tracking step that fits the bounds",
          "[inverse]") {
  robot::JointLimits limits = unit_limits();
  fem::ObjectiveJacobian J = fem::ObjectiveJacobian::Identity();
  const Eigen::Vector4d T(0.001, 0.004, 0.0, 0.0);  // asks dq1 = -0.004: twice max_step_rad
  fem::JointStepLimits step{.damping = 0.0, .max_step_rad = 0.002, .period_s = 0.025};
  fem::JointStep taken = fem::joint_step(J, T, robot::JointVector::Zero(), limits, step).value();
  CHECK_THAT(taken.pace, WithinRel(0.5, 1e-9));
  // The smoothing's pull towards the last step does not hide the lag: the same pace.
  step.smoothing = 1e-3;
  step.last_step_rad << -0.001, -0.002, 0.0, 0.0, 0.0, 0.0;
  taken = fem::joint_step(J, T, robot::JointVector::Zero(), limits, step).value();
  CHECK_THAT(taken.pace, WithinRel(0.5, 1e-9));
  // A weak direction asking 50 times the bound: the pace stops at its floor.
  step = {.damping = 0.0, .max_step_rad = 0.002, .period_s = 0.025};
  J(1, 1) = 0.01;
  const Eigen::Vector4d weak(0.001, 0.001, 0.0, 0.0);
  taken = fem::joint_step(J, weak, robot::JointVector::Zero(), limits, step).value();
  CHECK(taken.pace == fem::kSlowestPace);
  // A step within the bounds is taken at full pace.
  J(1, 1) = 1.0;
  taken = fem::joint_step(J, weak, robot::JointVector::Zero(), limits, step).value();
  CHECK(taken.pace == 1.0);
  CHECK_THAT(taken.dq_rad[1], WithinAbs(-0.001, 1e-15));
}

TEST_CASE("Joint step: a stress bound moves along J's null space first, then gives up on T",
          "[inverse]") {
  const robot::JointLimits limits = unit_limits();
  fem::ObjectiveJacobian J = fem::ObjectiveJacobian::Zero();
  J(0, 0) = 1.0;  // T0 = q0, T1 = q1, T2 = q2, T3 = q3: q4 and q5 change nothing in T
  J(1, 1) = 1.0;
  J(2, 2) = 1.0;
  J(3, 3) = 1.0;
  const Eigen::Vector4d T(-0.001, 0.0, 0.0, 0.0);  // asks for dq0 = +0.001
  const fem::JointStepLimits step{.damping = 1e-6, .max_step_rad = 1.0, .period_s = 0.025};
  const robot::JointVector free =
      fem::joint_step(J, T, robot::JointVector::Zero(), limits, step).value().dq_rad;

  // The stress rises with q0 and with q4 (1 GPa/rad each): the step of T alone would add 1 MPa,
  // 0.6 MPa over the bound. Backing q4 off by 0.6 mrad meets it without touching T.
  fem::StressBound stress{.stress_Pa = 800e6, .limit_Pa = 800.4e6};
  stress.gradient_Pa_per_rad << 1e9, 0.0, 0.0, 0.0, 1e9, 0.0;
  robot::JointVector dq =
      fem::joint_step(J, T, robot::JointVector::Zero(), limits, step, stress).value().dq_rad;
  CHECK_THAT(stress.stress_Pa + stress.gradient_Pa_per_rad.dot(dq), WithinRel(800.4e6, 1e-9));
  CHECK_THAT(dq[4], WithinAbs(-0.6e-3, 1e-8));  // the damping shortens the free step by 1e-6
  CHECK((J * (dq - free)).norm() < 1e-9);

  // Only q0 raises the stress: the bound costs T, q0 stops where the stress reaches it.
  stress.gradient_Pa_per_rad[4] = 0.0;
  dq = fem::joint_step(J, T, robot::JointVector::Zero(), limits, step, stress).value().dq_rad;
  CHECK_THAT(stress.stress_Pa + stress.gradient_Pa_per_rad.dot(dq), WithinRel(800.4e6, 1e-9));
  CHECK_THAT(dq[0], WithinAbs(0.4e-3, 1e-9));

  // Below the bound the step is the free one.
  stress.limit_Pa = 802e6;
  CHECK(fem::joint_step(J, T, robot::JointVector::Zero(), limits, step, stress).value().dq_rad ==
        free);
}

TEST_CASE("Joint step: the acceleration limits bound its change from the last period's step",
          "[inverse]") {
  robot::JointLimits limits = unit_limits();
  limits.acceleration_max_rad_s2.setConstant(1.0);  // a dt^2 = 0.000625 rad at 40 Hz
  fem::ObjectiveJacobian J = fem::ObjectiveJacobian::Zero();
  for (int i = 0; i < 4; ++i) {
    J(i, i) = 1.0;
  }
  const Eigen::Vector4d T(0.002, -0.001, 0.0, 0.0);  // asks dq0 = -0.002, dq1 = 0.001
  fem::JointStepLimits step{.damping = 0.0, .max_step_rad = 1.0, .period_s = 0.025};
  // From rest: the step moves 0.000625 rad on its largest joint, the direction kept.
  robot::JointVector dq =
      fem::joint_step(J, T, robot::JointVector::Zero(), limits, step).value().dq_rad;
  CHECK_THAT(dq[0], WithinAbs(-0.000625, 1e-15));
  CHECK_THAT(dq[1], WithinAbs(0.0003125, 1e-15));
  // After a step the same way, the full step fits: unchanged.
  step.last_step_rad << -0.0015, 0.0008, 0.0, 0.0, 0.0, 0.0;
  dq = fem::joint_step(J, T, robot::JointVector::Zero(), limits, step).value().dq_rad;
  CHECK_THAT(dq[0], WithinAbs(-0.002, 1e-15));
  CHECK_THAT(dq[1], WithinAbs(0.001, 1e-15));
  // After a step the other way, it brakes by a_max dt^2 on the joint that must change most.
  step.last_step_rad << 0.002, 0.0, 0.0, 0.0, 0.0, 0.0;
  dq = fem::joint_step(J, T, robot::JointVector::Zero(), limits, step).value().dq_rad;
  CHECK_THAT(dq[0], WithinAbs(0.002 - 0.000625, 1e-15));
  CHECK((dq - step.last_step_rad).cwiseAbs().maxCoeff() <= 0.000625 + 1e-15);
}

TEST_CASE("Joint metric: the wrist's distance from its singularity and each joint's lever",
          "[inverse]") {
  const robot::SerialChain chain = robot::SerialChain::rv1a();
  const Eigen::Isometry3d X_EB(Eigen::Translation3d(0.0, 0.0, 0.02));  // simple.toml's holder
  const double length_m = 0.12;
  const auto frames = [&](double q5_deg) {
    robot::JointVector q;
    q << 0.0, 47.5, 128.2, 0.0, q5_deg, 0.0;
    return chain.forward_kinematics(q * M_PI / 180.0);
  };
  // The axes of joints 4 and 6 meet at the angle of joint 5 (a spherical wrist).
  CHECK_THAT(fem::wrist_singularity_angle(frames(0.6)), WithinAbs(0.6 * M_PI / 180.0, 1e-12));
  CHECK_THAT(fem::wrist_singularity_angle(frames(-30.0)), WithinAbs(M_PI / 6.0, 1e-12));

  // At the singularity joints 4 and 6 only roll the needle: the smallest scale, a full roll row.
  const robot::LinkFrames singular = frames(0.0);
  fem::JointMetric metric = fem::joint_metric(singular, singular.back() * X_EB, length_m);
  CHECK(metric.scale[3] == fem::kMinJointScale);
  CHECK(metric.scale[5] == fem::kMinJointScale);
  CHECK_THAT(std::abs(metric.roll_row_m[3]), WithinRel(length_m, 1e-12));
  CHECK_THAT(std::abs(metric.roll_row_m[5]), WithinRel(length_m, 1e-12));
  CHECK(metric.scale[1] == 1.0);  // the shoulder moves the needle by more than its length
  CHECK(metric.scale[4] == 1.0);  // joint 5 tilts the needle about a point 92 mm above its base

  // At q5 = 30 deg joint 4 tilts the needle by sin 30 deg per radian and moves its base, 92 mm
  // from the wrist's centre along the needle, by 0.092 sin 30 deg across it.
  const robot::LinkFrames bent = frames(30.0);
  metric = fem::joint_metric(bent, bent.back() * X_EB, length_m);
  CHECK_THAT(metric.scale[3], WithinRel((length_m * 0.5 + 0.092 * 0.5) / length_m, 1e-9));
  CHECK_THAT(std::abs(metric.roll_row_m[3]), WithinRel(length_m * std::cos(M_PI / 6.0), 1e-9));
}

TEST_CASE("Joint step: a joint with a small scale turns further, in rolls that cancel",
          "[inverse]") {
  robot::JointLimits limits = unit_limits();
  limits.acceleration_max_rad_s2.setConstant(1e6);  // not what this case is about
  // T0 is moved by joint 0 (1 m/rad) and joint 3 (0.1 m/rad); rows 1-3 by joints 1, 2 and 4.
  fem::ObjectiveJacobian J = fem::ObjectiveJacobian::Zero();
  J(0, 0) = 1.0;
  J(0, 3) = 0.1;
  J(1, 1) = 1.0;
  J(2, 2) = 1.0;
  J(3, 4) = 1.0;
  const Eigen::Vector4d T(0.001, 0.0, 0.0, 0.0);
  fem::JointStepLimits step{.damping = 0.0, .max_step_rad = 1.0, .period_s = 0.025};
  // Unscaled, the minimum-norm step leaves the weak joint 3 nearly still.
  robot::JointVector dq =
      fem::joint_step(J, T, robot::JointVector::Zero(), limits, step).value().dq_rad;
  CHECK_THAT(dq[3], WithinRel(0.1 * dq[0], 1e-12));
  // Scaled by its lever (0.1), joint 3 is as cheap per unit of T as joint 0: they share T0.
  step.scale[3] = 0.1;
  dq = fem::joint_step(J, T, robot::JointVector::Zero(), limits, step).value().dq_rad;
  CHECK_THAT(dq[0], WithinAbs(-0.0005, 1e-15));
  CHECK_THAT(dq[3], WithinAbs(-0.005, 1e-15));
  // Joints 3 and 5 both roll the needle (roll row 1 each) and joint 5 is as cheap: the roll row
  // asks their rolls to cancel, and of the steps that do, the least in z is z0 = -2 T0 / 3,
  // z3 = -z5 = -T0 / 3.
  step.scale[5] = 0.1;
  step.roll_row << 0.0, 0.0, 0.0, 1.0, 0.0, 1.0;
  dq = fem::joint_step(J, T, robot::JointVector::Zero(), limits, step).value().dq_rad;
  CHECK_THAT(dq[0], WithinAbs(-2.0 / 3.0 * 0.001, 1e-15));
  CHECK_THAT(dq[3], WithinAbs(-0.001 / 3.0 / 0.1, 1e-15));
  CHECK_THAT(dq[3] + dq[5], WithinAbs(0.0, 1e-15));
  // The per-step bound is on z: joint 3 may turn max_step_rad / 0.1.
  step.max_step_rad = 0.002;
  dq = fem::joint_step(J, 100.0 * T, robot::JointVector::Zero(), limits, step).value().dq_rad;
  CHECK(std::abs(dq[3]) > 0.002);
  CHECK(std::abs(dq[3]) <= 0.02 + 1e-15);
}

TEST_CASE("Path shape: the largest vertex curvature and the total turning, by hand", "[inverse]") {
  // An L of two 1 mm legs: one vertex turning 90 deg over a mean segment of 1 mm.
  const fem::PathShape l_shape =
      fem::path_shape({{0.0, 0.0, 0.0}, {0.001, 0.0, 0.0}, {0.001, 0.001, 0.0}});
  CHECK_THAT(l_shape.max_curvature_per_m, WithinRel(M_PI / 2.0 / 0.001, 1e-12));
  CHECK_THAT(l_shape.turning_rad, WithinRel(M_PI / 2.0, 1e-12));
  // An S: 45 deg one way, then 45 deg back; the turning adds both senses.
  const fem::PathShape s_shape = fem::path_shape(
      {{0.0, 0.0, 0.0}, {0.001, 0.0, 0.0}, {0.002, 0.001, 0.0}, {0.003, 0.001, 0.0}});
  CHECK_THAT(s_shape.turning_rad, WithinRel(M_PI / 2.0, 1e-12));
  CHECK_THAT(s_shape.max_curvature_per_m,
             WithinRel(M_PI / 4.0 / (0.5 * (0.001 + std::sqrt(2.0) * 0.001)), 1e-12));
  // A straight path neither bends nor turns.
  const fem::PathShape straight = fem::path_shape({{0.0, 0.0, 0.0}, {0.0, 0.0, 0.01}});
  CHECK(straight.max_curvature_per_m == 0.0);
  CHECK(straight.turning_rad == 0.0);
}

TEST_CASE("Joint step: the smoothing costs the step's change from the last period's, by hand",
          "[inverse]") {
  robot::JointLimits limits = unit_limits();
  limits.acceleration_max_rad_s2.setConstant(1e6);
  fem::ObjectiveJacobian J = fem::ObjectiveJacobian::Zero();
  J(0, 0) = 1.0;  // T0 moves with joint 0 only; rows 1-3 with joints 2, 3 and 4
  J(1, 2) = 1.0;
  J(2, 3) = 1.0;
  J(3, 4) = 1.0;
  fem::JointStepLimits step{.damping = 1e-4, .max_step_rad = 1.0, .period_s = 0.025};
  step.smoothing = 1e-3;
  step.last_step_rad << 0.0005, 0.001, 0.0, 0.0, 0.0, 0.0;
  const Eigen::Vector4d T(0.001, 0.0, 0.0, 0.0);
  const robot::JointVector dq =
      fem::joint_step(J, T, robot::JointVector::Zero(), limits, step).value().dq_rad;
  // Joint 0 minimises (dq0 + T0)^2 + d dq0^2 + mu (dq0 - last0)^2.
  CHECK_THAT(dq[0], WithinAbs((-0.001 + 1e-3 * 0.0005) / (1.0 + 1e-4 + 1e-3), 1e-15));
  // Joint 1 moves nothing: it keeps mu / (d + mu) of its last step, decaying.
  CHECK_THAT(dq[1], WithinAbs(0.001 * 1e-3 / 1.1e-3, 1e-15));
}
