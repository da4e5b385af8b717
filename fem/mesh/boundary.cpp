#include "fem/mesh/boundary.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <unordered_map>

namespace needlesteer::fem {

namespace {

// Faces opposite vertex 0..3 of a positively oriented tetrahedron, ordered so that their normal
// points away from the opposite vertex (outwards).
constexpr std::array<std::array<int, 3>, 4> kFaces{{{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}}};

struct FaceKey {
  std::array<NodeIndex, 3> sorted;
  bool operator==(const FaceKey& other) const { return sorted == other.sorted; }
};

struct FaceKeyHash {
  std::size_t operator()(const FaceKey& key) const {
    std::size_t h = 1469598103934665603ULL;
    for (const NodeIndex n : key.sorted) {
      h = (h ^ static_cast<std::size_t>(n)) * 1099511628211ULL;
    }
    return h;
  }
};

struct FaceUse {
  Triangle triangle;
  std::size_t tet;
  int count;
};

}  // namespace

BoundarySurface extract_boundary(const TetMesh& mesh) {
  std::unordered_map<FaceKey, FaceUse, FaceKeyHash> faces;
  faces.reserve(mesh.tets.size() * 2);
  for (std::size_t e = 0; e < mesh.tets.size(); ++e) {
    for (const auto& local : kFaces) {
      const Tet& t = mesh.tets[e];
      const Triangle triangle{t[static_cast<std::size_t>(local[0])],
                              t[static_cast<std::size_t>(local[1])],
                              t[static_cast<std::size_t>(local[2])]};
      FaceKey key{triangle};
      std::sort(key.sorted.begin(), key.sorted.end());
      auto [it, inserted] = faces.try_emplace(key, FaceUse{triangle, e, 0});
      ++it->second.count;
    }
  }
  BoundarySurface surface;
  for (const auto& [key, use] : faces) {
    if (use.count == 1) {
      surface.triangles.push_back(use.triangle);
      surface.owner_tets.push_back(use.tet);
    }
  }
  // Deterministic order (the hash map's is not): by owner tetrahedron, then nodes.
  std::vector<std::size_t> order(surface.triangles.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    order[i] = i;
  }
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::tie(surface.owner_tets[a], surface.triangles[a]) <
           std::tie(surface.owner_tets[b], surface.triangles[b]);
  });
  BoundarySurface sorted;
  for (const std::size_t i : order) {
    sorted.triangles.push_back(surface.triangles[i]);
    sorted.owner_tets.push_back(surface.owner_tets[i]);
    for (const NodeIndex n : surface.triangles[i]) {
      sorted.nodes.push_back(n);
    }
  }
  std::sort(sorted.nodes.begin(), sorted.nodes.end());
  sorted.nodes.erase(std::unique(sorted.nodes.begin(), sorted.nodes.end()), sorted.nodes.end());
  sorted.node_triangles.resize(static_cast<std::size_t>(mesh.node_count()));
  for (std::size_t i = 0; i < sorted.triangles.size(); ++i) {
    for (const NodeIndex n : sorted.triangles[i]) {
      sorted.node_triangles[static_cast<std::size_t>(n)].push_back(i);
    }
  }
  return sorted;
}

Eigen::Vector3d vertex_normal(const BoundarySurface& surface, const Eigen::Matrix3Xd& x,
                              NodeIndex node) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const std::size_t i : surface.node_triangles[static_cast<std::size_t>(node)]) {
    const Triangle& t = surface.triangles[i];
    const auto at = static_cast<std::size_t>(std::find(t.begin(), t.end(), node) - t.begin());
    const Eigen::Vector3d p = x.col(t[at]);
    const Eigen::Vector3d a = x.col(t[(at + 1) % 3]) - p;
    const Eigen::Vector3d b = x.col(t[(at + 2) % 3]) - p;
    const Eigen::Vector3d normal = a.cross(b);
    const double angle = std::atan2(normal.norm(), a.dot(b));
    sum += angle * normal.normalized();
  }
  return sum.normalized();
}

Eigen::Vector3d smooth_normal(const BoundarySurface& surface, const Eigen::Matrix3Xd& x,
                              std::size_t triangle, const Eigen::Vector3d& barycentric) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    sum += barycentric[k] *
           vertex_normal(surface, x, surface.triangles[triangle][static_cast<std::size_t>(k)]);
  }
  return sum.normalized();
}

}  // namespace needlesteer::fem
