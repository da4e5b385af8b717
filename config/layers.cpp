#include "config/layers.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "config/config_error.hpp"

namespace needlesteer::config {

namespace {

bool is_dotted_key(std::string_view key) {
  const auto allowed = [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) != 0 || ch == '_' || ch == '-' || ch == '.';
  };
  return !key.empty() && key.front() != '.' && key.back() != '.' &&
         std::all_of(key.begin(), key.end(), allowed) && key.find("..") == std::string_view::npos;
}

std::string trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  const auto last = text.find_last_not_of(" \t");
  return first == std::string_view::npos ? std::string()
                                         : std::string(text.substr(first, last - first + 1));
}

}  // namespace

std::string read_text_file(const std::filesystem::path& file, std::string_view what) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw ConfigError(file.string() + ": cannot open " + std::string(what) + " (" +
                      (std::filesystem::exists(file) ? "not readable" : "no such file") + ")");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

toml::table parse_layer(std::string_view text, const std::string& source_name) {
  try {
    return toml::parse(text, source_name);
  } catch (const toml::parse_error& error) {
    const auto& where = error.source();
    throw ConfigError(source_name + ":" + std::to_string(where.begin.line) + ":" +
                      std::to_string(where.begin.column) +
                      ": TOML syntax error: " + std::string(error.description()));
  }
}

toml::table parse_override(std::string_view argument) {
  const std::string source = "--set " + std::string(argument);
  const auto equals = argument.find('=');
  const std::string key = trim(argument.substr(0, equals));
  if (equals == std::string_view::npos || !is_dotted_key(key)) {
    throw ConfigError("command line " + source +
                      ": expected section.key=value, for example --set gel.young_modulus_Pa=30e3");
  }
  const std::string value = trim(argument.substr(equals + 1));
  try {
    return toml::parse(key + " = " + value, source);
  } catch (const toml::parse_error&) {
    // Not a TOML value: accept a bare word as a string (--set compliance.mode=async).
    const bool bare_word =
        !value.empty() && value.find_first_of("\"'[]{}=#\n") == std::string::npos;
    if (bare_word) {
      return toml::parse(key + " = \"" + value + "\"", source);
    }
    throw ConfigError("command line " + source + ": cannot read the value '" + value +
                      "': expected a number, \"string\", true/false, [array] or {table}");
  }
}

void merge_layer(toml::table& base, toml::table&& layer) {
  for (auto&& [key, node] : layer) {
    toml::table* base_table = base.get_as<toml::table>(key);
    toml::table* layer_table = node.as_table();
    if (base_table != nullptr && layer_table != nullptr) {
      merge_layer(*base_table, std::move(*layer_table));
    } else {
      base.insert_or_assign(key, std::move(node));
    }
  }
}

}  // namespace needlesteer::config
