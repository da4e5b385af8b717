#pragma once
// The options every needlesteer subcommand shares: an optional scenario file as the first
// positional argument (the built-in default when absent) and repeatable --set overrides.
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "config/scenario.hpp"

namespace needlesteer::app {

struct ScenarioOptions {
  std::string file;  ///< "" = built-in default
  std::vector<std::string> overrides;
  /// The program's own defaults over the built-in scenario ("section.key=value", below the file).
  std::vector<std::string> program_defaults;

  /// Registers SCENARIO and --set on command.
  void add_to(CLI::App& command);
  /// Loads and validates the scenario; throws config::ConfigError.
  [[nodiscard]] config::Scenario load() const;
  /// The same with a TOML layer over everything (named source_name in messages).
  [[nodiscard]] config::Scenario load_with(const std::string& layer,
                                           const std::string& source_name) const;
};

/// A subcommand of app that takes the scenario options (SCENARIO, --set).
CLI::App* add_scenario_command(CLI::App& app, const std::string& name,
                               const std::string& description, ScenarioOptions& options);

}  // namespace needlesteer::app
