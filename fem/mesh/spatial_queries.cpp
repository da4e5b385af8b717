#include "fem/mesh/spatial_queries.hpp"

#include <algorithm>
#include <limits>

#include <Eigen/LU>

namespace needlesteer::fem {

double distance_to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length_squared = ab.squaredNorm();
  const double t =
      length_squared > 0.0 ? std::clamp((p - a).dot(ab) / length_squared, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

namespace {

Eigen::AlignedBox3d tet_box(const TetMesh& mesh, const Eigen::Matrix3Xd& x, std::size_t e) {
  Eigen::AlignedBox3d box;
  for (const NodeIndex n : mesh.tets[e]) {
    box.extend(Eigen::Vector3d(x.col(n)));
  }
  return box;
}

Eigen::AlignedBox3d triangle_box(const Triangle& t, const Eigen::Matrix3Xd& x) {
  Eigen::AlignedBox3d box;
  for (const NodeIndex n : t) {
    box.extend(Eigen::Vector3d(x.col(n)));
  }
  return box;
}

}  // namespace

Eigen::Vector4d tet_barycentric(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                const Eigen::Vector3d& c, const Eigen::Vector3d& d,
                                const Eigen::Vector3d& p) {
  Eigen::Matrix3d edges;
  edges << b - a, c - a, d - a;
  const Eigen::Vector3d l = edges.inverse() * (p - a);
  return {1.0 - l.sum(), l[0], l[1], l[2]};
}

TetLocator::TetLocator(const TetMesh& mesh, const Eigen::Matrix3Xd& positions)
    : mesh_(&mesh), positions_(&positions) {
  std::vector<Eigen::AlignedBox3d> boxes;
  boxes.reserve(mesh.tets.size());
  for (std::size_t e = 0; e < mesh.tets.size(); ++e) {
    boxes.push_back(tet_box(mesh, positions, e));
  }
  grid_ = UniformGrid(boxes);
}

std::optional<TetLocation> TetLocator::locate(const Eigen::Vector3d& p, double tolerance) const {
  if (grid_.bounds().exteriorDistance(p) > tolerance) {
    return std::nullopt;
  }
  const auto [begin, end] = grid_.items(grid_.cell_of(p));
  std::optional<TetLocation> best;
  double best_margin = -std::numeric_limits<double>::infinity();
  for (const int* item = begin; item != end; ++item) {
    const Tet& t = mesh_->tets[static_cast<std::size_t>(*item)];
    const auto& x = *positions_;
    const Eigen::Vector4d w =
        tet_barycentric(x.col(t[0]), x.col(t[1]), x.col(t[2]), x.col(t[3]), p);
    // Of the candidates, keep the one p is most inside (matters on shared faces and edges).
    if (w.minCoeff() >= -tolerance && w.minCoeff() > best_margin) {
      best = TetLocation{static_cast<std::size_t>(*item), w};
      best_margin = w.minCoeff();
    }
  }
  return best;
}

SurfacePoint closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  // Voronoi regions of the vertices, then the edges, then the face (Ericson, Real-Time Collision
  // Detection, section 5.1.5).
  const Eigen::Vector3d ab = b - a;
  const Eigen::Vector3d ac = c - a;
  const Eigen::Vector3d ap = p - a;
  const auto make = [&](double u, double v, double w) {
    SurfacePoint s;
    s.barycentric = {u, v, w};
    s.point = u * a + v * b + w * c;
    s.distance = (p - s.point).norm();
    return s;
  };
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) {
    return make(1, 0, 0);
  }
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) {
    return make(0, 1, 0);
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return make(1 - v, v, 0);
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) {
    return make(0, 0, 1);
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return make(1 - w, 0, w);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return make(0, 1 - w, w);
  }
  const double denominator = 1.0 / (va + vb + vc);
  const double v = vb * denominator;
  const double w = vc * denominator;
  return make(1 - v - w, v, w);
}

