#pragma once
// Loading a scenario: the built-in default (config/scenarios/simple.toml, compiled in), the
// user's file on top, then the --set overrides; validated as a whole, start pose included.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "config/scenario.hpp"

namespace needlesteer::config {

/// The text of the built-in default scenario (identical to config/scenarios/simple.toml).
std::string_view default_scenario_text();

/// Loads file (or only the default when file is empty), applies overrides ("section.key=value"),
/// validates every value (the start pose's inverse kinematics is not the loader's: see
/// config/start_pose.hpp). Throws ConfigError.
/// program_defaults ("section.key=value") are a program's own defaults, layered between the
/// built-in default and the file (needlesteerd runs the async compliance mode unless told).
/// top_layer, when not empty, is TOML text (named top_layer_source in messages) over everything
/// else: a trajectory received by needlesteerd.
Scenario load_scenario(const std::optional<std::filesystem::path>& file,
                       const std::vector<std::string>& overrides = {},
                       const std::vector<std::string>& program_defaults = {},
                       const std::string& top_layer = {}, const std::string& top_layer_source = {});

/// The plant's scenario of `needlesteer run --plant` (ARCHITECTURE.md section 5b): the controller's
/// file and overrides, then the plant's file and overrides on top, so that a plant file names only
/// what differs from the controller's model. Relative names resolve from the controller's file's
/// folder (one folder for the whole document). Throws ConfigError.
Scenario load_plant_scenario(const std::optional<std::filesystem::path>& controller_file,
                             const std::vector<std::string>& controller_overrides,
                             const std::optional<std::filesystem::path>& plant_file,
                             const std::vector<std::string>& plant_overrides);

}  // namespace needlesteer::config
