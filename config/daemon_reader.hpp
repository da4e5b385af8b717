#pragma once
// The [daemon] section of a scenario (needlesteerd, docs/configuration.md "[daemon]"): its
// guards, its DDS domain, configuration and interface, and [daemon.security]'s files.
#include <filesystem>

#include "config/scenario.hpp"
#include "config/toml_reader.hpp"

namespace needlesteer::config {

/// base_dir resolves relative file names. Throws ConfigError naming the key and the value.
DaemonConfig read_daemon(TableReader table, const std::filesystem::path& base_dir);

}  // namespace needlesteer::config
