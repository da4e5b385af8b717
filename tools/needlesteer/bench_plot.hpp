#pragma once
// DIR/bench.png from DIR/bench.json: tools/plot/plot_bench.py, compiled into the program (so that
// an installed needlesteer draws it too), run by python3.
#include <filesystem>

namespace needlesteer::tools {

/// False when python3 or matplotlib is missing (or the script failed): the table stays.
bool draw_bench_plot(const std::filesystem::path& dir);

}  // namespace needlesteer::tools
