#include "fem/mesh/uniform_grid.hpp"

#include <algorithm>
#include <cmath>

namespace needlesteer::fem {

namespace {

// Resizes within the capacity, reserving twice the size when it has to grow.
void resize_with_headroom(std::vector<int>& v, std::size_t size, int value) {
  if (v.capacity() < size) {
    v.reserve(2 * size);
  }
  v.assign(size, value);
}

}  // namespace

UniformGrid::UniformGrid(const std::vector<Eigen::AlignedBox3d>& item_boxes, double cell_factor) {
  build(item_boxes, cell_factor);
}

void UniformGrid::build(const std::vector<Eigen::AlignedBox3d>& item_boxes, double cell_factor) {
  bounds_.setEmpty();
  Eigen::Vector3d mean_extent = Eigen::Vector3d::Zero();
  for (const auto& box : item_boxes) {
    bounds_.extend(box);
    mean_extent += box.sizes();
  }
  if (item_boxes.empty()) {
    bounds_ = Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  }
  mean_extent /= static_cast<double>(std::max<std::size_t>(1, item_boxes.size()));
  const double target = std::max(cell_factor * mean_extent.maxCoeff(), 1e-12);
  const Eigen::Vector3d sizes = bounds_.sizes().cwiseMax(1e-12);
  for (int a = 0; a < 3; ++a) {
    cells_[static_cast<std::size_t>(a)] =
        std::clamp(static_cast<int>(std::ceil(sizes[a] / target)), 1, 512);
    cell_size_[a] = sizes[a] / cells_[static_cast<std::size_t>(a)];
  }
  // Two passes: count items per cell, then fill.
  const std::size_t cell_count = static_cast<std::size_t>(cells_[0]) * cells_[1] * cells_[2];
  resize_with_headroom(offsets_, cell_count + 1, 0);
  const auto for_each_cell = [this](const Eigen::AlignedBox3d& box, auto&& visit) {
    const CellIndex lo = cell_of(box.min());
    const CellIndex hi = cell_of(box.max());
    for (int k = lo[2]; k <= hi[2]; ++k) {
      for (int j = lo[1]; j <= hi[1]; ++j) {
        for (int i = lo[0]; i <= hi[0]; ++i) {
          visit(flat({i, j, k}));
        }
      }
    }
  };
  for (const auto& box : item_boxes) {
    for_each_cell(box, [this](std::size_t c) { ++offsets_[c + 1]; });
  }
  for (std::size_t c = 0; c < cell_count; ++c) {
    offsets_[c + 1] += offsets_[c];
  }
  resize_with_headroom(items_, static_cast<std::size_t>(offsets_.back()), 0);
  resize_with_headroom(cursor_, cell_count, 0);
  std::copy(offsets_.begin(), offsets_.end() - 1, cursor_.begin());
  for (std::size_t item = 0; item < item_boxes.size(); ++item) {
    for_each_cell(item_boxes[item], [&](std::size_t c) {
      items_[static_cast<std::size_t>(cursor_[c]++)] = static_cast<int>(item);
    });
  }
}

UniformGrid::CellIndex UniformGrid::cell_of(const Eigen::Vector3d& p) const {
  CellIndex cell{};
  for (int a = 0; a < 3; ++a) {
    const double t = (p[a] - bounds_.min()[a]) / cell_size_[a];
    const int last = cells_[static_cast<std::size_t>(a)] - 1;
    cell[static_cast<std::size_t>(a)] = std::clamp(static_cast<int>(std::floor(t)), 0, last);
  }
  return cell;
}

std::size_t UniformGrid::flat(const CellIndex& cell) const {
  return static_cast<std::size_t>(cell[0]) +
         static_cast<std::size_t>(cells_[0]) *
             (static_cast<std::size_t>(cell[1]) +
              static_cast<std::size_t>(cells_[1]) * static_cast<std::size_t>(cell[2]));
}

std::pair<const int*, const int*> UniformGrid::items(const CellIndex& cell) const {
  const std::size_t c = flat(cell);
  const int* base = items_.data();
  return {base + offsets_[c], base + offsets_[c + 1]};
}

Eigen::AlignedBox3d UniformGrid::cell_box(const CellIndex& cell) const {
  const Eigen::Vector3d lo =
      bounds_.min() + Eigen::Vector3d(cell[0], cell[1], cell[2]).cwiseProduct(cell_size_);
  return {lo, lo + cell_size_};
}

}  // namespace needlesteer::fem
