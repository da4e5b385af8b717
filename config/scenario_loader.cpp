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

namespace {

// A scenario document being layered: its text so far and where relative names resolve.
struct Layers {
  toml::table document = parse_layer(default_scenario_text(), kDefaultSourceName);
  std::filesystem::path base_dir = std::filesystem::current_path();

  void add_overrides(const std::vector<std::string>& arguments) {
    for (const auto& argument : arguments) {
      merge_layer(document, parse_override(argument));
    }
  }
  void add_file(const std::filesystem::path& file, bool sets_base_dir = true) {
    merge_layer(document, parse_layer(read_text_file(file, "scenario file"), file.string()));
    if (sets_base_dir) {
      base_dir = std::filesystem::absolute(file).parent_path();
    }
  }
  Scenario read(std::string source) const {
    Scenario scenario = read_scenario(document, base_dir);
    scenario.source = std::move(source);
    scenario.trajectory.source = trajectory_location(document);
    return scenario;
  }
};

}  // namespace

Scenario load_scenario(const std::optional<std::filesystem::path>& file,
                       const std::vector<std::string>& overrides,
                       const std::vector<std::string>& program_defaults,
                       const std::string& top_layer, const std::string& top_layer_source) {
  Layers layers;
  layers.add_overrides(program_defaults);
  if (file) {
    layers.add_file(*file);
  }
  layers.add_overrides(overrides);
  if (!top_layer.empty()) {
    merge_layer(layers.document, parse_layer(top_layer, top_layer_source));
  }
  return layers.read(file ? file->string() : std::string(kDefaultSourceName));
}

Scenario load_plant_scenario(const std::optional<std::filesystem::path>& controller_file,
                             const std::vector<std::string>& controller_overrides,
                             const std::optional<std::filesystem::path>& plant_file,
                             const std::vector<std::string>& plant_overrides) {
  Layers layers;
  if (controller_file) {
    layers.add_file(*controller_file);
  }
  layers.add_overrides(controller_overrides);
  if (plant_file) {
    layers.add_file(*plant_file, false);
  }
  layers.add_overrides(plant_overrides);
  std::string source =
      plant_file ? plant_file->string()
                 : (controller_file ? controller_file->string() : std::string(kDefaultSourceName));
  for (const std::string& argument : plant_overrides) {
    source += " --plant-set " + argument;
  }
  return layers.read(source);
}

}  // namespace needlesteer::config
