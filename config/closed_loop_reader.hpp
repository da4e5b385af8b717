#pragma once
// The closed loop's sections of a scenario (ARCHITECTURE.md section 5b): [feedback], what the
// controller does with measurements, and [plant], the robot driver and sensors the scenario has
// when it is simulated as the plant. Part of read_scenario (scenario_reader.hpp).
#include "config/scenario.hpp"
#include "config/toml_reader.hpp"

namespace needlesteer::config {

FeedbackConfig read_feedback(TableReader table, const GelConfig& gel);
PlantConfig read_plant(TableReader table, const GelConfig& gel);
/// gel.markers_m (read with the rest of [gel]).
std::vector<Eigen::Vector3d> read_markers(TableReader& gel_table, const GelConfig& gel);

}  // namespace needlesteer::config
