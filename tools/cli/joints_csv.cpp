#include "tools/cli/joints_csv.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <vector>

#include "config/config_error.hpp"
#include "config/layers.hpp"

namespace needlesteer::cli {

namespace {

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string_view field = line.substr(start, comma - start);
    while (!field.empty() && (field.front() == ' ' || field.front() == '\t')) {
      field.remove_prefix(1);
    }
    while (!field.empty() &&
           (field.back() == ' ' || field.back() == '\t' || field.back() == '\r')) {
      field.remove_suffix(1);
    }
    fields.push_back(field);
    if (comma == std::string_view::npos) {
      return fields;
    }
    start = comma + 1;
  }
}

// Column index of each required name in the header.
std::array<std::size_t, 7> required_columns(const std::vector<std::string_view>& header,
                                            const std::string& source) {
  static const std::array<std::string_view, 7> names{"t_s",    "q1_rad", "q2_rad", "q3_rad",
                                                     "q4_rad", "q5_rad", "q6_rad"};
  std::array<std::size_t, 7> columns{};
  for (std::size_t k = 0; k < names.size(); ++k) {
    const auto found = std::find(header.begin(), header.end(), names[k]);
    if (found == header.end()) {
      throw config::ConfigError(source + ":1: missing column \"" + std::string(names[k]) +
                                "\": the header must name t_s and q1_rad .. q6_rad");
    }
    columns[k] = static_cast<std::size_t>(found - header.begin());
  }
  return columns;
}

double parse_field(std::string_view field, const std::string& where) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (error != std::errc() || end != field.data() + field.size() || !std::isfinite(value)) {
    throw config::ConfigError(where + " = \"" + std::string(field) + "\": not a finite number");
  }
  return value;
}

}  // namespace

robot::JointTrajectory parse_joints_csv(std::string_view text, const std::string& source) {
  robot::JointTrajectory trajectory;
  std::array<std::size_t, 7> columns{};
  std::size_t line_number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) {
      continue;
    }
    const std::vector<std::string_view> fields = split_fields(line);
    if (line_number == 1) {
      columns = required_columns(fields, source);
      continue;
    }
    const std::string where = source + ":" + std::to_string(line_number);
    std::array<double, 7> values{};
    for (std::size_t k = 0; k < columns.size(); ++k) {
      if (columns[k] >= fields.size()) {
        throw config::ConfigError(where + ": only " + std::to_string(fields.size()) +
                                  " columns, the header has more");
      }
      values[k] =
          parse_field(fields[columns[k]], where + ": column " + std::to_string(columns[k] + 1));
    }
    if (!trajectory.empty() && values[0] <= trajectory.duration_s()) {
      throw config::ConfigError(where + ": t_s = " + std::string(fields[columns[0]]) +
                                ": times must increase from row to row");
    }
    trajectory.add(values[0], Eigen::Map<const robot::JointVector>(values.data() + 1));
  }
  if (trajectory.size() < 2) {
    throw config::ConfigError(source + ": needs a header and at least two rows of joints");
  }
  return trajectory;
}

robot::JointTrajectory read_joints_csv(const std::filesystem::path& file) {
  return parse_joints_csv(config::read_text_file(file, "joints file"), file.string());
}

}  // namespace needlesteer::cli
