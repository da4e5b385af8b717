#include "ipc/dds_error.hpp"

namespace needlesteer::ipc {

dds_entity_t checked(dds_entity_t result, const std::string& what) {
  if (result < 0) {
    throw DdsError(what + ": " + dds_strretcode(result));
  }
  return result;
}

}  // namespace needlesteer::ipc
