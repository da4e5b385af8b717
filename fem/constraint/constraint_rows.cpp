#include "fem/constraint/constraint_rows.hpp"

#include <algorithm>

namespace needlesteer::fem {

ConstraintRows::ConstraintRows() {
  constexpr auto rows = static_cast<std::size_t>(kMaxConstraintRows);
  blocks_.reserve(rows);
  records_.reserve(rows);
  delta0_.reserve(rows);
  gel_points_.reserve(rows);
  // A needle row touches 2 nodes (3 dofs each) or one node's 6; a gel row a tetrahedron's 12.
  for (CompressedRows* H : {&H_n_, &H_v_}) {
    H->outer.reserve(rows + 1);
    H->inner.reserve(12 * rows);
    H->values.reserve(12 * rows);
  }
  needle_entries_.reserve(12 * rows);
  gel_entries_.reserve(12 * rows);
}

void ConstraintRows::clear() {
  blocks_.clear();
  records_.clear();
  delta0_.clear();
  gel_points_.clear();
  needle_entries_.clear();
  gel_entries_.clear();
}

void ConstraintRows::begin(int id, ConstraintKind kind) {
  ConstraintRecord record;
  record.id = id;
  record.kind = kind;
  record.first_row = rows();
  record.directions.resize(6, 0);
  records_.push_back(record);
}

void ConstraintRows::begin_block(const ConstraintBlock& law) {
  ConstraintBlock block = law;
  block.first_row = rows();
  block.rows = 0;
  blocks_.push_back(block);
}

namespace {

void append_row_direction(ConstraintRecord& record, const Eigen::Matrix<double, 6, 1>& direction) {
  const Eigen::Index columns = record.directions.cols();
  record.directions.conservativeResize(6, columns + 1);
  record.directions.col(columns) = direction;
}

}  // namespace

void ConstraintRows::add_point_row(const Eigen::Vector3d& direction, const PointWeights& needle,
                                   const PointWeights& gel, double delta0) {
  const int row = rows();
  for (int k = 0; k < needle.count; ++k) {
    for (int c = 0; c < 3; ++c) {
      needle_entries_.emplace_back(row, 6 * needle.nodes[k] + c, needle.weights[k] * direction[c]);
    }
  }
  for (int k = 0; k < gel.count; ++k) {
    for (int c = 0; c < 3; ++c) {
      gel_entries_.emplace_back(row, 3 * gel.nodes[k] + c, -gel.weights[k] * direction[c]);
    }
  }
  delta0_.push_back(delta0);
  gel_points_.push_back({gel, direction});
  ++blocks_.back().rows;
  Eigen::Matrix<double, 6, 1> direction6 = Eigen::Matrix<double, 6, 1>::Zero();
  direction6.head<3>() = direction;
  append_row_direction(records_.back(), direction6);
}

void ConstraintRows::add_node_row(int needle_node, const Eigen::Matrix<double, 6, 1>& selector,
                                  double delta0) {
  const int row = rows();
  for (int c = 0; c < 6; ++c) {
    if (selector[c] != 0.0) {
      needle_entries_.emplace_back(row, 6 * needle_node + c, selector[c]);
    }
  }
  delta0_.push_back(delta0);
  gel_points_.push_back({});
  ++blocks_.back().rows;
  append_row_direction(records_.back(), selector);
}

// The entries come row by row (each row is added whole): sorted by column within each row and
// duplicates summed, they are the compressed rows.
void ConstraintRows::CompressedRows::build(std::vector<Eigen::Triplet<double>>& entries, int rows,
                                           Eigen::Index columns) {
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {  // in place
    return a.row() != b.row() ? a.row() < b.row() : a.col() < b.col();
  });
  cols = columns;
  outer.assign(1, 0);
  inner.clear();
  values.clear();
  std::size_t e = 0;
  for (int r = 0; r < rows; ++r) {
    for (; e < entries.size() && entries[e].row() == r; ++e) {
      if (static_cast<int>(inner.size()) > outer.back() && inner.back() == entries[e].col()) {
        values.back() += entries[e].value();
      } else {
        inner.push_back(entries[e].col());
        values.push_back(entries[e].value());
      }
    }
    outer.push_back(static_cast<int>(inner.size()));
  }
}

void ConstraintRows::finish(int needle_nodes, Eigen::Index gel_nodes) {
  H_n_.build(needle_entries_, rows(), 6 * static_cast<Eigen::Index>(needle_nodes));
  H_v_.build(gel_entries_, rows(), 3 * gel_nodes);
}

void ConstraintRows::warm_start(
    const std::vector<std::pair<int, Eigen::Matrix<double, 6, 1>>>& previous,
    ConstraintVector& lambda) const {
  lambda.setZero(rows());
  for (const ConstraintRecord& record : records_) {
    const auto found = std::find_if(previous.begin(), previous.end(),
                                    [&](const auto& entry) { return entry.first == record.id; });
    if (found != previous.end()) {
      lambda.segment(record.first_row, record.directions.cols()) =
          record.directions.transpose() * found->second;
    }
  }
}

void ConstraintRows::world_forces(
    const ConstraintVector& lambda,
    std::vector<std::pair<int, Eigen::Matrix<double, 6, 1>>>& forces) const {
  forces.clear();
  for (const ConstraintRecord& record : records_) {
    forces.emplace_back(
        record.id, record.directions * lambda.segment(record.first_row, record.directions.cols()));
  }
}

}  // namespace needlesteer::fem
