#pragma once
// needlesteerd's DDS participant with the DDS Security of [daemon.security] (docs/SECURITY.md).
// A security file that Cyclone refuses is a configuration error (exit status 2) that names the
// keys, not a DDS failure.
#include "config/scenario.hpp"
#include "ipc/dds_security.hpp"
#include "ipc/participant.hpp"

namespace needlesteer::daemon {

/// The participant of settings, which carry the security of `scenario.daemon` (dds_settings).
/// With security on, the identity is checked first (its key, its CA); that failing, or Cyclone
/// refusing the participant, throws config::ConfigError naming scenario.source and the keys.
ipc::Participant create_participant(const config::Scenario& scenario,
                                    const ipc::DdsSettings& settings);

}  // namespace needlesteer::daemon
