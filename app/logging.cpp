#include "app/logging.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

namespace needlesteer::app {

void add_log_level_option(CLI::App& app, std::string& level_name) {
  app.add_option("--log-level", level_name, "Log level on stderr")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
      ->capture_default_str();
}

void setup_logging(const std::string& level_name) {
  auto logger = spdlog::stderr_color_mt("needlesteer");
  logger->set_level(spdlog::level::from_str(level_name));
  logger->set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  spdlog::set_default_logger(logger);
}

}  // namespace needlesteer::app
