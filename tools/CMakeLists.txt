# Defined here, not in their folders, so that the programs are build/tools/needlesteer and
# build/tools/needlectl.
# `needlesteer bench` draws its plot with tools/plot/plot_bench.py, compiled in.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/plot/plot_bench.py)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/plot/plot_bench.py NEEDLESTEER_BENCH_PLOT)
configure_file(needlesteer/bench_plot.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/bench_plot.cpp @ONLY)
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/bench_plot.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
needlesteer_program(needlesteer FOLDER needlesteer
  SOURCES needlesteer/main.cpp needlesteer/kinematics_command.cpp needlesteer/urdf_command.cpp
          needlesteer/start_pose_command.cpp needlesteer/equilibrium_command.cpp
          needlesteer/run_command.cpp needlesteer/sweep_command.cpp needlesteer/plant_command.cpp
          needlesteer/plant_node.cpp needlesteer/bench_command.cpp needlesteer/offline_options.cpp
          ${CMAKE_CURRENT_BINARY_DIR}/bench_plot.cpp
  LIBS needlesteer_offline needlesteer_app needlesteer_ipc)

# needlectl: the DDS client of needlesteerd.
needlesteer_program(needlectl FOLDER needlectl
  SOURCES needlectl/main.cpp needlectl/client.cpp needlectl/insert.cpp needlectl/trajectory.cpp
          needlectl/security_options.cpp
  LIBS needlesteer_ipc needlesteer_config CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json
       tomlplusplus::tomlplusplus)
install(TARGETS needlectl needlesteer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Runtime)
