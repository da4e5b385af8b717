#include "config/ros_name.hpp"

namespace needlesteer::config {

std::string ros_namespace_error(const std::string& name) {
  if (name.size() > 64) {
    return "longer than 64 characters";
  }
  bool segment_start = true;
  for (const char c : name) {
    const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
    const bool digit = c >= '0' && c <= '9';
    if (c == '/' ? segment_start : !(letter || (!segment_start && (digit || c == '_')))) {
      return "allowed: segments of a letter then letters, digits or '_', separated by '/'";
    }
    segment_start = c == '/';
  }
  if (!name.empty() && segment_start) {
    return "ends with '/'";
  }
  return {};
}

}  // namespace needlesteer::config
