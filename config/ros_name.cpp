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

namespace {

bool token_character(char c, bool first) {
  const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
  return letter || (!first && c >= '0' && c <= '9');
}

}  // namespace

std::string ros_topic_error(const std::string& name) {
  std::string allowed =
      "allowed: '/', '~/' or nothing, then tokens of letters, digits and '_' (not starting with a "
      "digit) separated by '/'";
  std::size_t start = 0;
  if (name.rfind("~/", 0) == 0) {
    start = 2;
  } else if (!name.empty() && name.front() == '/') {
    start = 1;
  }
  if (name.size() > 255) {
    return "longer than 255 characters";
  }
  if (name.find("__") != std::string::npos) {
    return "holds \"__\", which ROS 2 reserves";
  }
  bool token_start = true;
  for (std::size_t i = start; i < name.size(); ++i) {
    const char c = name[i];
    if (c == '/' ? token_start : !token_character(c, token_start)) {
      return allowed;
    }
    token_start = c == '/';
  }
  return token_start ? allowed : std::string();  // empty, or ending with '/'
}

std::string ros_frame_error(const std::string& frame) {
  if (frame.empty()) {
    return "empty: a frame needs a name";
  }
  if (frame.front() == '/') {
    return "starts with '/', which tf2 refuses";
  }
  if (frame.size() > 64) {
    return "longer than 64 characters";
  }
  for (const char c : frame) {
    if (c <= ' ' || c > '~') {
      return "allowed: printable ASCII without spaces";
    }
  }
  return {};
}

}  // namespace needlesteer::config
