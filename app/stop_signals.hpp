#pragma once
// SIGTERM and SIGINT as a request to stop: their handler sets a flag (async-signal-safe) that a
// program's loop reads, in whichever thread the kernel hands them to, instead of the default
// action, which would end the process at once without a clean stop.
#include <csignal>

namespace needlesteer::app {

/// Installs the handler for SIGTERM and SIGINT.
void flag_stop_signals();
/// The flag the handler sets, for a loop that polls it.
const volatile std::sig_atomic_t& stop_flag();
/// A stop signal came since flag_stop_signals.
bool stop_signalled();

}  // namespace needlesteer::app
