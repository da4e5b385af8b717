#include "fem/constraint/constraint_rows.hpp"

#include <algorithm>

namespace needlesteer::fem {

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

void ConstraintRows::finish(int needle_nodes, Eigen::Index gel_nodes) {
  H_n_.resize(rows(), 6 * needle_nodes);
  H_n_.setFromTriplets(needle_entries_.begin(), needle_entries_.end());
  H_v_.resize(rows(), 3 * gel_nodes);
  H_v_.setFromTriplets(gel_entries_.begin(), gel_entries_.end());
}

void ConstraintRows::warm_start(
    const std::vector<std::pair<int, Eigen::Matrix<double, 6, 1>>>& previous,
    Eigen::VectorXd& lambda) const {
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
    const Eigen::VectorXd& lambda,
    std::vector<std::pair<int, Eigen::Matrix<double, 6, 1>>>& forces) const {
  forces.clear();
  for (const ConstraintRecord& record : records_) {
    forces.emplace_back(
        record.id, record.directions * lambda.segment(record.first_row, record.directions.cols()));
  }
}

}  // namespace needlesteer::fem
