# The programs' shared command-line shell: the scenario options (SCENARIO, --set), --log-level and
# the exit statuses, SIGTERM and SIGINT as a stop flag, used by needlesteer, needlectl and
# needlesteerd alike.
needlesteer_library(needlesteer_app
  SOURCES scenario_options.cpp logging.cpp run_cli.cpp machine_description.cpp stop_signals.cpp
  PUBLIC needlesteer_config CLI11::CLI11 spdlog::spdlog
  PRIVATE needlesteer_mesh)
