#include "config/joints_csv.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "config/config_error.hpp"
#include "config/layers.hpp"
#include "config/range.hpp"

namespace needlesteer::config {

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
                                            const std::string& where) {
  static const std::array<std::string_view, 7> names{"t_s",    "q1_rad", "q2_rad", "q3_rad",
                                                     "q4_rad", "q5_rad", "q6_rad"};
  std::array<std::size_t, 7> columns{};
  for (std::size_t k = 0; k < names.size(); ++k) {
    const auto found = std::find(header.begin(), header.end(), names[k]);
    if (found == header.end()) {
      throw ConfigError(where + ": missing column \"" + std::string(names[k]) +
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
    throw ConfigError(where + " = \"" + std::string(field) + "\": not a finite number");
  }
  return value;
}

// "column 3 (q2_rad) = 3: outside the robot's joint limits: allowed ..." for joint (0-based).
std::string limit_message(int joint, std::size_t column, double q,
                          const robot::JointLimits& limits) {
  constexpr double kDegPerRad = 180.0 / std::numbers::pi;
  const std::string name = "q" + std::to_string(joint + 1) + "_rad";
  const double lower = limits.lower_rad[joint];
  const double upper = limits.upper_rad[joint];
  std::string message = "column " + std::to_string(column + 1);
  message += " (" + name + ") = " + config::format_number(q);
  message += ": outside the robot's joint limits: allowed " + config::format_rounded(lower);
  message += " <= " + name + " <= " + config::format_rounded(upper);
  message += " (robot.joint_min_deg / joint_max_deg: " + config::format_rounded(lower * kDegPerRad);
  message += " / " + config::format_rounded(upper * kDegPerRad) + " deg)";
  return message;
}

// A joint the robot cannot reach is the file's fault, found here rather than at the step that
// would command it.
void require_within_limits(const std::array<double, 7>& values, const robot::JointLimits& limits,
                           const std::array<std::size_t, 7>& columns, const std::string& where) {
  for (int joint = 0; joint < robot::kJointCount; ++joint) {
    const auto k = static_cast<std::size_t>(joint) + 1;  // t_s first
    if (values[k] < limits.lower_rad[joint] || values[k] > limits.upper_rad[joint]) {
      throw ConfigError(where + ": " + limit_message(joint, columns[k], values[k], limits));
    }
  }
}

// One data row: the seven values of its required columns.
std::array<double, 7> parse_row(const std::vector<std::string_view>& fields,
                                const std::array<std::size_t, 7>& columns,
                                const std::string& where) {
  std::array<double, 7> values{};
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (columns[k] >= fields.size()) {
      throw ConfigError(where + ": only " + std::to_string(fields.size()) +
                        " columns, the header has more");
    }
    values[k] =
        parse_field(fields[columns[k]], where + ": column " + std::to_string(columns[k] + 1));
  }
  return values;
}

}  // namespace

robot::JointTrajectory parse_joints_csv(std::string_view text, const std::string& source,
                                        const robot::JointLimits& limits) {
  robot::JointTrajectory trajectory;
  std::optional<std::array<std::size_t, 7>> columns;  // from the header, the first non-blank line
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
    const std::string where = source + ":" + std::to_string(line_number);
    if (!columns) {
      columns = required_columns(fields, where);
      continue;
    }
    const std::array<double, 7> values = parse_row(fields, *columns, where);
    if (!trajectory.empty() && values[0] <= trajectory.duration_s()) {
      throw ConfigError(where + ": t_s = " + std::string(fields[(*columns)[0]]) +
                        ": times must increase from row to row");
    }
    require_within_limits(values, limits, *columns, where);
    trajectory.add(values[0], Eigen::Map<const robot::JointVector>(values.data() + 1));
  }
  if (trajectory.size() < 2) {
    throw ConfigError(source + ": needs a header and at least two rows of joints");
  }
  return trajectory;
}

robot::JointTrajectory read_joints_csv(const std::filesystem::path& file,
                                       const robot::JointLimits& limits) {
  return parse_joints_csv(read_text_file(file, "joints file"), file.string(), limits);
}

}  // namespace needlesteer::config
