# The offline run (ARCHITECTURE.md section 5): an insertion simulated in the calling process,
# driven by a controller, against the model or a plant of its own (lock-step), its tracking
# measured every step, and its result files (trace, summary, scene, VTK frames) and JSON output of
# poses. The needlesteer commands and the Python module both call it.
needlesteer_library(needlesteer_offline
  SOURCES json_pose.cpp vtk_writer.cpp insertion_trace.cpp insertion_run.cpp
          scene.cpp plant_coupling.cpp run_spec.cpp sweep.cpp
  PUBLIC needlesteer_runtime needlesteer_plant nlohmann_json::nlohmann_json
  PRIVATE spdlog::spdlog)
