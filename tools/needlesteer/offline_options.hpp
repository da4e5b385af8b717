#pragma once
// What the commands that make offline runs (run, sweep) share on the command line: --controller,
// and the scenario options as the offline layer's ScenarioSource.
#include <filesystem>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "app/scenario_options.hpp"
#include "offline/run_spec.hpp"

namespace needlesteer::tools {

/// Registers --controller inverse|rigid|replay (default inverse) on a command.
void add_controller_option(CLI::App& command, runtime::Controller& controller);

/// A file option's value: "" (not given) is none.
std::optional<std::filesystem::path> file_or_none(const std::string& file);

/// SCENARIO and --set as a run's scenario (needlesteer's commands have no program defaults).
offline::ScenarioSource scenario_source(const app::ScenarioOptions& options);

}  // namespace needlesteer::tools
