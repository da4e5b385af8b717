#pragma once
#include <filesystem>

#include <toml++/toml.h>

#include "config/scenario.hpp"

namespace needlesteer::config {

/// Reads and validates every section of a complete scenario document (the built-in default with
/// the user's file and overrides merged on top). base_dir resolves relative file names.
/// Throws ConfigError. Does not check reachability (see start_pose.hpp).
Scenario read_scenario(const toml::table& document, const std::filesystem::path& base_dir);

}  // namespace needlesteer::config
