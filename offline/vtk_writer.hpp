#pragma once
// VTK XML unstructured-grid files (.vtu, ASCII) for ParaView.
#include <filesystem>

#include "fem/mesh/tet_mesh.hpp"
#include "fem/needle/needle_model.hpp"

namespace needlesteer::offline {

/// The gel's tetrahedra at positions x_W (world), with the point field "displacement" (m).
void write_gel_vtu(const std::filesystem::path& file, const fem::TetMesh& mesh,
                   const Eigen::Matrix3Xd& x_W, const Eigen::Matrix3Xd& displacement);

/// The needle as a polyline of its nodes, with the point field "displacement" (m).
void write_needle_vtu(const std::filesystem::path& file, const fem::NeedleState& state,
                      const fem::NeedleState& rest);

}  // namespace needlesteer::offline
