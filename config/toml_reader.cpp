#include "config/toml_reader.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

#include "config/config_error.hpp"
#include "config/suggest.hpp"

namespace needlesteer::config {

namespace {

// A value as a user would write it, on one line: numbers in their shortest exact form.
std::string value_text(const toml::node& node) {
  if (const auto* array = node.as_array()) {
    std::string text = "[";
    for (std::size_t i = 0; i < array->size(); ++i) {
      text += (i > 0 ? ", " : "") + value_text(*array->get(i));
    }
    return text + "]";
  }
  if (node.is_floating_point()) {
    return format_number(node.value_exact<double>().value_or(0.0));
  }
  if (node.is_string()) {
    return "\"" + node.value_exact<std::string>().value_or(std::string()) + "\"";
  }
  std::ostringstream out;
  node.visit([&out](const auto& concrete) { out << concrete; });
  std::string text = out.str();
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) {
    out += (out.empty() ? "" : ", ") + item;
  }
  return out;
}

[[noreturn]] void fail_at(const toml::node& node, const std::string& key,
                          std::string_view problem) {
  throw ConfigError(describe_location(node.source()) + ": " + key + " = " + value_text(node) +
                    ": " + std::string(problem));
}

double number_at(const toml::node& node, const std::string& key, const Range& range,
                 std::string_view why = {}) {
  const std::optional<double> value = node.value<double>();
  if (!node.is_number() || !value) {
    fail_at(node, key, "expected a number, " + range.describe());
  }
  if (!range.contains(*value)) {
    fail_at(node, key,
            "out of range: allowed " + range.describe() +
                (why.empty() ? std::string() : " (" + std::string(why) + ")"));
  }
  return *value;
}

}  // namespace

std::string describe_location(const toml::source_region& where) {
  std::string path = where.path ? *where.path : std::string("<unknown>");
  if (path.rfind("--set", 0) == 0) {
    return "command line " + path;
  }
  if (where.begin.line == 0) {
    return path;
  }
  return path + ":" + std::to_string(where.begin.line);
}

TableReader::TableReader(const toml::table& table, std::string path)
    : table_(&table), path_(std::move(path)) {}

std::string TableReader::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

std::string TableReader::location() const { return describe_location(table_->source()); }

const toml::node& TableReader::require(std::string_view key) {
  known_.emplace_back(key);
  const toml::node* node = table_->get(key);
  if (node == nullptr) {
    throw ConfigError(location() + ": missing key " + key_path(key) +
                      (path_.empty() ? std::string() : " in [" + path_ + "]"));
  }
  return *node;
}

std::filesystem::path TableReader::existing_file(std::string_view key,
                                                 const std::filesystem::path& base_dir) {
  const std::string name = text(key);
  if (name.empty()) {
    return {};
  }
  std::filesystem::path file = base_dir / name;
  if (!std::filesystem::is_regular_file(file)) {
    fail(key, "no such file: " + file.string() +
                  " (relative names are resolved from the scenario's folder)");
  }
  return file;
}

void TableReader::moved(std::string_view key, std::string_view new_key_path) {
  if (table_->contains(key)) {
    fail(key, "this key moved: set " + std::string(new_key_path) + " instead");
  }
}

void TableReader::fail(std::string_view key, std::string_view problem) const {
  const toml::node* node = table_->get(key);
  if (node == nullptr) {
    throw ConfigError(location() + ": " + key_path(key) + ": " + std::string(problem));
  }
  fail_at(*node, key_path(key), problem);
}

void TableReader::fail_element(std::string_view key, std::size_t index,
                               std::string_view problem) const {
  const toml::array* array = table_->get_as<toml::array>(key);
  if (array == nullptr || index >= array->size()) {
    fail(key, problem);
  }
  fail_at(*array->get(index), key_path(key) + "[" + std::to_string(index) + "]", problem);
}

double TableReader::number(std::string_view key, const Range& range, std::string_view why) {
  return number_at(require(key), key_path(key), range, why);
}

int TableReader::integer(std::string_view key, const Range& range) {
  const toml::node& node = require(key);
  const std::optional<std::int64_t> value = node.value_exact<std::int64_t>();
  if (!value) {
    fail_at(node, key_path(key), "expected an integer, " + range.describe());
  }
  const auto as_double = static_cast<double>(*value);
  if (!range.contains(as_double) || *value > std::numeric_limits<int>::max() ||
      *value < std::numeric_limits<int>::min()) {
    fail_at(node, key_path(key), "out of range: allowed " + range.describe());
  }
  return static_cast<int>(*value);
}

bool TableReader::boolean(std::string_view key) {
  const toml::node& node = require(key);
  if (!node.is_boolean()) {
    fail_at(node, key_path(key), "expected true or false");
  }
  return node.value_exact<bool>().value_or(false);
}

