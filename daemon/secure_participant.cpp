#include "daemon/secure_participant.hpp"

#include "config/config_error.hpp"
#include "ipc/dds_error.hpp"

namespace needlesteer::daemon {

ipc::Participant create_participant(const config::Scenario& scenario,
                                    const ipc::DdsSettings& settings) {
  const ipc::SecurityFiles& security = scenario.daemon.security;
  if (!security.enabled()) {
    return ipc::Participant(settings);
  }
  const std::string where = scenario.source + ": daemon.security: ";
  if (const std::string problem = ipc::identity_problem(security); !problem.empty()) {
    throw config::ConfigError(where + problem);
  }
  try {
    return ipc::Participant(settings);
  } catch (const ipc::DdsError& error) {
    // Cyclone's security plugins log the reason (a document whose signature does not verify
    // against permissions_ca, a permissions document without a grant for this certificate's
    // subject, a domain the governance does not cover) before the call fails.
    throw config::ConfigError(where + "Cyclone DDS refused the participant with governance = " +
                              security.governance.string() +
                              ", permissions = " + security.permissions.string() + " (" +
                              error.what() + "; its log above gives the reason)");
  }
}

}  // namespace needlesteer::daemon