SurfaceLocator::SurfaceLocator(const BoundarySurface& surface, const Eigen::Matrix3Xd& positions)
    : surface_(&surface), positions_(&positions) {
  boxes_.reserve(surface.triangles.size());
  update(positions);
}

void SurfaceLocator::update(const Eigen::Matrix3Xd& positions) {
  positions_ = &positions;
  boxes_.clear();
  for (const Triangle& t : surface_->triangles) {
    boxes_.push_back(triangle_box(t, positions));
  }
  grid_.build(boxes_, 2.0);
}

void SurfaceLocator::test_cell(const UniformGrid::CellIndex& cell, const Eigen::Vector3d& p,
                               SurfacePoint& best) const {
  const auto [begin, end] = grid_.items(cell);
  const auto& x = *positions_;
  for (const int* item = begin; item != end; ++item) {
    const Triangle& t = surface_->triangles[static_cast<std::size_t>(*item)];
    SurfacePoint candidate = closest_point_on_triangle(p, x.col(t[0]), x.col(t[1]), x.col(t[2]));
    if (candidate.distance < best.distance) {
      candidate.triangle = static_cast<std::size_t>(*item);
      best = candidate;
    }
  }
}

SurfacePoint SurfaceLocator::closest(const Eigen::Vector3d& p) const {
  SurfacePoint best;
  best.distance = std::numeric_limits<double>::infinity();
  const UniformGrid::CellIndex centre = grid_.cell_of(p);
  const auto& n = grid_.cells_per_axis();
  const int max_ring = std::max({n[0], n[1], n[2]});
  // Distance from p to the grid: cells in ring r are at least (r - 1) h - offset away.
  const double offset = grid_.bounds().exteriorDistance(p);
  for (int ring = 0; ring <= max_ring; ++ring) {
    if ((ring - 1) * grid_.min_cell_size() - offset > best.distance) {
      break;
    }
    for (int k = centre[2] - ring; k <= centre[2] + ring; ++k) {
      for (int j = centre[1] - ring; j <= centre[1] + ring; ++j) {
        for (int i = centre[0] - ring; i <= centre[0] + ring; ++i) {
          const bool on_ring = std::max({std::abs(i - centre[0]), std::abs(j - centre[1]),
                                         std::abs(k - centre[2])}) == ring;
          const bool in_grid = i >= 0 && j >= 0 && k >= 0 && i < n[0] && j < n[1] && k < n[2];
          if (on_ring && in_grid && grid_.cell_box({i, j, k}).exteriorDistance(p) < best.distance) {
            test_cell({i, j, k}, p, best);
          }
        }
      }
    }
  }
  return best;
}

std::optional<TetLocation> locate_deformed(const TetLocator& rest_locator, const TetMesh& mesh,
                                           const Eigen::Matrix3Xd& x, const Eigen::Vector3d& p,
                                           const Eigen::Vector3d& rest_guess) {
  constexpr int kIterations = 20;  // each step divides the error by about the strain: a few do
  constexpr double kTolerance = 1e-9;
  Eigen::Vector3d X = rest_guess;
  for (int i = 0; i < kIterations; ++i) {
    const std::optional<TetLocation> at_rest = rest_locator.locate(X, kTolerance);
    if (!at_rest) {
      return std::nullopt;
    }
    const Tet& t = mesh.tets[at_rest->tet];
    const Eigen::Vector4d w =
        tet_barycentric(x.col(t[0]), x.col(t[1]), x.col(t[2]), x.col(t[3]), p);
    if (w.minCoeff() >= -kTolerance) {
      return TetLocation{at_rest->tet, w};
    }
    Eigen::Vector3d x_of_X = Eigen::Vector3d::Zero();
    for (int k = 0; k < 4; ++k) {
      x_of_X += at_rest->barycentric[k] * x.col(t[static_cast<std::size_t>(k)]);
    }
    X += p - x_of_X;
  }
  return std::nullopt;
}

}  // namespace needlesteer::fem
