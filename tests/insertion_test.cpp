// The forward insertion simulation: chi alone, the puncture switch, sliding anchors,
// and the convergence of the repeated linearised step to the fully converged equilibrium.
#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "config/fem_adapter.hpp"
#include "config/scenario_loader.hpp"
#include "config/start_pose.hpp"
#include "config/straight_push.hpp"
#include "fem/gel/gel_statics.hpp"
#include "fem/needle/needle_statics.hpp"
#include "fem/sim/insertion_step.hpp"

using namespace needlesteer;
using Catch::Matchers::WithinAbs;

namespace {

// The straight insertion on a coarse gel (600 nodes: the tests stay fast), with overrides.
config::Scenario straight_scenario(std::vector<std::string> overrides) {
  overrides.emplace_back("gel.target_nodes=600");
  return config::load_scenario(
      std::filesystem::path(NEEDLESTEER_SOURCE_DIR) / "config/scenarios/straight_insertion.toml",
      overrides);
}

struct Insertion {
  explicit Insertion(const std::vector<std::string>& overrides)
      : scenario(straight_scenario(overrides)),
        model(config::make_insertion_model(scenario, config::require_reachable_start(scenario),
                                           config::make_gel_mesh(scenario.gel, ""))),
        data(model),
        push(config::straight_push(scenario, config::require_reachable_start(scenario))) {}

  [[nodiscard]] robot::JointVector q_at_step(int k) const {
    return push.at(k / scenario.run.rate_Hz);
  }
  fem::StepReport step(int k) {
    fem::StepReport report = fem::step(model, data, q_at_step(k));
    REQUIRE(report.ok);
    REQUIRE(report.nlcp.converged);
    return report;
  }
  // Steps the push from step `from` until `done` holds (or the push ends); returns the last step.
  template <class Done>
  int run_until(int from, const Done& done) {
    const auto last = static_cast<int>(push.duration_s() * scenario.run.rate_Hz);
    for (int k = from; k <= last; ++k) {
      if (done(step(k))) {
        return k;
      }
    }
    return last;
  }

  config::Scenario scenario;
  fem::InsertionModel model;
  fem::InsertionData data;
  robot::JointTrajectory push;
};

double max_node_distance(const fem::NeedleState& a, const fem::NeedleState& b) {
  double largest = 0.0;
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    largest = std::max(largest, (a.nodes[i].x - b.nodes[i].x).norm());
    largest = std::max(largest, (a.nodes[i].R - b.nodes[i].R).norm());
  }
  return largest;
}

}  // namespace

TEST_CASE("chi alone: moving the base moves the needle rigidly, without internal force",
          "[insertion][sanitize]") {
  // Pull the needle back 3 mm (away from the gel: only chi is active), then a general motion.
  Insertion insertion({"replay.push=[[0.0, 0.0], [1.0, -0.003]]"});
  fem::InsertionData& data = insertion.data;
  const robot::JointVector q_back = insertion.q_at_step(40);
  const fem::StepReport report = fem::step(insertion.model, data, q_back);
  REQUIRE(report.ok);
  CHECK(report.constraint_rows == 6);
  // A translation is in the needle's null space: one linearised step is exact.
  const fem::NeedleState expected =
      fem::rigidly_placed(insertion.model.needle, insertion.model.needle_base(q_back));
  CHECK(max_node_distance(data.needle, expected) < 1e-10);
  CHECK(fem::needle_internal_forces(insertion.model.needle, data.needle).norm() < 1e-6);

  // Rotating joints (0.02 rad each, the tip stays clear of the gel): the step linearises the
  // rotation, so it takes a few steps at the same q to land on the rigid placement.
  const robot::JointVector q_moved =
      q_back + (robot::JointVector() << 0.02, -0.02, -0.02, 0.02, -0.02, 0.02).finished();
  const fem::StepReport first = fem::step(insertion.model, data, q_moved);
  REQUIRE(first.constraint_rows == 6);
  for (int k = 0; k < 3; ++k) {
    REQUIRE(fem::step(insertion.model, data, q_moved).ok);
  }
  const fem::NeedleState moved =
      fem::rigidly_placed(insertion.model.needle, insertion.model.needle_base(q_moved));
  // Within the constraint solver's tolerance (1e-9 m: below it chi's violation is left alone).
  const double tolerance = insertion.model.options.nlcp.tolerance_m;
  CHECK(max_node_distance(data.needle, moved) < tolerance);
  CHECK(fem::needle_internal_forces(insertion.model.needle, data.needle).norm() < 1e-6);
  CHECK(fem::needle_deflection(insertion.model.needle, data.needle) < tolerance);
}

