# needlesteerd: the control loop, the state machine, the DDS threads, systemd integration. The
# only place that owns threads (ARCHITECTURE.md section 6).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)

# The state machine and the cycle schedule: pure, and shared with needlectl (state names).
needlesteer_library(needlesteer_daemon_state
  SOURCES cycle_clock.cpp daemon_state.cpp)

# The compliance worker of the async mode (and the sync and lock-step ways of the same interface),
# shared with the offline `needlesteer run`.
needlesteer_library(needlesteer_compliance
  SOURCES compliance_source.cpp
  PUBLIC needlesteer_sim needlesteer_config
  PRIVATE Threads::Threads)

needlesteer_library(needlesteer_daemon
  SOURCES insertion_session.cpp session_exchange.cpp session_loader.cpp control_loop.cpp
          dds_bridge.cpp realtime.cpp service_notify.cpp daemon.cpp
  PUBLIC needlesteer_daemon_state needlesteer_compliance needlesteer_inverse needlesteer_config needlesteer_ipc
         spdlog::spdlog
  PRIVATE PkgConfig::SYSTEMD)

add_executable(needlesteerd needlesteerd.cpp)
target_link_libraries(needlesteerd PRIVATE needlesteer_daemon needlesteer_cli)
needlesteer_target_defaults(needlesteerd)
install(TARGETS needlesteerd RUNTIME DESTINATION bin)
