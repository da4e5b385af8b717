#include "tools/needlesteer/offline_options.hpp"

namespace needlesteer::tools {

void add_controller_option(CLI::App& command, runtime::Controller& controller) {
  command
      .add_option_function<std::string>(
          "--controller",
          [&controller](const std::string& name) { controller = offline::controller_named(name); },
          "inverse: the inverse FE step; rigid: the rigid-model baseline replayed in the "
          "deformable simulation; replay: --joints FILE.csv or the scenario's push")
      ->check(CLI::IsMember({"inverse", "rigid", "replay"}))
      ->default_str("inverse");
}

std::optional<std::filesystem::path> file_or_none(const std::string& file) {
  if (file.empty()) {
    return std::nullopt;
  }
  return file;
}

offline::ScenarioSource scenario_source(const app::ScenarioOptions& options) {
  return {file_or_none(options.file), options.overrides};
}

}  // namespace needlesteer::tools
