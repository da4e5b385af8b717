#pragma once
// A scenario document is built in layers: the built-in default, then the user's file, then each
// --set override, each layer replacing what it names. Values keep the source (file and line, or
// the --set argument) of the layer they came from, so that errors point at it.
#include <filesystem>
#include <string>
#include <string_view>

#include <toml++/toml.h>

namespace needlesteer::config {

/// The whole content of a text file the user named; what says what it is for the message
/// ("<file>: cannot open <what> (no such file)"). Throws ConfigError.
std::string read_text_file(const std::filesystem::path& file, std::string_view what);

/// Parses TOML text; source_name is what messages call it. Throws ConfigError on syntax errors.
toml::table parse_layer(std::string_view text, const std::string& source_name);

/// Parses a --set argument "section.key=value" into a one-key document. The value is TOML
/// (numbers, "strings", [arrays], {inline tables}, true/false); a bare word is taken as a string.
toml::table parse_override(std::string_view argument);

/// Merges layer into base: tables merge key by key, anything else (values, arrays) is replaced.
void merge_layer(toml::table& base, toml::table&& layer);

}  // namespace needlesteer::config