std::string TableReader::text(std::string_view key) {
  const toml::node& node = require(key);
  if (!node.is_string()) {
    fail_at(node, key_path(key), "expected a string in double quotes");
  }
  return node.value_exact<std::string>().value_or(std::string());
}

std::vector<std::string> TableReader::texts(std::string_view key, std::size_t count) {
  const toml::node& node = require(key);
  const toml::array* array = node.as_array();
  if (array == nullptr || array->size() != count ||
      !array->is_homogeneous(toml::node_type::string)) {
    fail_at(node, key_path(key),
            "expected an array of " + std::to_string(count) + " strings in double quotes");
  }
  std::vector<std::string> values;
  for (const toml::node& element : *array) {
    values.push_back(element.value_exact<std::string>().value_or(std::string()));
  }
  return values;
}

std::string TableReader::choice_among(std::string_view key,
                                      const std::vector<std::string_view>& allowed) {
  const toml::node& node = require(key);
  const std::optional<std::string> value = node.value_exact<std::string>();
  std::vector<std::string> names(allowed.begin(), allowed.end());
  if (!value || std::find(names.begin(), names.end(), *value) == names.end()) {
    fail_at(node, key_path(key), "allowed values: " + join(names));
  }
  return *value;
}

std::vector<double> TableReader::numbers(std::string_view key, std::size_t count,
                                         const Range& range) {
  const toml::node& node = require(key);
  const toml::array* array = node.as_array();
  const std::string expected = "expected an array of " +
                               (count > 0 ? std::to_string(count) + " " : std::string()) +
                               "numbers, each " + range.describe();
  if (array == nullptr || (count > 0 && array->size() != count)) {
    fail_at(node, key_path(key), expected);
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < array->size(); ++i) {
    values.push_back(
        number_at(*array->get(i), key_path(key) + "[" + std::to_string(i) + "]", range));
  }
  return values;
}

Eigen::Vector3d TableReader::vector3(std::string_view key, const Range& range) {
  const std::vector<double> values = numbers(key, 3, range);
  return {values[0], values[1], values[2]};
}

std::vector<std::vector<double>> TableReader::rows(std::string_view key, std::size_t columns) {
  const toml::node& node = require(key);
  const toml::array* array = node.as_array();
  if (array == nullptr) {
    fail_at(node, key_path(key), "expected an array of [" + std::to_string(columns) + " numbers]");
  }
  std::vector<std::vector<double>> result;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& element = *array->get(i);
    const std::string element_key = key_path(key) + "[" + std::to_string(i) + "]";
    const toml::array* row = element.as_array();
    if (row == nullptr || row->size() != columns) {
      fail_at(element, element_key, "expected an array of " + std::to_string(columns) + " numbers");
    }
    std::vector<double> values;
    for (std::size_t j = 0; j < columns; ++j) {
      values.push_back(number_at(*row->get(j), element_key, Range::any()));
    }
    result.push_back(std::move(values));
  }
  return result;
}

std::vector<Eigen::Vector3d> TableReader::points(std::string_view key, std::size_t min_count) {
  std::vector<Eigen::Vector3d> result;
  for (const auto& row : rows(key, 3)) {
    result.emplace_back(row[0], row[1], row[2]);
  }
  if (result.size() < min_count) {
    fail(key, "expected at least " + std::to_string(min_count) + " points [x, y, z]");
  }
  return result;
}

TableReader TableReader::table(std::string_view key) {
  const toml::node& node = require(key);
  const toml::table* sub = node.as_table();
  if (sub == nullptr) {
    fail_at(node, key_path(key), "expected a table ([" + key_path(key) + "] section)");
  }
  return {*sub, key_path(key)};
}

std::vector<TableReader> TableReader::tables(std::string_view key) {
  const toml::node& node = require(key);
  const toml::array* array = node.as_array();
  if (array == nullptr) {
    fail_at(node, key_path(key), "expected an array of tables ([[" + key_path(key) + "]])");
  }
  std::vector<TableReader> result;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& element = *array->get(i);
    const std::string element_key = key_path(key) + "[" + std::to_string(i) + "]";
    if (!element.is_table()) {
      fail_at(element, element_key, "expected a table");
    }
    result.emplace_back(*element.as_table(), element_key);
  }
  return result;
}

void TableReader::finish() const {
  for (const auto& [key, node] : *table_) {
    const std::string name(key.str());
    if (std::find(known_.begin(), known_.end(), name) != known_.end()) {
      continue;
    }
    const std::string suggestion = closest_match(name, known_);
    const std::string scope = path_.empty() ? "at the top level" : "in [" + path_ + "]";
    std::string message = describe_location(key.source()) + ": unknown key " + key_path(name);
    if (!suggestion.empty()) {
      message += " (did you mean " + suggestion + "?)";
    }
    message += "; allowed keys " + scope + ": " + join(known_);
    throw ConfigError(message);
  }
}

}  // namespace needlesteer::config