TEST_CASE("Puncture: the contact force grows with indentation and the tip punctures at p_f",
          "[insertion]") {
  const double p_f = GENERATE(0.4, 0.8, 1.2, 1.6);
  CAPTURE(p_f);
  Insertion insertion({"interaction.puncture_force_N=" + std::to_string(p_f)});
  double previous_force = 0.0;
  double largest_increment = 0.0;
  int contact_steps = 0;
  fem::StepReport last;
  insertion.run_until(1, [&](const fem::StepReport& report) {
    last = report;
    if (report.contact_force_N > 0.0) {
      ++contact_steps;
      CHECK(report.contact_force_N > previous_force);  // grows with indentation
      largest_increment = std::max(largest_increment, report.contact_force_N - previous_force);
      if (!report.punctured_now) {
        CHECK(report.contact_force_N < p_f);  // no step at or above p_f stays unpunctured
        CHECK(report.phase == fem::ContactPhase::contact);
      }
      previous_force = report.contact_force_N;
    }
    return report.punctured_now;
  });
  REQUIRE(last.punctured_now);
  CHECK(contact_steps > 5);
  // Punctured in the step whose force first reached p_f: at most one step's increment above it.
  CHECK(last.contact_force_N >= p_f);
  CHECK(last.contact_force_N - p_f <= largest_increment);
  CHECK(last.phase == fem::ContactPhase::punctured);
  CHECK(last.anchors == 1);  // the entry point becomes the first anchor
}

TEST_CASE(
    "Sliding: the shaft follows the base, anchors every d_n, friction saturates, "
    "retraction removes anchors",
    "[insertion]") {
  const double d_n = 0.008;
  const double mu_n = 0.05;
  // 10 mm/s (0.25 mm a step) down to a 30 mm advance, then back up to 12 mm.
  Insertion insertion({"interaction.anchor_spacing_m=0.008", "interaction.shaft_friction_N=0.05",
                       "replay.push=[[0.0, 0.0], [3.0, 0.03], [4.8, 0.012]]"});
  const double advance_per_step = 0.01 / insertion.scenario.run.rate_Hz;
  const int punctured = insertion.run_until(1, [](const auto& r) { return r.punctured_now; });
  fem::StepReport previous = insertion.step(punctured + 1);
  std::vector<double> created_at_m{0.0};
  const int last_push = static_cast<int>(3.0 * insertion.scenario.run.rate_Hz);
  for (int k = punctured + 2; k <= last_push; ++k) {
    const fem::StepReport report = insertion.step(k);
    // Once the gel has relaxed from the puncture, and away from the step where a new anchor
    // loads the tissue up to its friction threshold, the shaft slides in by the base's advance.
    if (k > punctured + 8 && report.anchors == previous.anchors) {
      CHECK_THAT(report.inserted_length_m - previous.inserted_length_m,
                 WithinAbs(advance_per_step, 0.02 * advance_per_step));
    }
    if (k > punctured + 8) {
      CHECK_THAT(report.shaft_friction_N, WithinAbs(report.anchors * mu_n, 1e-9));  // slipping
    }
    if (report.anchors > previous.anchors) {
      created_at_m.push_back(report.inserted_length_m);
    }
    previous = report;
  }
  // Anchor k appears once the tip is d_n beyond anchor k - 1, within one step's advance.
  REQUIRE(created_at_m.size() >= 3);
  for (std::size_t k = 2; k < created_at_m.size(); ++k) {
    CHECK_THAT(created_at_m[k] - created_at_m[k - 1],
               WithinAbs(d_n + 0.5 * advance_per_step, 0.5 * advance_per_step + 1e-4));
  }
  const int anchors_in = previous.anchors;
  // Retraction: the anchors the tip is pulled back past go, the others stay on the shaft.
  const auto end = static_cast<int>(insertion.push.duration_s() * insertion.scenario.run.rate_Hz);
  for (int k = last_push + 1; k <= end; ++k) {
    previous = insertion.step(k);
  }
  CHECK(previous.phase == fem::ContactPhase::punctured);
  CHECK(previous.anchors < anchors_in);
  const auto expected_left =
      std::count_if(created_at_m.begin(), created_at_m.end(),
                    [&](double at) { return at < previous.inserted_length_m + 1e-3; });
  CHECK(previous.anchors == expected_left);
}

