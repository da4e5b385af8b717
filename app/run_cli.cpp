#include "app/run_cli.hpp"

#include <iostream>

#include "config/config_error.hpp"
#include "fem/mesh/tet_mesh.hpp"

namespace needlesteer::app {

int run_cli(CLI::App& app, const std::vector<Command>& commands, int argc, char** argv,
            const std::function<void()>& after_parse) {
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
