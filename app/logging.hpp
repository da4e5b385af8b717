#pragma once
#include <string>

#include <CLI/CLI.hpp>

namespace needlesteer::app {

/// Adds --log-level to app (inherited by its subcommands) writing into level_name.
void add_log_level_option(CLI::App& app, std::string& level_name);

/// Logs to stderr at the given spdlog level name (trace, debug, info, warn, error, critical, off),
/// so that stdout carries only the program's results.
void setup_logging(const std::string& level_name);

}  // namespace needlesteer::app
