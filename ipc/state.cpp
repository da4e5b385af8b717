#include "ipc/state.hpp"

#include <array>

namespace needlesteer::ipc {

std::string_view to_string(State state) {
  static constexpr std::array<std::string_view, 7> kNames = {
      "IDLE", "READY", "APPROACH", "INSERTING", "HOLD", "DONE", "FAULT"};
  const auto index = static_cast<std::size_t>(state);
  return index < kNames.size() ? kNames[index] : std::string_view("?");
}

std::string_view to_string(FeedbackMode mode) {
  static constexpr std::array<std::string_view, 3> kNames = {"none", "tip", "tip_and_markers"};
  const auto index = static_cast<std::size_t>(mode);
  return index < kNames.size() ? kNames[index] : std::string_view("?");
}

}  // namespace needlesteer::ipc
