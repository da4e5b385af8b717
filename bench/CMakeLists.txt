# Benchmarks: built with the project, run by hand (not part of ctest). See docs/benchmarks.md.
needlesteer_program(kinematics_bench SOURCES kinematics_bench.cpp LIBS needlesteer_robot needlesteer_runtime needlesteer_app)

needlesteer_program(mechanics_bench SOURCES mechanics_bench.cpp LIBS needlesteer_gel needlesteer_needle needlesteer_runtime needlesteer_app)

needlesteer_program(insertion_bench SOURCES insertion_bench.cpp LIBS needlesteer_sim needlesteer_config needlesteer_runtime needlesteer_app)

needlesteer_program(daemon_latency_bench SOURCES daemon_latency_bench.cpp LIBS needlesteer_ipc needlesteer_runtime CLI11::CLI11 spdlog::spdlog)

# The soak of docs/SAFETY.md: needlesteerd through repeated insertions, hostile samples, resets.
needlesteer_program(soak_bench SOURCES soak_bench.cpp
  LIBS needlesteer_ipc CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json)
target_compile_definitions(soak_bench PRIVATE NEEDLESTEERD="$<TARGET_FILE:needlesteerd>"
                                              NEEDLECTL="$<TARGET_FILE:needlectl>")
add_dependencies(soak_bench needlesteerd needlectl)

# The worker's refresh: refactorising against the conjugate gradient on an older factor.
needlesteer_program(refresh_bench SOURCES refresh_bench.cpp LIBS needlesteer_sim needlesteer_config needlesteer_runtime needlesteer_app)

# The live view's cost on the control thread against the cycle's.
needlesteer_program(view_bench SOURCES view_bench.cpp LIBS needlesteer_daemon needlesteer_app)
