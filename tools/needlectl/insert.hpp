#pragma once
// `needlectl insert --speed MM_PER_S`: start the daemon's insertion and ramp the setpoint c from 0
// to 1 at that speed along the path, showing the live tip error, until the daemon reports DONE
// (or FAULT); then what it measured.
#include <filesystem>
#include <string>
#include <vector>

#include "tools/needlectl/client.hpp"

namespace needlesteer::needlectl {

struct InsertSummary {
  bool done = false;           ///< the daemon reached DONE
  bool shared_memory = false;  ///< the samples came through shared memory
  std::string reason;          ///< why not
  int samples = 0;             ///< the cycles the daemon counted (Status::tracked_cycles)
  double error_mean_m = 0.0;
  double error_max_m = 0.0;
  double final_error_m = 0.0;
  double duration_s = 0.0;
  ipc::Status status{};             ///< the daemon's last
  std::vector<ipc::TipError> tips;  ///< every tip error received, in order
};

InsertSummary insert(Client& client, const ipc::Status& initial, double speed_mm_s,
                     bool progress_bar);

std::string describe(const InsertSummary& summary);

/// DIR/tip_error.csv (every cycle's tip error) and DIR/summary.json (the summary's figures).
void write_insert_results(const InsertSummary& summary, double speed_mm_s,
                          const std::filesystem::path& dir);

}  // namespace needlesteer::needlectl
