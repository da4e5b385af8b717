# Benchmarks: built with the project, run by hand (not part of ctest). See docs/benchmarks.md.
add_executable(kinematics_bench kinematics_bench.cpp)
target_link_libraries(kinematics_bench PRIVATE needlesteer_robot)
needlesteer_target_defaults(kinematics_bench)

add_executable(mechanics_bench mechanics_bench.cpp)
target_link_libraries(mechanics_bench PRIVATE needlesteer_gel needlesteer_needle)
needlesteer_target_defaults(mechanics_bench)

add_executable(insertion_bench insertion_bench.cpp)
target_link_libraries(insertion_bench PRIVATE needlesteer_sim)
needlesteer_target_defaults(insertion_bench)

add_executable(daemon_latency_bench daemon_latency_bench.cpp)
target_link_libraries(daemon_latency_bench PRIVATE needlesteer_ipc CLI11::CLI11 spdlog::spdlog)
needlesteer_target_defaults(daemon_latency_bench)
