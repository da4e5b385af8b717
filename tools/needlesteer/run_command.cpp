// `needlesteer run`: an insertion driven by a controller: inverse (the inverse FE step of the
// paper, the default), rigid (the naive rigid-model baseline, replayed in the deformable
// simulation) or replay (a given joint motion: --joints FILE.csv or the scenario's [replay]).
// Writes DIR/trace.csv, DIR/summary.json, DIR/scene.json and, with --vtk, DIR/vtk/ frames.
#include <unistd.h>

#include <iostream>
#include <memory>

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include "app/scenario_options.hpp"
#include "offline/insertion_run.hpp"
#include "offline/run_spec.hpp"
#include "tools/needlesteer/commands.hpp"
#include "tools/needlesteer/offline_options.hpp"

namespace needlesteer::tools {

namespace {

struct RunOptions {
  app::ScenarioOptions scenario;
  runtime::Controller controller = runtime::Controller::inverse;
  std::string joints_file;
  std::string plant_file;
  std::vector<std::string> plant_overrides;
  std::string out_dir;
  bool vtk = false;
  bool paced = false;
  int max_steps = 0;
  int vtk_every = 10;
};

// The forward simulation's quantities: what a replay shows.
void print_insertion(const nlohmann::json& s) {
  std::cout << fmt::format(
      "{} controller, {} steps{}; punctured: {}{}; max contact force {:.3f} N; inserted {:.1f} "
      "mm; anchors max {}; gel max displacement {:.2f} mm; needle max deflection {:.2f} mm; "
      "step time median {:.1f} ms\n",
      s["controller"].get<std::string>(), s["steps"].get<int>(),
      s["completed"].get<bool>() ? "" : " (FAULT)", s["punctured"].get<bool>() ? "yes" : "no",
      s["punctured"].get<bool>() ? fmt::format(" (step {})", s["puncture_step"].get<int>()) : "",
      s["max_contact_force_N"].get<double>(), s["insertion_depth_mm"].get<double>(),
      s["anchors_max"].get<int>(), s["gel_max_displacement_mm"].get<double>(),
      s["needle_max_deflection_mm"].get<double>(), s["step_time_ms_median"].get<double>());
}

// The plant's true errors beside the model's (needlesteer run --plant).
void print_plant_tracking(const nlohmann::json& s) {
  std::cout << fmt::format(
      "plant (true): target error mean {:.3f} mm, max {:.3f} mm, final {:.3f} mm; obstacle hits "
      "{}; feedback {} ({} measurements accepted, {} refused)\n",
      s["plant_target_error_mean_mm"].get<double>(), s["plant_target_error_max_mm"].get<double>(),
      s["plant_final_target_error_mm"].get<double>(), s["plant_obstacle_hits"].get<int>(),
      s["feedback_mode"].get<std::string>(), s["measurements_accepted"].get<int>(),
      s["measurements_refused"].get<int>());
}

// How well a controller followed the path, after how hard the path is.
void print_tracking(const nlohmann::json& s) {
  const double curvature = s["path_max_curvature_per_m"].get<double>();
  std::cout << fmt::format(
      "path: largest rest curvature {:.2f} /m ({:.2f} times the needle's yield curvature {:.2f} "
      "/m), turning {:.1f} deg\n",
      curvature, curvature / s["needle_yield_curvature_per_m"].get<double>(),
      s["needle_yield_curvature_per_m"].get<double>(), s["path_turning_deg"].get<double>());
  std::cout << fmt::format(
      "target error mean {:.3f} mm, max {:.3f} mm, final {:.3f} mm; path error mean {:.3f} mm, "
      "max {:.3f} mm; obstacle hits {}\n",
      s["target_error_mean_mm"].get<double>(), s["target_error_max_mm"].get<double>(),
      s["final_target_error_mm"].get<double>(), s["path_error_mean_mm"].get<double>(),
      s["path_error_max_mm"].get<double>(), s["obstacle_hits"].get<int>());
}

// The run the options describe: --plant or --plant-set make a plant of its own.
offline::RunSpec run_spec(const RunOptions& options) {
  offline::RunSpec spec{scenario_source(options.scenario), options.controller, options.joints_file,
                        std::nullopt};
  if (!options.plant_file.empty() || !options.plant_overrides.empty()) {
    spec.plant = offline::PlantSource{file_or_none(options.plant_file), options.plant_overrides};
  }
  return spec;
}

void run(const RunOptions& options) {
  offline::RunRequest request = offline::load_request(run_spec(options));
  request.out_dir = options.out_dir.empty() ? request.scenario.run.output_dir
                                            : std::filesystem::path(options.out_dir);
  request.vtk = options.vtk || request.scenario.run.write_vtk;
  request.vtk_every = options.vtk_every;
  request.progress = ::isatty(STDERR_FILENO) == 1;
  request.paced = options.paced;
  request.max_steps = options.max_steps;
  const offline::RunResult result = offline::run_insertion(request);
  print_insertion(result.summary);
  if (request.controller != runtime::Controller::replay) {  // a replay does not follow the path
    print_tracking(result.summary);
  }
  if (request.plant) {
    print_plant_tracking(result.summary);
  }
  spdlog::info("wrote {}/trace.csv, summary.json and scene.json", request.out_dir.string());
  if (!result.fault.empty()) {
    throw std::runtime_error("FAULT at " + result.fault);
  }
}

}  // namespace

app::Command add_run_command(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* command = app::add_scenario_command(
      app, "run",
      "Insertion simulation driven by a controller (inverse, rigid or replay); writes "
      "DIR/trace.csv, DIR/summary.json and DIR/scene.json",
      options->scenario);
  add_controller_option(*command, options->controller);
  command->add_option("--joints", options->joints_file,
                      "replay: CSV of t_s, q1_rad..q6_rad (default: replay.joints_file, else "
                      "the push)");
  command
      ->add_option("--plant", options->plant_file,
                   "Run against a plant that is not the model: PLANT.toml read over the "
                   "scenario (it names what differs), lock-step, its sensors feeding the "
                   "controller (feedback.mode); the summary adds the plant's true errors")
      ->check(CLI::ExistingFile);
  command
      ->add_option("--plant-set", options->plant_overrides,
                   "Override one value of the plant's scenario: section.key=value (repeatable); "
                   "without --plant the plant is the scenario with these changes")
      ->take_all();
  command->add_option("--out", options->out_dir, "Output folder (default: run.output_dir)");
  command->add_flag("--paced", options->paced,
                    "Cycle at run.rate_Hz on the wall clock, as needlesteerd does (with "
                    "compliance.mode=async: the free-running worker ages as it does there)");
  command
      ->add_option("--max-steps", options->max_steps,
                   "Stop after this many steps' worth of progress (0: the whole insertion)")
      ->check(CLI::NonNegativeNumber);
  command->add_flag("--vtk", options->vtk, "Also write VTK frames to DIR/vtk (ParaView)");
  command->add_option("--vtk-every", options->vtk_every, "Steps between VTK frames")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  return {command, [options] { run(*options); }};
}

}  // namespace needlesteer::tools
