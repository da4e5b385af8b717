#pragma once
// A run as its callers name it, before anything is loaded: the scenario's file and overrides, the
// controller, a replay's joints file, a plant's file and overrides. `needlesteer run` and
// `needlesteer sweep`, the Python module and a study of many runs describe their runs so and load
// them here alike, so that the same description is the same run whoever asks for it.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "config/scenario.hpp"
#include "offline/insertion_run.hpp"
#include "runtime/insertion_session.hpp"

namespace needlesteer::offline {

/// Where a scenario comes from: a file (none: the built-in default) and "section.key=value"
/// overrides (TOML values, as --set) over it.
struct ScenarioSource {
  std::optional<std::filesystem::path> file;
  std::vector<std::string> overrides;

  /// The same with one more override on top (a sweep's value).
  [[nodiscard]] ScenarioSource with(const std::string& override) const;
  /// Loads and validates it; throws config::ConfigError.
  [[nodiscard]] config::Scenario load() const;
};

/// A plant that is not the controller's model (--plant, --plant-set): a file read over the
/// scenario (none: the scenario itself) and overrides over both (config::load_plant_scenario).
struct PlantSource {
  std::optional<std::filesystem::path> file;
  std::vector<std::string> overrides;
};

/// What a run runs: its scenario, its controller, a replay's motion, a plant of its own.
struct RunSpec {
  ScenarioSource scenario;
  runtime::Controller controller = runtime::Controller::inverse;
  /// replay: a CSV of the motion ("": the scenario's [replay] joints file, else its straight push).
  std::string joints_file;
  std::optional<PlantSource> plant;  ///< none: the model is the plant
};

/// The controller of a name (inverse, rigid, replay); throws config::ConfigError for another.
runtime::Controller controller_named(const std::string& name);

/// The request of spec's run on scenario, which the caller loaded from spec.scenario: the replay's
/// motion and the plant's scenario loaded. Where and how it runs (out_dir, max_steps, ...) is the
/// caller's to set. Throws config::ConfigError for a bad file or value.
RunRequest request_for(const RunSpec& spec, config::Scenario scenario);

/// The same, its scenario loaded from spec.scenario.
RunRequest load_request(const RunSpec& spec);

}  // namespace needlesteer::offline
