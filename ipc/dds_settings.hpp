#pragma once
// A program's DDS settings on the domain a scenario's [daemon] table names (needlesteerd, and the
// plant process that stands in for its robot cell): the same domain, configuration and robot
// namespace, so that the two meet.
#include <string_view>

#include "config/scenario.hpp"
#include "ipc/participant.hpp"

namespace needlesteer::ipc {

/// daemon.dds_domain, daemon.dds_config (the built-in loopback configuration when "") and
/// daemon.robot_namespace; the identity "<program> pid N on HOST"; with daemon.dds_interface,
/// datagrams from that interface and lo only, and NEEDLESTEER_DDS_INTERFACE set to it in the
/// environment for the configuration file. Called at start-up (it sets the environment). DDS
/// Security is the caller's (ipc/dds_security.hpp).
DdsSettings dds_settings(const config::DaemonConfig& daemon, std::string_view program);

}  // namespace needlesteer::ipc
