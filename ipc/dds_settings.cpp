#include "ipc/dds_settings.hpp"

#include <net/if.h>
#include <unistd.h>

#include <cstdlib>

#include <array>
#include <string>

#include "ipc/dds_error.hpp"

namespace needlesteer::ipc {

DdsSettings dds_settings(const config::DaemonConfig& daemon, std::string_view program) {
  DdsSettings settings;
  settings.domain_id = static_cast<std::uint32_t>(daemon.dds_domain);
  settings.config = daemon.dds_config_file.empty()
                        ? loopback_config()
                        : config_file_uri(daemon.dds_config_file.string());
  settings.robot_namespace = daemon.robot_namespace;
  if (!daemon.dds_interface.empty()) {
    if (if_nametoindex(daemon.dds_interface.c_str()) == 0) {
      throw DdsError("daemon.dds_interface = \"" + daemon.dds_interface +
                     "\": no such network interface on this machine (`ip link` lists them)");
    }
    // The configuration file's ${NEEDLESTEER_DDS_INTERFACE} (Cyclone expands it): at start-up,
    // before the participant and its threads exist.
    setenv("NEEDLESTEER_DDS_INTERFACE", daemon.dds_interface.c_str(), 1);
    settings.interfaces = {"lo"};
    if (daemon.dds_interface != "lo") {
      settings.interfaces.push_back(daemon.dds_interface);
    }
  }
  std::array<char, 256> host{};
  gethostname(host.data(), host.size() - 1);
  settings.identity =
      std::string(program) + " pid " + std::to_string(getpid()) + " on " + host.data();
  return settings;
}

}  // namespace needlesteer::ipc
