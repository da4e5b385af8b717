#pragma once
// systemd's notification protocol (sd_notify): READY once the daemon serves, WATCHDOG while the
// control loop is healthy, STATUS as a line for `systemctl status`, STOPPING at shutdown. Without
// NOTIFY_SOCKET (not run by systemd) every call does nothing.
#include <chrono>
#include <optional>
#include <string>

namespace needlesteer::daemon {

void notify_ready(const std::string& status);
void notify_watchdog();
void notify_status(const std::string& status);
void notify_stopping();

/// The watchdog interval systemd asked for (WatchdogSec=), when it asked.
std::optional<std::chrono::microseconds> watchdog_interval();

}  // namespace needlesteer::daemon
