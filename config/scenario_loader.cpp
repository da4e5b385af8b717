#include "config/scenario_loader.hpp"

#include <fstream>
#include <sstream>

#include "config/config_error.hpp"
#include "config/layers.hpp"
#include "config/scenario_reader.hpp"
#include "config/toml_reader.hpp"

namespace needlesteer::config {

namespace {

constexpr const char* kDefaultSourceName =
    "built-in default scenario (config/scenarios/simple.toml)";

// Where the start pose is derived from, for the reachability message.
std::string trajectory_location(const toml::table& document) {
  const toml::node* points = document.at_path("trajectory.points_m").node();
  return points != nullptr ? describe_location(points->source()) : std::string(kDefaultSourceName);
}

}  // namespace

Scenario load_scenario(const std::optional<std::filesystem::path>& file,
                       const std::vector<std::string>& overrides,
                       const std::vector<std::string>& program_defaults,
                       const std::string& top_layer, const std::string& top_layer_source) {
  toml::table document = parse_layer(default_scenario_text(), kDefaultSourceName);
  for (const auto& argument : program_defaults) {
    merge_layer(document, parse_override(argument));
  }
  std::filesystem::path base_dir = std::filesystem::current_path();
  if (file) {
    merge_layer(document, parse_layer(read_text_file(*file, "scenario file"), file->string()));
    base_dir = std::filesystem::absolute(*file).parent_path();
  }
  for (const auto& argument : overrides) {
    merge_layer(document, parse_override(argument));
  }
  if (!top_layer.empty()) {
    merge_layer(document, parse_layer(top_layer, top_layer_source));
  }
  Scenario scenario = read_scenario(document, base_dir);
  scenario.source = file ? file->string() : std::string(kDefaultSourceName);
  scenario.trajectory.source = trajectory_location(document);
  return scenario;
}

}  // namespace needlesteer::config
