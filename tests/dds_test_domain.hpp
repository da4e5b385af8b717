#pragma once
// DDS settings for tests: loopback only (config/dds/loopback.xml) and a domain of this process's
// own (from its pid), so that tests running at the same time do not see each other's samples.
#include <unistd.h>

#include "ipc/participant.hpp"

namespace needlesteer::testing {

inline ipc::DdsSettings test_dds_settings(const char* config_file = "config/dds/loopback.xml") {
  ipc::DdsSettings settings;
  settings.domain_id = 100 + static_cast<std::uint32_t>(::getpid()) % 100;
  settings.config = ipc::config_file_uri(std::string(NEEDLESTEER_SOURCE_DIR) + "/" + config_file);
  return settings;
}

}  // namespace needlesteer::testing