namespace {

// Largest node motion between two states of the needle and the gel.
double state_change(const fem::NeedleState& needle_a, const Eigen::Matrix3Xd& gel_a,
                    const fem::NeedleState& needle_b, const Eigen::Matrix3Xd& gel_b) {
  return std::max(max_node_distance(needle_a, needle_b),
                  (gel_a - gel_b).colwise().norm().maxCoeff());
}

}  // namespace

TEST_CASE(
    "Repeating the linearised step at a fixed robot converges to the constrained "
    "equilibrium (the paper's footnote 1)",
    "[insertion]") {
  const bool punctured = GENERATE(false, true);
  CAPTURE(punctured);
  // Before puncture: pressing 2 mm into the surface (p_f out of reach); after it: 10 mm inside.
  Insertion insertion(
      {punctured ? "interaction.puncture_force_N=1.0" : "interaction.puncture_force_N=20.0"});
  const int k = insertion.run_until(1, [&](const fem::StepReport& r) {
    return punctured ? r.inserted_length_m > 0.01 : r.tip_depth_m > 0.002;
  });
  const robot::JointVector q = insertion.q_at_step(k);
  fem::InsertionData& data = insertion.data;
  double change = 1.0;
  fem::StepReport last;
  for (int it = 0; it < 50 && change > 1e-12; ++it) {
    const fem::NeedleState needle_before = data.needle;
    const Eigen::Matrix3Xd gel_before = data.x_gel;
    last = fem::step(insertion.model, data, q);
    REQUIRE(last.ok);
    change = state_change(needle_before, gel_before, data.needle, data.x_gel);
  }
  // Warm-started by constraint id from the converged multipliers: nothing left to solve.
  CHECK(last.nlcp.iterations <= 1);
  // Converged to the constraint solver's tolerance (1e-9 m): below it, the solver leaves the
  // warm-started multipliers alone (measured: 1.2e-9 m in contact, 1.8e-12 m punctured).
  const double tolerance = insertion.model.options.nlcp.tolerance_m;
  CHECK(change < 2.0 * tolerance);
  CHECK(data.phase == (punctured ? fem::ContactPhase::punctured : fem::ContactPhase::contact));

  // The independent reference: each body solved to full Newton convergence on its own under the
  // constraint forces H^T lambda as dead loads, the needle clamped at the robot's frame B.
  const Eigen::VectorXd f_needle = data.rows.H_needle().transpose() * data.lambda;
  const Eigen::VectorXd f_gel = data.rows.H_gel().transpose() * data.lambda;
  const fem::NeedleStaticResult needle = fem::solve_needle_static(
      insertion.model.needle,
      fem::rigidly_placed(insertion.model.needle, insertion.model.needle_base(q)), f_needle,
      fem::NeedleStaticOptions{});
  REQUIRE(needle.converged);
  fem::StaticOptions gel_options;
  gel_options.load_steps = 4;
  const fem::StaticResult gel =
      fem::solve_gel_static(insertion.model.gel, insertion.model.gel_rest_W, f_gel, gel_options);
  REQUIRE(gel.converged);
  // Agreement within the same tolerance where the indentation is millimetres (measured: needle
  // 1.0e-9 m in contact and 1.1e-11 m punctured, gel below 1e-13 m).
  CHECK(max_node_distance(needle.state, data.needle) < 2.0 * tolerance);
  CHECK((gel.x - data.x_gel).colwise().norm().maxCoeff() < 2.0 * tolerance);
}

