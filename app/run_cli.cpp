#include "app/run_cli.hpp"

#include <iostream>

#include "config/config_error.hpp"
#include "fem/mesh/tet_mesh.hpp"

namespace needlesteer::app {

namespace {

// A group in CLI11's layout (entries indented by two, descriptions from column 30), so that the
// manual page generator reads it as the EXIT STATUS section.
constexpr const char* kExitStatusHelp =
    "Exit status:\n"
    "  0                           success\n"
    "  1                           a failure: the run or the insertion did not complete (a "
    "FAULT),\n"
    "                              the daemon did not answer, or an unexpected error\n"
    "  2                           a bad command line, configuration or input file (a one-line\n"
    "                              message names it)\n";

}  // namespace

int run_cli(CLI::App& app, const std::vector<Command>& commands, int argc, char** argv,
            const std::function<void()>& after_parse) {
  app.footer(kExitStatusHelp);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int status = app.exit(error);
    return status == 0 ? kExitOk : kExitInvalidInput;
  }
  try {
    after_parse();
    for (const Command& command : commands) {
      if (command.app->parsed()) {
        command.run();
      }
    }
    return kExitOk;
  } catch (const std::exception& error) {
    std::cerr << app.get_name() << ": error: " << error.what() << '\n';
    // Bad configuration and bad mesh files are the user's input; anything else is a failure.
    const bool bad_input = dynamic_cast<const config::ConfigError*>(&error) != nullptr ||
                           dynamic_cast<const fem::MeshError*>(&error) != nullptr;
    return bad_input ? kExitInvalidInput : kExitFailure;
  }
}

}  // namespace needlesteer::app
