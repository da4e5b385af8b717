#pragma once
// Finite-element models built from a validated scenario.
#include <string_view>

#include "config/scenario.hpp"
#include "fem/gel/gel_model.hpp"
#include "fem/needle/needle_model.hpp"

namespace needlesteer::fem {

/// The gel mesh: the structured box of gel.size_m aiming at gel.target_nodes, or, when the
/// scenario names a mesh file, the parsed text of that file (the caller reads it).
TetMesh make_gel_mesh(const config::GelConfig& gel, std::string_view mesh_file_text);

/// The gel model with the scenario's material and fixed regions (in G).
GelModel make_gel_model(const config::GelConfig& gel, TetMesh mesh);

/// The needle at rest with its base at X_WB.
NeedleModel make_needle_model(const config::NeedleConfig& needle, const Eigen::Isometry3d& X_WB);

}  // namespace needlesteer::fem
