#pragma once
// `needlectl insert --speed MM_PER_S`: start the daemon's insertion and ramp the setpoint c from 0
// to 1 at that speed along the path, showing the live tip error, until the daemon reports DONE
// (or FAULT); then what it measured.
#include <string>

#include "tools/needlectl/client.hpp"

namespace needlesteer::needlectl {

struct InsertSummary {
  bool done = false;   ///< the daemon reached DONE
  std::string reason;  ///< why not
  int samples = 0;     ///< tip errors received with the tip in the gel
  double error_mean_m = 0.0;
  double error_max_m = 0.0;
  double final_error_m = 0.0;
  double duration_s = 0.0;
  ipc::Status status{};  ///< the daemon's last
};

InsertSummary insert(Client& client, const ipc::Status& initial, double speed_mm_s,
                     bool progress_bar);

std::string describe(const InsertSummary& summary);

}  // namespace needlesteer::needlectl
