#pragma once
#include <stdexcept>
#include <string>

namespace needlesteer::config {

/// Invalid configuration or user input. The message is one line that names where the value came
/// from (file and line, or the --set argument), the key, the value and what is allowed. Programs
/// print it and exit with status 2.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace needlesteer::config
