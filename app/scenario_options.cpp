#include "app/scenario_options.hpp"

#include <spdlog/spdlog.h>

#include "config/scenario_loader.hpp"

namespace needlesteer::app {

void ScenarioOptions::add_to(CLI::App& command) {
  command.add_option("scenario", file,
                     "Scenario file (TOML); the built-in default scenario when absent");
  command
      .add_option("--set", overrides,
                  "Override one scenario value: section.key=value (repeatable), "
                  "e.g. --set gel.young_modulus_Pa=30e3")
      ->take_all();
}

config::Scenario ScenarioOptions::load() const {
  std::optional<std::filesystem::path> path;
  if (!file.empty()) {
    path = file;
  }
  config::Scenario scenario = config::load_scenario(path, overrides, program_defaults);
  spdlog::info("scenario: {} ({} override(s))", scenario.source, overrides.size());
  return scenario;
}

config::Scenario ScenarioOptions::load_with(const std::string& layer,
                                            const std::string& source_name) const {
  std::optional<std::filesystem::path> path;
  if (!file.empty()) {
    path = file;
  }
  return config::load_scenario(path, overrides, program_defaults, layer, source_name);
}

CLI::App* add_scenario_command(CLI::App& app, const std::string& name,
                               const std::string& description, ScenarioOptions& options) {
  CLI::App* command = app.add_subcommand(name, description);
  options.add_to(*command);
  return command;
}

}  // namespace needlesteer::app
