#pragma once
// One insertion run (`needlesteer run`, each value of a sweep, the Python module's run): the
// simulation driven by a controller (inverse: the inverse FE step of the paper; rigid: the same
// loop on pure kinematics, replayed in the deformable simulation; replay: a given joint motion),
// the tracking measured on the deformable state every step, the files written to the output
// folder: trace.csv, summary.json, scene.json (for the plots) and optional VTK frames.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "config/scenario.hpp"
#include "offline/insertion_trace.hpp"
#include "robot/joint_trajectory.hpp"
#include "runtime/insertion_session.hpp"
#include "runtime/session_seam.hpp"

namespace needlesteer::offline {

/// A run: what it runs, loaded (load_request of run_spec.hpp), and where and how it runs.
struct RunRequest {
  config::Scenario scenario;
  runtime::Controller controller = runtime::Controller::inverse;
  std::optional<robot::JointTrajectory> joints;  ///< replay: the motion (else the scenario's push)
  /// A plant with its own scenario, lock-step (plant_coupling.hpp); none: the model is the plant.
  std::optional<config::Scenario> plant;
  std::filesystem::path out_dir;
  bool vtk = false;
  int vtk_every = 10;
  bool progress = false;  ///< a progress line on stderr
  /// Cycle at the scenario's run.rate_Hz on the wall clock (as needlesteerd does), not as fast as
  /// the steps allow: a free-running compliance worker's linearisations then age as they do there.
  bool paced = false;
  int max_steps = 0;  ///< stop after this many cycles (0: the whole insertion)
  /// Called with each step's record, after the files have it (the Python module's trace).
  std::function<void(const StepRecord&)> on_step;
  /// A test's faults in the session (runtime/session_seam.hpp); null otherwise.
  runtime::SessionSeam* seam = nullptr;
};

struct RunResult {
  nlohmann::json summary;
  std::string fault;  ///< empty when the run completed
};

/// Runs and writes the files; throws for bad input (config::ConfigError) and unwritable files.
RunResult run_insertion(const RunRequest& request);

}  // namespace needlesteer::offline
