# needlesteerd: the control loop, the state machine, the DDS threads, systemd integration.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)

# The state machine: pure (its states are ipc/state.hpp's).
needlesteer_library(needlesteer_daemon_state
  SOURCES daemon_state.cpp
  PUBLIC needlesteer_ipc)

needlesteer_library(needlesteer_daemon
  SOURCES session_exchange.cpp session_loader.cpp control_loop.cpp input_checks.cpp
          control_decide.cpp end_check.cpp measured_robot.cpp startup_gate.cpp status_encoding.cpp
          dds_inputs.cpp dds_publisher.cpp ros2_topic_names.cpp ros2_outputs.cpp controller_view.cpp
          service_notify.cpp secure_participant.cpp daemon.cpp
          needlesteerd_main.cpp
  PUBLIC needlesteer_daemon_state needlesteer_runtime needlesteer_ipc needlesteer_app
         spdlog::spdlog
  PRIVATE PkgConfig::SYSTEMD)

needlesteer_program(needlesteerd SOURCES needlesteerd.cpp LIBS needlesteer_daemon)
install(TARGETS needlesteerd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Runtime)
