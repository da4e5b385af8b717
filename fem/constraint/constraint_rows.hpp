#pragma once
// The constraint rows of one step (paper section III, collision detection): for every
// constraint its violation delta (m, rad) at the current positions and its rows of
// H = d delta / d p over the needle's dofs (6 per node: displacement, spin) and the gel's dofs
// (3 per node), grouped into the blocks the NLCP solver works on. Each constraint keeps a
// persistent id and the world direction of each of its rows, so last step's multipliers can
// warm-start this step's even when a row's direction has turned.
#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "fem/constraint/compliance.hpp"
#include "fem/constraint/nlcp_solver.hpp"

namespace needlesteer::fem {

/// chi, phi, psi, and the rows that register the model to a measurement (a tracked tip or marker).
enum class ConstraintKind { base, tip_contact, anchor, registration };

/// One constraint: its block of rows and, per row, the world direction along which its
/// multiplier acts (6-vectors: force, moment; a point row has no moment part).
struct ConstraintRecord {
  int id = 0;
  ConstraintKind kind = ConstraintKind::base;
  int first_row = 0;  ///< its rows are first_row .. first_row + directions.cols() - 1
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6> directions;
};

/// Linear interpolation weights of a point between two nodes (a shaft point of the needle, or
/// up to 4 gel nodes of a tetrahedron or triangle).
struct PointWeights {
  std::array<int, 4> nodes{};
  std::array<double, 4> weights{};
  int count = 0;
};

/// A row's gel side: the material point it acts on and the world direction of the row there
/// (count 0: the row does not touch the gel). The async compliance mode builds the row's
/// compliance from the point's columns (fem/sim/gel_linearization.hpp).
struct RowGelPoint {
  PointWeights point;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
};

class ConstraintRows {
 public:
  /// Room for kMaxConstraintRows rows, so that no step allocates.
  ConstraintRows();

  void clear();

  /// Starts a constraint; then each of its blocks with begin_block, and the block's rows with
  /// the functions below.
  void begin(int id, ConstraintKind kind);
  /// Starts a block with the given law (kind, friction, bounds) within the current constraint.
  void begin_block(const ConstraintBlock& law);
  /// A row delta = direction . (x_needle(a) - x_gel(b)) + delta0, where x_needle(a) and x_gel(b)
  /// interpolate node positions (either side may be empty).
  void add_point_row(const Eigen::Vector3d& direction, const PointWeights& needle,
                     const PointWeights& gel, double delta0);
  /// A row on one needle node's 6 dofs: delta = selector . (dx, spin) + delta0.
  void add_node_row(int needle_node, const Eigen::Matrix<double, 6, 1>& selector, double delta0);

  /// Builds H_n (rows x 6 needle nodes) and H_v (rows x 3 gel nodes).
  void finish(int needle_nodes, Eigen::Index gel_nodes);
  /// Whether one more constraint of `rows` rows fits in kMaxConstraintRows.
  [[nodiscard]] bool has_room(int rows) const { return this->rows() + rows <= kMaxConstraintRows; }

  [[nodiscard]] int rows() const { return static_cast<int>(delta0_.size()); }
  [[nodiscard]] const std::vector<ConstraintBlock>& blocks() const { return blocks_; }
  [[nodiscard]] const std::vector<ConstraintRecord>& records() const { return records_; }
  [[nodiscard]] Eigen::Map<const Eigen::VectorXd> delta0() const {
    return {delta0_.data(), static_cast<Eigen::Index>(delta0_.size())};
  }
  [[nodiscard]] ConstraintJacobianView H_needle() const { return H_n_.view(rows()); }
  [[nodiscard]] ConstraintJacobianView H_gel() const { return H_v_.view(rows()); }
  /// Per row, its gel point (H_gel's row r is -direction . the point's interpolation).
  [[nodiscard]] const std::vector<RowGelPoint>& gel_points() const { return gel_points_; }

  /// The multipliers of this step's rows from world forces of last step's constraints with the
  /// same id (previous: id -> 6-vector); rows of new constraints start at 0.
  void warm_start(const std::vector<std::pair<int, Eigen::Matrix<double, 6, 1>>>& previous,
                  ConstraintVector& lambda) const;
  /// The world force (and moment) of every constraint, for the next step's warm start.
  void world_forces(const ConstraintVector& lambda,
                    std::vector<std::pair<int, Eigen::Matrix<double, 6, 1>>>& forces) const;

 private:
  // One body's rows in compressed row storage, built in place (capacity reserved once).
  struct CompressedRows {
    std::vector<int> outer{0};
    std::vector<int> inner;
    std::vector<double> values;
    Eigen::Index cols = 0;
    void build(std::vector<Eigen::Triplet<double>>& entries, int rows, Eigen::Index columns);
    [[nodiscard]] ConstraintJacobianView view(int rows) const {
      return {rows,         cols,         static_cast<Eigen::Index>(inner.size()),
              outer.data(), inner.data(), values.data()};
    }
  };

  std::vector<ConstraintBlock> blocks_;
  std::vector<ConstraintRecord> records_;
  std::vector<double> delta0_;
  std::vector<RowGelPoint> gel_points_;
  std::vector<Eigen::Triplet<double>> needle_entries_;
  std::vector<Eigen::Triplet<double>> gel_entries_;
  CompressedRows H_n_;
  CompressedRows H_v_;
};

}  // namespace needlesteer::fem
