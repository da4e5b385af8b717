#pragma once
// The machine a measurement ran on, as benchmarks and `needlesteer bench` record it.
#include <string>

namespace needlesteer::app {

/// "CPU model, N hardware threads" from /proc/cpuinfo.
std::string machine_description();

}  // namespace needlesteer::app
