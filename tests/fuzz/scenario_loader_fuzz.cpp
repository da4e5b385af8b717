// Fuzz target: the scenario loader (config/scenario_loader.hpp) on any TOML text, layered over the
// built-in default as a scenario file would be (the loader's top layer takes text, so no file is
// written). It may refuse the input, with a ConfigError only.
#include <string>

#include "config/config_error.hpp"
#include "config/scenario_loader.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(needlesteer::fuzz::as_text(data, size));
  try {
    needlesteer::config::load_scenario(std::nullopt, {}, {}, text, "fuzz.toml");
  } catch (const needlesteer::config::ConfigError&) {
    // Refused with a message: what bad input should get.
  }
  return 0;
}
