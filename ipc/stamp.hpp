#pragma once
// The samples' time stamps (builtin_interfaces Time, ROS 2's): wall-clock time, CLOCK_REALTIME,
// seconds and nanoseconds since the epoch. A measurement's stamp is the time it describes, so the
// reader compares it with its own wall clock: both processes of one machine read the same clock.
#include "ipc/topics.hpp"

namespace needlesteer::ipc {

/// The stamp in seconds since the epoch.
double stamp_s(const Time& stamp);
/// Seconds since the epoch as a stamp, rounded to the nanosecond (t_s >= 0).
Time to_stamp(double t_s);
/// CLOCK_REALTIME now, in seconds since the epoch. Real-time safe (the vDSO: no system call).
double wall_clock_s();
/// CLOCK_REALTIME now, as a stamp. Real-time safe.
Time wall_stamp();

}  // namespace needlesteer::ipc
