#include "config/range.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace needlesteer::config {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

Range Range::any() { return {-kInf, kInf, false, false}; }
Range Range::greater_than(double lower) { return {lower, kInf, false, false}; }
Range Range::at_least(double lower) { return {lower, kInf, true, false}; }
Range Range::closed(double lower, double upper) { return {lower, upper, true, true}; }
Range Range::left_closed(double lower, double upper) { return {lower, upper, true, false}; }
Range Range::left_open(double lower, double upper) { return {lower, upper, false, true}; }

bool Range::contains(double value) const {
  if (!std::isfinite(value)) {
    return false;
  }
  const bool above = lower_closed ? value >= lower : value > lower;
  const bool below = upper_closed ? value <= upper : value < upper;
  return above && below;
}

std::string Range::describe() const {
  const bool bounded_below = std::isfinite(lower);
  const bool bounded_above = std::isfinite(upper);
  const std::string low = format_number(lower);
  const std::string high = format_number(upper);
  if (bounded_below && bounded_above) {
    return low + (lower_closed ? " <= " : " < ") + "value" + (upper_closed ? " <= " : " < ") + high;
  }
  if (bounded_below) {
    return std::string(lower_closed ? ">= " : "> ") + low;
  }
  if (bounded_above) {
    return std::string(upper_closed ? "<= " : "< ") + high;
  }
  return "any finite number";
}

std::string format_number(double value) {
  // The fewest significant digits (as %g) that read back as the same double: 0.004, 200000, 2e-05.
  char buffer[64];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
    if (std::strtod(buffer, nullptr) == value) {
      break;
    }
  }
  return buffer;
}

std::string format_rounded(double value, int significant_digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant_digits, value);
  return buffer;
}

std::string format_vector(const Eigen::Vector3d& v, int significant_digits) {
  return "[" + format_rounded(v.x(), significant_digits) + ", " +
         format_rounded(v.y(), significant_digits) + ", " +
         format_rounded(v.z(), significant_digits) + "]";
}

}  // namespace needlesteer::config
