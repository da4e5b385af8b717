#include "offline/vtk_writer.hpp"

#include <fstream>
#include <stdexcept>

namespace needlesteer::offline {

namespace {

constexpr int kVtkTetra = 10;
constexpr int kVtkLine = 3;

// Opens <DataArray type="..." Name="..." [NumberOfComponents="3"] format="ascii">.
void open_array(std::ofstream& out, const char* type, const char* name, bool vector) {
  out << R"(<DataArray type=")" << type << R"(" Name=")" << name << '"'
      << (vector ? R"( NumberOfComponents="3")" : "") << R"( format="ascii">)" << '\n';
}

void write_points(std::ofstream& out, const Eigen::Matrix3Xd& x, const char* name) {
  open_array(out, "Float64", name, true);
  out.precision(17);
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    out << x(0, i) << ' ' << x(1, i) << ' ' << x(2, i) << '\n';
  }
  out << "</DataArray>\n";
}

// cells: node lists, all of one VTK cell type.
void write_vtu(const std::filesystem::path& file, const Eigen::Matrix3Xd& x,
               const Eigen::Matrix3Xd& displacement, const std::vector<std::vector<int>>& cells,
               int vtk_type) {
  std::ofstream out(file);
  if (!out) {
    throw std::runtime_error(file.string() + ": cannot write");
  }
  out << R"(<?xml version="1.0"?>)" << '\n'
      << R"(<VTKFile type="UnstructuredGrid" version="0.1">)" << '\n'
      << "<UnstructuredGrid>\n"
      << R"(<Piece NumberOfPoints=")" << x.cols() << R"(" NumberOfCells=")" << cells.size()
      << R"(">)" << '\n'
      << "<Points>\n";
  write_points(out, x, "Points");
  out << "</Points>\n"
      << R"(<PointData Vectors="displacement">)" << '\n';
  write_points(out, displacement, "displacement");
  out << "</PointData>\n<Cells>\n";
  open_array(out, "Int32", "connectivity", false);
  for (const auto& cell : cells) {
    for (const int n : cell) {
      out << n << ' ';
    }
    out << '\n';
  }
  out << "</DataArray>\n";
  open_array(out, "Int32", "offsets", false);
  std::size_t offset = 0;
  for (const auto& cell : cells) {
    offset += cell.size();
    out << offset << '\n';
  }
  out << "</DataArray>\n";
  open_array(out, "UInt8", "types", false);
  for (std::size_t c = 0; c < cells.size(); ++c) {
    out << vtk_type << '\n';
  }
  out << "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

}  // namespace

void write_gel_vtu(const std::filesystem::path& file, const fem::TetMesh& mesh,
                   const Eigen::Matrix3Xd& x_W, const Eigen::Matrix3Xd& displacement) {
  std::vector<std::vector<int>> cells;
  cells.reserve(mesh.tets.size());
  for (const fem::Tet& t : mesh.tets) {
    cells.push_back({t[0], t[1], t[2], t[3]});
  }
  write_vtu(file, x_W, displacement, cells, kVtkTetra);
}

void write_needle_vtu(const std::filesystem::path& file, const fem::NeedleState& state,
                      const fem::NeedleState& rest) {
  const auto n = static_cast<Eigen::Index>(state.nodes.size());
  Eigen::Matrix3Xd x(3, n);
  Eigen::Matrix3Xd u(3, n);
  std::vector<std::vector<int>> cells;
  for (Eigen::Index i = 0; i < n; ++i) {
    x.col(i) = state.nodes[static_cast<std::size_t>(i)].x;
    u.col(i) = x.col(i) - rest.nodes[static_cast<std::size_t>(i)].x;
    if (i + 1 < n) {
      cells.push_back({static_cast<int>(i), static_cast<int>(i + 1)});
    }
  }
  write_vtu(file, x, u, cells, kVtkLine);
}

}  // namespace needlesteer::offline
