#pragma once
// A run's trace by columns, one value per step, in SI units (the rows of DIR/trace.csv, whose
// columns are in mm): what the Python module hands over as numpy arrays.
#include <string>
#include <vector>

#include "offline/insertion_trace.hpp"

namespace needlesteer::python {

struct TraceColumns {
  int rows = 0;
  std::vector<double> t_s;
  std::vector<double> q_rad;       ///< rows x 6
  std::vector<double> tip_w_m;     ///< rows x 3
  std::vector<double> target_w_m;  ///< rows x 3
  std::vector<double> progress;
  std::vector<double> target_error_m;
  std::vector<double> path_error_m;
  std::vector<double> tip_depth_m;
  std::vector<double> inserted_length_m;
  std::vector<double> contact_force_N;
  std::vector<double> gel_max_displacement_m;
  std::vector<double> needle_max_deflection_m;
  std::vector<double> step_time_s;
  std::vector<int> anchors;
  std::vector<std::string> phase;  ///< approach, contact, punctured
  std::vector<bool> counted;       ///< its errors count in the summary
  std::vector<bool> held;
  std::vector<double> plant_tip_w_m;         ///< rows x 3; empty without a plant
  std::vector<double> plant_target_error_m;  ///< empty without a plant

  void add(const offline::StepRecord& record);
};

}  // namespace needlesteer::python
