#include "ipc/stamp.hpp"

#include <ctime>

#include <cmath>

namespace needlesteer::ipc {

namespace {
constexpr double kNanosecond_s = 1e-9;
constexpr std::int64_t kSecond_ns = 1'000'000'000;
}  // namespace

double stamp_s(const Time& stamp) {
  return static_cast<double>(stamp.sec_) + static_cast<double>(stamp.nanosec_) * kNanosecond_s;
}

Time to_stamp(double t_s) {
  const auto t_ns = static_cast<std::int64_t>(std::llround(t_s * 1e9));
  return {static_cast<std::int32_t>(t_ns / kSecond_ns),
          static_cast<std::uint32_t>(t_ns % kSecond_ns)};
}

double wall_clock_s() { return stamp_s(wall_stamp()); }

Time wall_stamp() {
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);
  return {static_cast<std::int32_t>(now.tv_sec), static_cast<std::uint32_t>(now.tv_nsec)};
}

}  // namespace needlesteer::ipc
