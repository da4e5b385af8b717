// `needlesteer run`: the forward insertion simulation driven by a joint-space trajectory
// (--controller replay): from a CSV file, or the scenario's straight push. Writes DIR/trace.csv,
// DIR/summary.json and, with --vtk, DIR/vtk/ frames.
#include <cmath>
#include <iostream>
#include <memory>

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include "config/layers.hpp"
#include "fem/sim/insertion_step.hpp"
#include "fem/sim/replay_trajectory.hpp"
#include "fem/sim/scenario_models.hpp"
#include "tools/cli/insertion_trace.hpp"
#include "tools/cli/joints_csv.hpp"
#include "tools/cli/scenario_options.hpp"
#include "tools/cli/vtk_writer.hpp"
#include "tools/needlesteer/commands.hpp"

namespace needlesteer::tools {

namespace {

struct RunOptions {
  cli::ScenarioOptions scenario;
  std::string controller = "replay";
  std::string joints_file;
  std::string out_dir;
  bool vtk = false;
  int vtk_every = 10;
};

robot::JointTrajectory replay_trajectory(const RunOptions& options,
                                         const config::Scenario& scenario) {
  if (!options.joints_file.empty()) {
    return cli::read_joints_csv(options.joints_file);
  }
  if (!scenario.replay.joints_file.empty()) {
    return cli::read_joints_csv(scenario.replay.joints_file);
  }
  return fem::straight_push(scenario);
}

void write_frame(const std::filesystem::path& dir, int step, const fem::InsertionModel& model,
                 const fem::InsertionData& data, const fem::NeedleState& needle_rest) {
  const std::string stem = fmt::format("{:05d}", step);
  cli::write_gel_vtu(dir / ("gel_" + stem + ".vtu"), model.gel.mesh, data.x_gel,
                     data.x_gel - model.gel_rest_W);
  cli::write_needle_vtu(dir / ("needle_" + stem + ".vtu"), data.needle, needle_rest);
}

void print_summary(const nlohmann::json& s) {
  std::cout << fmt::format(
      "{} steps; punctured: {}{}; max contact force {:.3f} N; inserted {:.1f} mm; anchors max "
      "{}; gel max displacement {:.2f} mm; needle max deflection {:.2f} mm; step time median "
      "{:.1f} ms\n",
      s["steps"].get<int>(), s["punctured"].get<bool>() ? "yes" : "no",
      s["punctured"].get<bool>() ? fmt::format(" (step {})", s["puncture_step"].get<int>()) : "",
      s["max_contact_force_N"].get<double>(), s["insertion_depth_mm"].get<double>(),
      s["anchors_max"].get<int>(), s["gel_max_displacement_mm"].get<double>(),
      s["needle_max_deflection_mm"].get<double>(), s["step_time_ms_median"].get<double>());
}

void run(const RunOptions& options) {
  const config::Scenario scenario = options.scenario.load();
  const robot::JointTrajectory trajectory = replay_trajectory(options, scenario);
  const fem::TetMesh mesh = fem::make_gel_mesh(
      scenario.gel, scenario.gel.is_box()
                        ? std::string()
                        : config::read_text_file(scenario.gel.mesh_file, "gel mesh file"));
  const fem::InsertionModel model = fem::make_insertion_model(scenario, mesh);
  fem::InsertionData data(model);
  const fem::NeedleState needle_rest = data.needle;

  const std::filesystem::path dir =
      options.out_dir.empty() ? scenario.run.output_dir : std::filesystem::path(options.out_dir);
  std::filesystem::create_directories(dir);
  const bool vtk = options.vtk || scenario.run.write_vtk;
  if (vtk) {
    std::filesystem::create_directories(dir / "vtk");
  }
  cli::TraceWriter trace(dir / "trace.csv");
  cli::RunStatistics statistics;
  const double dt = 1.0 / scenario.run.rate_Hz;
  const auto steps = static_cast<int>(std::ceil(trajectory.duration_s() / dt - 1e-9));
  spdlog::info("{} nodes, {} tets; {} steps of {} ms", mesh.node_count(), mesh.tet_count(), steps,
               dt * 1e3);
  std::string fault;
  for (int k = 1; k <= steps; ++k) {
    const double t = k * dt;
    const robot::JointVector q = trajectory.at(t);
    const fem::StepReport report = fem::step(model, data, q);
    if (!report.ok) {
      fault = fmt::format("step {} (t = {:.3f} s): {}", k, t, report.fault);
      break;
    }
    trace.write(k, t, q, report);
    statistics.add(k, report);
    if (vtk && (k % options.vtk_every == 0 || k == steps)) {
      write_frame(dir / "vtk", k, model, data, needle_rest);
    }
  }
  nlohmann::json summary = statistics.to_json();
  summary["scenario"] = scenario.source;
  summary["controller"] = options.controller;
  summary["mode"] = "sync";
  summary["nodes"] = mesh.node_count();
  summary["tets"] = mesh.tet_count();
  summary["puncture_force_N"] = scenario.interaction.puncture_force_N;
  summary["fault"] = fault.empty() ? nlohmann::json() : nlohmann::json(fault);
  std::ofstream(dir / "summary.json") << summary.dump(2) << '\n';
  print_summary(summary);
  spdlog::info("wrote {} and {}", (dir / "trace.csv").string(), (dir / "summary.json").string());
  if (!fault.empty()) {
    throw std::runtime_error("FAULT at " + fault);
  }
}

}  // namespace

cli::Command add_run_command(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* command = cli::add_scenario_command(
      app, "run",
      "Insertion simulation; --controller replay follows a joint trajectory (--joints FILE.csv "
      "or the scenario's [replay] push); writes DIR/trace.csv and DIR/summary.json",
      options->scenario);
  command->add_option("--controller", options->controller, "Who moves the robot")
      ->check(CLI::IsMember({"replay"}))
      ->capture_default_str();
  command->add_option("--joints", options->joints_file,
                      "CSV of t_s, q1_rad..q6_rad to replay (default: replay.joints_file, else "
                      "the push)");
  command->add_option("--out", options->out_dir, "Output folder (default: run.output_dir)");
  command->add_flag("--vtk", options->vtk, "Also write VTK frames to DIR/vtk (ParaView)");
  command->add_option("--vtk-every", options->vtk_every, "Steps between VTK frames")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  return {command, [options] { run(*options); }};
}

}  // namespace needlesteer::tools
