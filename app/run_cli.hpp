#pragma once
#include <functional>
#include <vector>

#include <CLI/CLI.hpp>

namespace needlesteer::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitInvalidInput = 2;  ///< bad command line or configuration

/// A subcommand and what it does once its options are parsed.
struct Command {
  CLI::App* app;
  std::function<void()> run;
};

/// Parses argv into app, calls after_parse (logging set-up), then runs the chosen command.
/// Exit statuses: 2 for command-line and configuration errors (one-line message on stderr),
/// 1 for any other failure, 0 on success; --help says so in its footer (and the manual page,
/// scripts/help_to_man.py, in its EXIT STATUS).
int run_cli(CLI::App& app, const std::vector<Command>& commands, int argc, char** argv,
            const std::function<void()>& after_parse);

}  // namespace needlesteer::app
