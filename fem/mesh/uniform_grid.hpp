#pragma once
// A uniform grid of axis-aligned boxes for spatial queries: each cell lists the items whose
// bounding box overlaps it (compressed row storage, built once).
#include <array>
#include <vector>

#include <Eigen/Geometry>

namespace needlesteer::fem {

class UniformGrid {
 public:
  UniformGrid() = default;
  /// Builds the grid over item_boxes; cell edge about the mean item box size times cell_factor.
  explicit UniformGrid(const std::vector<Eigen::AlignedBox3d>& item_boxes,
                       double cell_factor = 1.0);
  /// Builds it again in the storage it has: no allocation while the cells and the listed items
  /// stay within twice what the first build needed (a deforming mesh's grid, every step).
  void build(const std::vector<Eigen::AlignedBox3d>& item_boxes, double cell_factor = 1.0);

  using CellIndex = std::array<int, 3>;

  /// The cell containing p, clamped to the grid.
  [[nodiscard]] CellIndex cell_of(const Eigen::Vector3d& p) const;
  [[nodiscard]] bool inside(const Eigen::Vector3d& p) const { return bounds_.contains(p); }
  /// Items listed in one cell (must be within the grid).
  [[nodiscard]] std::pair<const int*, const int*> items(const CellIndex& cell) const;
  [[nodiscard]] Eigen::AlignedBox3d cell_box(const CellIndex& cell) const;
  [[nodiscard]] const std::array<int, 3>& cells_per_axis() const { return cells_; }
  [[nodiscard]] const Eigen::AlignedBox3d& bounds() const { return bounds_; }
  [[nodiscard]] double min_cell_size() const { return cell_size_.minCoeff(); }

 private:
  [[nodiscard]] std::size_t flat(const CellIndex& cell) const;

  Eigen::AlignedBox3d bounds_;
  Eigen::Vector3d cell_size_ = Eigen::Vector3d::Ones();
  std::array<int, 3> cells_{1, 1, 1};
  std::vector<int> offsets_;  // per cell, into items_
  std::vector<int> items_;
  std::vector<int> cursor_;  // build's scratch
};

}  // namespace needlesteer::fem
