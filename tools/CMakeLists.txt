# Code shared by the command-line programs: scenario options, logging, JSON output of poses.
needlesteer_library(needlesteer_cli
  SOURCES cli/scenario_options.cpp cli/logging.cpp cli/json_pose.cpp cli/run_cli.cpp
          cli/vtk_writer.cpp cli/joints_csv.cpp cli/insertion_trace.cpp
          cli/insertion_run.cpp
  PUBLIC needlesteer_config needlesteer_sim needlesteer_inverse needlesteer_compliance
         CLI11::CLI11 spdlog::spdlog
         nlohmann_json::nlohmann_json)

add_executable(needlesteer
  needlesteer/main.cpp
  needlesteer/kinematics_command.cpp
  needlesteer/start_pose_command.cpp
  needlesteer/equilibrium_command.cpp
  needlesteer/run_command.cpp
  needlesteer/sweep_command.cpp)
target_link_libraries(needlesteer PRIVATE needlesteer_cli)
needlesteer_target_defaults(needlesteer)

# needlectl: the DDS client of needlesteerd.
add_executable(needlectl needlectl/main.cpp needlectl/client.cpp needlectl/insert.cpp
                         needlectl/trajectory.cpp)
target_link_libraries(needlectl PRIVATE needlesteer_ipc needlesteer_daemon_state CLI11::CLI11
                                        spdlog::spdlog nlohmann_json::nlohmann_json
                                        tomlplusplus::tomlplusplus)
target_include_directories(needlectl PRIVATE ${PROJECT_SOURCE_DIR})
needlesteer_target_defaults(needlectl)
install(TARGETS needlectl RUNTIME DESTINATION bin)
