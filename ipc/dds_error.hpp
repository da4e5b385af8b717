#pragma once
// Cyclone DDS's C API returns negative codes for errors; these turn them into exceptions at
// set-up (creating entities), where a failure is a configuration problem to report, never in the
// control thread.
#include <dds/dds.h>

#include <stdexcept>
#include <string>

namespace needlesteer::ipc {

struct DdsError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// `result` when it is not an error, else throws DdsError naming `what` and Cyclone's reason.
dds_entity_t checked(dds_entity_t result, const std::string& what);

}  // namespace needlesteer::ipc
