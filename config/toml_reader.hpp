#pragma once
// Typed, validated reading of one TOML table. Every accessor marks its key as known; finish()
// then rejects any other key with the list of allowed ones, so the allowed list is exactly what
// the reading code reads. Every error is a ConfigError naming file:line (or the --set argument),
// the full key, the value and what is allowed.
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>
#include <Eigen/Core>

#include "config/range.hpp"

namespace needlesteer::config {

/// "file:line" for a value parsed from a file, "--set key=value" for a command-line override.
std::string describe_location(const toml::source_region& where);

class TableReader {
 public:
  /// path: the table's key path for messages ("" for the document root, "gel", "obstacles[1]").
  TableReader(const toml::table& table, std::string path);

  double number(std::string_view key, const Range& range, std::string_view why = {});
  int integer(std::string_view key, const Range& range);
  bool boolean(std::string_view key);
  std::string text(std::string_view key);
  /// An array of exactly count strings.
  std::vector<std::string> texts(std::string_view key, std::size_t count);
  /// A string naming one of the enum values of `names`.
  template <class Enum>
  Enum choice(std::string_view key,
              std::initializer_list<std::pair<std::string_view, Enum>> names) {
    std::vector<std::string_view> allowed;
    for (const auto& name : names) {
      allowed.push_back(name.first);
    }
    const std::string value = choice_among(key, allowed);
    for (const auto& name : names) {
      if (name.first == value) {
        return name.second;
      }
    }
    return names.begin()->second;  // unreachable: choice_among accepted value
  }
  /// An array of exactly count numbers (count 0: any length), each within range.
  std::vector<double> numbers(std::string_view key, std::size_t count, const Range& range);
  Eigen::Vector3d vector3(std::string_view key, const Range& range = Range::any());
  /// An array of [x, y, z] arrays, at least min_count of them.
  std::vector<Eigen::Vector3d> points(std::string_view key, std::size_t min_count);
  /// An array of arrays of exactly columns numbers each.
  std::vector<std::vector<double>> rows(std::string_view key, std::size_t columns);
  TableReader table(std::string_view key);
  /// An array of tables (an array of inline tables or [[key]] sections); may be empty.
  std::vector<TableReader> tables(std::string_view key);

  /// A file name: "" (none, an empty path) or an existing file, relative to base_dir (the
  /// scenario's folder).
  std::filesystem::path existing_file(std::string_view key, const std::filesystem::path& base_dir);
  /// A key that moved elsewhere is refused naming its new place (not as an unknown key).
  void moved(std::string_view key, std::string_view new_key_path);
  /// Rejects keys that no accessor read. Call after reading everything.
  void finish() const;

  /// Throws a ConfigError located at key's value: "<where>: <path.key> = <value>: <problem>".
  [[noreturn]] void fail(std::string_view key, std::string_view problem) const;
  /// The same for element index of the array at key.
  [[noreturn]] void fail_element(std::string_view key, std::size_t index,
                                 std::string_view problem) const;
  [[nodiscard]] std::string key_path(std::string_view key) const;
  /// Where the table itself was defined, for errors that concern it as a whole.
  [[nodiscard]] std::string location() const;

 private:
  std::string choice_among(std::string_view key, const std::vector<std::string_view>& allowed);
  const toml::node& require(std::string_view key);

  const toml::table* table_;
  std::string path_;
  std::vector<std::string> known_;
};

}  // namespace needlesteer::config
