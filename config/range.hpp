#pragma once
#include <string>

#include <Eigen/Core>

namespace needlesteer::config {

/// An interval of allowed numbers, with open or closed ends, that can describe itself in messages.
struct Range {
  double lower;
  double upper;
  bool lower_closed;
  bool upper_closed;

  static Range any();
  static Range greater_than(double lower);
  static Range at_least(double lower);
  static Range closed(double lower, double upper);       ///< [lower, upper]
  static Range left_closed(double lower, double upper);  ///< [lower, upper)
  static Range left_open(double lower, double upper);    ///< (lower, upper]

  [[nodiscard]] bool contains(double value) const;
  /// "> 0", "0 <= value < 0.5", "any number", ...
  [[nodiscard]] std::string describe() const;
};

/// Shortest decimal text that reads back as the same double (for messages).
std::string format_number(double value);
/// A computed value for messages, to a few significant digits.
std::string format_rounded(double value, int significant_digits = 4);
/// "[x, y, z]" with format_rounded.
std::string format_vector(const Eigen::Vector3d& v, int significant_digits = 4);

}  // namespace needlesteer::config
