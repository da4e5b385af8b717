#include "offline/run_spec.hpp"

#include <spdlog/spdlog.h>

#include "config/config_error.hpp"
#include "config/joints_csv.hpp"
#include "config/scenario_loader.hpp"

namespace needlesteer::offline {

namespace {

// A replay's motion: joints_file's (when not ""), else the scenario's [replay] joints file's, else
// none (the scenario's straight push); none for the other controllers.
std::optional<robot::JointTrajectory> replay_joints(runtime::Controller controller,
                                                    const std::string& joints_file,
                                                    const config::Scenario& scenario) {
  if (controller != runtime::Controller::replay) {
    return std::nullopt;
  }
  const robot::JointLimits& limits = scenario.robot.chain.limits();
  if (!joints_file.empty()) {
    return config::read_joints_csv(joints_file, limits);
  }
  if (!scenario.replay.joints_file.empty()) {
    return config::read_joints_csv(scenario.replay.joints_file, limits);
  }
  return std::nullopt;  // the scenario's straight push
}

}  // namespace

ScenarioSource ScenarioSource::with(const std::string& override) const {
  ScenarioSource source = *this;
  source.overrides.push_back(override);
  return source;
}

config::Scenario ScenarioSource::load() const {
  config::Scenario scenario = config::load_scenario(file, overrides);
  spdlog::info("scenario: {} ({} override(s))", scenario.source, overrides.size());
  return scenario;
}

runtime::Controller controller_named(const std::string& name) {
  for (const runtime::Controller controller :
       {runtime::Controller::inverse, runtime::Controller::rigid, runtime::Controller::replay}) {
    if (name == runtime::controller_name(controller)) {
      return controller;
    }
  }
  throw config::ConfigError("controller \"" + name + "\": allowed inverse, rigid or replay");
}

RunRequest request_for(const RunSpec& spec, config::Scenario scenario) {
  RunRequest request;
  request.controller = spec.controller;
  request.joints = replay_joints(spec.controller, spec.joints_file, scenario);
  if (spec.plant) {
    request.plant = config::load_plant_scenario(spec.scenario.file, spec.scenario.overrides,
                                                spec.plant->file, spec.plant->overrides);
    spdlog::info("plant: {}", request.plant->source);
  }
  request.scenario = std::move(scenario);
  return request;
}

RunRequest load_request(const RunSpec& spec) { return request_for(spec, spec.scenario.load()); }

}  // namespace needlesteer::offline
