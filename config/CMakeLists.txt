# The built-in default scenario is config/scenarios/simple.toml, compiled in.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/simple.toml)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/simple.toml NEEDLESTEER_DEFAULT_SCENARIO)
configure_file(default_scenario.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_scenario.cpp @ONLY)
# Generated, one long string: in a unity batch the lint would read it as one of ours.
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/default_scenario.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

needlesteer_library(needlesteer_config
  SOURCES range.cpp suggest.cpp toml_reader.cpp layers.cpp scenario_geometry.cpp
          scenario_reader.cpp start_pose.cpp scenario_loader.cpp knots.cpp path_spline.cpp
          fem_adapter.cpp straight_push.cpp ros_name.cpp closed_loop_reader.cpp path_report.cpp
          daemon_reader.cpp joints_csv.cpp ros2_reader.cpp robot_urdf.cpp
          ${CMAKE_CURRENT_BINARY_DIR}/default_scenario.cpp
  PUBLIC needlesteer_robot needlesteer_inverse needlesteer_sim tomlplusplus::tomlplusplus Eigen3::Eigen)