TEST_CASE("A thin needle pressed on the surface buckles at Euler's load: a fault, not a crash",
          "[insertion][sanitize]") {
  // 20 G: free-standing (clamped at the base, free at the tip) it buckles at
  // P = pi^2 E I / (4 L^2) = 0.92 N, below p_f.
  Insertion insertion({"needle.outer_radius_m=0.000454", "needle.inner_radius_m=0.0003015",
                       "interaction.puncture_force_N=3.0"});
  const fem::BeamSection& section = insertion.model.needle.section;
  const double L = insertion.model.needle.length_m;
  const double euler_N = M_PI * M_PI * section.bending_stiffness_Nm2() / (4.0 * L * L);
  std::vector<double> forces{0.0};
  fem::StepReport report;
  for (int k = 1; k < 200; ++k) {
    report = fem::step(insertion.model, insertion.data, insertion.q_at_step(k));
    if (!report.ok) {
      break;
    }
    forces.push_back(report.contact_force_N);
  }
  REQUIRE_FALSE(report.ok);
  CHECK_THAT(std::string(report.fault.c_str()), Catch::Matchers::Contains("buckles"));
  // The step that faults starts from the needle loaded by the last force; the one before was
  // still stable: Euler's load lies between them (1 % for the ghost clamp and the imperfection).
  CHECK(forces.back() >= 0.99 * euler_N);
  CHECK(forces[forces.size() - 2] <= 1.01 * euler_N);
}

TEST_CASE(
    "A constraint solve stopped at its cap further than a micrometre from its laws is refused, "
    "the state left as it was: within it, the step is committed and counted",
    "[insertion]") {
  // 25 mm into the gel, several anchors along the shaft: a coupled problem.
  Insertion insertion({"interaction.puncture_force_N=1.0"});
  const int k =
      insertion.run_until(1, [](const fem::StepReport& r) { return r.inserted_length_m > 0.025; });
  fem::InsertionData& data = insertion.data;
  REQUIRE(data.anchors.size() >= 2);
  // The robot 2 mm further along the push in one step, the solver allowed one sweep.
  const robot::JointVector q_far = insertion.q_at_step(k + 80);
  fem::NlcpOptions& nlcp = insertion.model.options.nlcp;
  const fem::NlcpOptions as_configured = nlcp;
  nlcp.max_iterations = 1;
  const fem::NeedleState needle_before = data.needle;
  const Eigen::Matrix3Xd gel_before = data.x_gel;
  const int steps_before = data.steps;
  const fem::StepReport refused = fem::step(insertion.model, data, q_far);
  INFO("one sweep: violation " << refused.nlcp.violation_m << " m");
  REQUIRE_FALSE(refused.ok);
  CHECK(refused.nlcp.violation_m > fem::kUsableViolation_m);
  CHECK_THAT(std::string(refused.fault.c_str()),
             Catch::Matchers::StartsWith("the constraint solve did not converge (1 iterations, "
                                         "violation ") &&
                 Catch::Matchers::EndsWith(" m, allowed 1e-06 m)"));
  CHECK(max_node_distance(data.needle, needle_before) == 0.0);
  CHECK(data.x_gel == gel_before);
  CHECK(data.steps == steps_before);

  // The next step of the push, a tolerance no solve reaches and a cap of 20 sweeps: the solve
  // stops at its cap a hair from its laws, and the step is committed with it (counted unconverged
  // by the callers).
  nlcp = as_configured;
  nlcp.tolerance_m = 1e-30;
  nlcp.max_iterations = 20;
  const fem::StepReport committed = fem::step(insertion.model, data, insertion.q_at_step(k + 1));
  INFO("the cap " << nlcp.max_iterations << " iterations: violation " << committed.nlcp.violation_m
                  << " m");
  CHECK(committed.ok);
  CHECK_FALSE(committed.nlcp.converged);
  CHECK(committed.nlcp.iterations == nlcp.max_iterations);
  CHECK(committed.nlcp.violation_m <= fem::kUsableViolation_m);
  CHECK(data.steps == steps_before + 1);
}

TEST_CASE("A needle that would hold more anchors than a step has room for is refused, by key",
          "[insertion][sanitize]") {
  const config::Scenario scenario = straight_scenario({"interaction.anchor_spacing_m=0.002"});
  CHECK_THROWS_WITH(
      config::make_insertion_model(scenario, config::require_reachable_start(scenario),
                                   config::make_gel_mesh(scenario.gel, "")),
      Catch::Matchers::StartsWith("interaction.anchor_spacing_m = 0.002: the needle "
                                  "(needle.length_m = ") &&
          Catch::Matchers::Contains("a step holds at most 30 (allowed: anchor_spacing_m >= "
                                    "needle.length_m / 29"));
}
