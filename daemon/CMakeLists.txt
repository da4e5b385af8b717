# needlesteerd: the control loop, the compliance worker, the state machine, systemd integration.
# The only place that owns threads (ARCHITECTURE.md section 6).
needlesteer_library(needlesteer_daemon
  SOURCES cycle_clock.cpp daemon_state.cpp)
