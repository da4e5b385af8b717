// Mesh: generator node counts, quality checks, boundary, point location and closest triangle
// against brute force, and the Gmsh reader on a mesh made by the real gmsh program.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include <catch2/catch.hpp>

#include "fem/mesh/box_mesh.hpp"
#include "fem/mesh/feature_edges.hpp"
#include "fem/mesh/gmsh_reader.hpp"
#include "fem/mesh/mesh_quality.hpp"
#include "fem/mesh/spatial_queries.hpp"
#include "run_program.hpp"
#include "scenario_file.hpp"

using namespace needlesteer::fem;
using Catch::Matchers::Contains;

namespace {

const Eigen::Vector3d kGelSize(0.08, 0.06, 0.10);

double total_volume(const TetMesh& mesh) {
  double volume = 0.0;
  for (std::size_t e = 0; e < mesh.tet_count(); ++e) {
    volume += tet_volume(mesh, e);
  }
  return volume;
}

// A random point in tetrahedron e; with `on_face` set, one barycentric weight is zero (a point on
// a face), with `on_edge` two are (a point on an edge).
Eigen::Vector3d random_point(const TetMesh& mesh, std::size_t e, std::mt19937& rng, int zeros) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::Vector4d w(unit(rng), unit(rng), unit(rng), unit(rng));
  for (int z = 0; z < zeros; ++z) {
    w[z] = 0.0;
  }
  w /= w.sum();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int v = 0; v < 4; ++v) {
    p += w[v] * mesh.node(mesh.tets[e][static_cast<std::size_t>(v)]);
  }
  return p;
}

bool brute_force_contains(const TetMesh& mesh, const Eigen::Vector3d& p, double tolerance) {
  for (const Tet& t : mesh.tets) {
    const Eigen::Vector4d w =
        tet_barycentric(mesh.node(t[0]), mesh.node(t[1]), mesh.node(t[2]), mesh.node(t[3]), p);
    if (w.minCoeff() >= -tolerance) {
      return true;
    }
  }
  return false;
}

}  // namespace

TEST_CASE("Box generator hits the target node count within 5 %", "[mesh]") {
  for (const int target : {600, 1100, 1500, 1800, 5000, 10000, 20000}) {
    const GridResolution grid = choose_box_resolution(kGelSize, target);
    INFO("target " << target << " got " << grid.node_count());
    CHECK(std::abs(grid.node_count() - target) <= 0.05 * target);
  }
  // A long thin box too.
  const GridResolution thin = choose_box_resolution({0.2, 0.02, 0.02}, 1500);
  CHECK(std::abs(thin.node_count() - 1500) <= 75);
}

TEST_CASE("Box mesh is conforming, positively oriented and fills the box", "[mesh]") {
  const TetMesh mesh = make_box_mesh(kGelSize, choose_box_resolution(kGelSize, 1500));
  CHECK_NOTHROW(check_mesh(mesh, "box mesh"));
  CHECK(total_volume(mesh) == Approx(kGelSize.prod()).epsilon(1e-12));
  const BoundarySurface surface = extract_boundary(mesh);
  // A conforming grid mesh has 2 triangles per boundary cell face and every boundary node on it.
  const auto& n = choose_box_resolution(kGelSize, 1500).nodes_per_axis;
  const int faces =
      2 * ((n[0] - 1) * (n[1] - 1) + (n[1] - 1) * (n[2] - 1) + (n[0] - 1) * (n[2] - 1));
  CHECK(surface.triangles.size() == static_cast<std::size_t>(2 * faces));
  CHECK(surface.nodes.size() ==
        static_cast<std::size_t>(n[0] * n[1] * n[2] - (n[0] - 2) * (n[1] - 2) * (n[2] - 2)));
  // Outward normals: the surface encloses the box volume (divergence theorem).
  double enclosed = 0.0;
  for (const Triangle& t : surface.triangles) {
    enclosed += mesh.node(t[0]).dot(mesh.node(t[1]).cross(mesh.node(t[2]))) / 6.0;
  }
  CHECK(enclosed == Approx(kGelSize.prod()).epsilon(1e-12));
}

TEST_CASE("A box mesh's feature edges are the box's twelve edges, each cell's edge once",
          "[mesh]") {
  const GridResolution grid = choose_box_resolution(kGelSize, 1500);
  const TetMesh mesh = make_box_mesh(kGelSize, grid);
  const std::vector<Edge> edges =
      feature_edges(extract_boundary(mesh), mesh.rest_positions_G_m, std::numbers::pi / 6.0);
  const auto& n = grid.nodes_per_axis;
  CHECK(edges.size() == static_cast<std::size_t>(4 * (n[0] - 1 + n[1] - 1 + n[2] - 1)));
  double length_m = 0.0;
  for (const Edge& edge : edges) {
    length_m += (mesh.node(edge[1]) - mesh.node(edge[0])).norm();
    for (const NodeIndex node : edge) {  // on two of the box's faces at least
      const Eigen::Vector3d p = mesh.node(node);
      int faces = 0;
      for (int axis = 0; axis < 3; ++axis) {
        faces += (std::abs(p[axis]) < 1e-12 || std::abs(p[axis] - kGelSize[axis]) < 1e-12) ? 1 : 0;
      }
      CHECK(faces >= 2);
    }
  }
  CHECK(length_m == Approx(4.0 * kGelSize.sum()).epsilon(1e-12));
}

TEST_CASE("Mesh checks reject inverted and degenerate tetrahedra by id", "[mesh]") {
  TetMesh mesh = make_box_mesh({1, 1, 1}, GridResolution{{2, 2, 2}});
  std::swap(mesh.tets[3][0], mesh.tets[3][1]);
  CHECK_THROWS_WITH(check_mesh(mesh, "m.msh"), Contains("m.msh: tetrahedron 3 is inverted"));
  mesh = make_box_mesh({1, 1, 1}, GridResolution{{2, 2, 2}});
  mesh.rest_positions_G_m.col(mesh.tets[2][3]) =
      mesh.node(mesh.tets[2][0]) + Eigen::Vector3d(1e-9, 0, 0);
  CHECK_THROWS_WITH(check_mesh(mesh, "m.msh"), Contains("is degenerate"));
}

TEST_CASE("Point location agrees with brute force, on faces and edges too", "[mesh][query]") {
  const TetMesh mesh = make_box_mesh(kGelSize, choose_box_resolution(kGelSize, 1100));
  const TetLocator locator(mesh, mesh.rest_positions_G_m);
  std::mt19937 rng(11);
  std::uniform_int_distribution<std::size_t> pick(0, mesh.tet_count() - 1);
  for (int sample = 0; sample < 600; ++sample) {
    const std::size_t e = pick(rng);
    const Eigen::Vector3d p = random_point(mesh, e, rng, sample % 3);  // inside, face, edge
    const auto found = locator.locate(p);
    INFO("sample " << sample);
    REQUIRE(found.has_value());
    CHECK(found->barycentric.minCoeff() >= -1e-9);
    CHECK(found->barycentric.sum() == Approx(1.0));
    Eigen::Vector3d q = Eigen::Vector3d::Zero();
    for (int v = 0; v < 4; ++v) {
      q += found->barycentric[v] * mesh.node(mesh.tets[found->tet][static_cast<std::size_t>(v)]);
    }
    CHECK((q - p).norm() < 1e-12);
  }
  std::uniform_real_distribution<double> around(-0.02, 0.12);
  for (int sample = 0; sample < 300; ++sample) {
    const Eigen::Vector3d p(around(rng), around(rng), around(rng));
    CHECK(locator.locate(p).has_value() == brute_force_contains(mesh, p, 1e-9));
  }
}

TEST_CASE("Closest boundary triangle agrees with brute force", "[mesh][query]") {
  const TetMesh mesh = make_box_mesh(kGelSize, choose_box_resolution(kGelSize, 600));
  const BoundarySurface surface = extract_boundary(mesh);
  const SurfaceLocator locator(surface, mesh.rest_positions_G_m);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> around(-0.05, 0.15);
  for (int sample = 0; sample < 300; ++sample) {
    const Eigen::Vector3d p(around(rng), around(rng), around(rng));
    double brute = std::numeric_limits<double>::infinity();
    for (const Triangle& t : surface.triangles) {
      brute = std::min(
          brute,
          closest_point_on_triangle(p, mesh.node(t[0]), mesh.node(t[1]), mesh.node(t[2])).distance);
    }
    const SurfacePoint found = locator.closest(p);
    INFO("sample " << sample);
    CHECK(found.distance == Approx(brute).margin(1e-14));
    CHECK((found.point - p).norm() == Approx(found.distance).margin(1e-14));
  }
}

TEST_CASE("Gmsh reader reads a mesh made by gmsh (format 4.1 and 2.2)", "[mesh][gmsh]") {
  const needlesteer::testing::TemporaryFolder dir;
  const std::string geo = std::string(NEEDLESTEER_SOURCE_DIR) + "/tests/data/gel_box.geo";
  // 4.1 with parametric coordinates too: u on curves, u v on surfaces (as many as the dimension).
  int file = 0;
  for (const std::string format : {"msh41", "msh22", "msh41 -save_parametric"}) {
    const std::string msh = (dir.path() / ("gel_box_" + std::to_string(++file) + ".msh")).string();
    const auto gmsh = needlesteer::testing::run_program("gmsh " + geo + " -3 -format " + format +
                                                        " -o " + msh + " -v 0");
    INFO(gmsh.err);
    REQUIRE(gmsh.status == 0);
    std::ifstream in(msh);
    std::stringstream text;
    text << in.rdbuf();
    const TetMesh mesh = parse_gmsh(text.str(), msh);
    INFO(format << ": " << mesh.node_count() << " nodes, " << mesh.tet_count() << " tets");
    CHECK(mesh.tet_count() > 100);
    CHECK_NOTHROW(check_mesh(mesh, msh));
    CHECK(total_volume(mesh) == Approx(0.04 * 0.03 * 0.02).epsilon(1e-9));
    const Eigen::Vector3d lo = mesh.rest_positions_G_m.rowwise().minCoeff();
    const Eigen::Vector3d hi = mesh.rest_positions_G_m.rowwise().maxCoeff();
    CHECK(lo.norm() < 1e-12);
    CHECK((hi - Eigen::Vector3d(0.04, 0.03, 0.02)).norm() < 1e-12);
  }
}

TEST_CASE("Gmsh reader reports malformed files with file and line", "[mesh][gmsh]") {
  CHECK_THROWS_WITH(parse_gmsh("$MeshFormat\n3.0 0 8\n$EndMeshFormat\n", "a.msh"),
                    "a.msh:2: unsupported .msh version 3.0: allowed 4.1 or 2.2");
  CHECK_THROWS_WITH(parse_gmsh("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 1 1 1\n3 1 0 "
                               "1\n1\nx 0 0\n",
                               "b.msh"),
                    "b.msh:8: node 1: x = 'x': allowed a finite number");
  CHECK_THROWS_WITH(parse_gmsh("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n"
                               "$EndNodes\n$Elements\n1\n1 15 2 0 1 1\n$EndElements\n",
                               "c.msh"),
                    Contains("c.msh: no tetrahedra"));
}

namespace {

// A .msh 2.2 text: the four nodes of the unit corner tetrahedron (unless nodes is given) and the
// given element lines. Lines: 5 the node count, 6-9 the nodes, 12 the element count, 13 on the
// elements.
std::string msh22(const std::string& elements, const std::string& nodes =
                                                   "4\n1 0 0 0\n2 1 0 0\n"
                                                   "3 0 1 0\n4 0 0 1\n") {
  const auto count = std::count(elements.begin(), elements.end(), '\n');
  return "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" + nodes + "$EndNodes\n$Elements\n" +
         std::to_string(count) + "\n" + elements + "$EndElements\n";
}

const std::string kTet22 = "7 4 2 0 1 1 2 3 4\n";

// The same in 4.1: one entity block of nodes (line 6 its header, 7-10 the tags, 11-14 the
// coordinates) and one of tetrahedra (line 17 the section header, 18 the block's, 19 on).
std::string msh41(const std::string& node_block_count, const std::string& coordinates) {
  return "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 4 1 4\n3 1 0 " + node_block_count +
         "\n1\n2\n3\n4\n" + coordinates +
         "$EndNodes\n$Elements\n1 1 7 7\n3 1 4 1\n7 1 2 3 4\n$EndElements\n";
}

}  // namespace

TEST_CASE("Gmsh reader reads the minimal files of its own tests", "[mesh][gmsh]") {
  const TetMesh mesh = parse_gmsh(msh22(kTet22), "a.msh");
  REQUIRE(mesh.tet_count() == 1);
  CHECK(tet_volume(mesh, 0) == Approx(1.0 / 6.0));
  const TetMesh mesh41 = parse_gmsh(msh41("4", "0 0 0\n1 0 0\n0 1 0\n0 0 1\n"), "b.msh");
  CHECK(tet_volume(mesh41, 0) == Approx(1.0 / 6.0));
}

TEST_CASE("Gmsh reader refuses a coordinate that is not a finite number", "[mesh][gmsh]") {
  CHECK_THROWS_WITH(parse_gmsh(msh22(kTet22, "4\n1 0 0 0\n2 nan 0 0\n3 0 1 0\n4 0 0 1\n"), "a.msh"),
                    "a.msh:7: node 2: x = 'nan': allowed a finite number");
  CHECK_THROWS_WITH(parse_gmsh(msh41("4", "0 0 0\n1 inf 0\n0 1 0\n0 0 1\n"), "b.msh"),
                    "b.msh:12: node 2: y = 'inf': allowed a finite number");
  CHECK_THROWS_WITH(
      parse_gmsh(msh22(kTet22, "4\n1 0 0 0\n2 1 0 0\n3 0 1 -1e999\n4 0 0 1\n"), "c.msh"),
      "c.msh:8: node 3: z = '-1e999': allowed a finite number");
}

TEST_CASE("Gmsh reader refuses a coordinate beyond 10 m (a mesh in millimetres)", "[mesh][gmsh]") {
  CHECK_THROWS_WITH(
      parse_gmsh(msh22(kTet22, "4\n1 0 0 0\n2 80 0 0\n3 0 60 0\n4 0 0 100\n"), "a.msh"),
      "a.msh:7: node 2: x = 80: allowed -10 .. 10 (metres in the gel frame: a mesh in millimetres "
      "needs scaling)");
  // Found by fuzzing: finite coordinates whose volume overflowed to inf or nan.
  CHECK_THROWS_WITH(
      parse_gmsh(msh22(kTet22, "4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 1e308 0 1\n"), "b.msh"),
      Contains("b.msh:9: node 4: x = 1e+308: allowed -10 .. 10"));
}

TEST_CASE("Gmsh reader refuses a negative or oversized count before allocating", "[mesh][gmsh]") {
  // A 4.1 block's node count sized a vector: negative or huge, it ended in std::bad_alloc.
  CHECK_THROWS_WITH(parse_gmsh(msh41("-4", "0 0 0\n"), "a.msh"),
                    "a.msh:6: node count of the block -4: allowed 0 .. 10000000");
  CHECK_THROWS_WITH(parse_gmsh(msh41("1000000000000", "0 0 0\n"), "a.msh"),
                    "a.msh:6: node count of the block 1000000000000: allowed 0 .. 10000000");
  CHECK_THROWS_WITH(parse_gmsh(msh41("5000", "0 0 0\n"), "a.msh"),
                    "a.msh:6: node count of the block 5000: more than the 74 bytes left in the "
                    "file can hold (at most 9)");
  CHECK_THROWS_WITH(parse_gmsh(msh22(kTet22, "20000000\n1 0 0 0\n"), "b.msh"),
                    "b.msh:5: node count 20000000: allowed 0 .. 10000000");
  const std::string elements = msh22(kTet22);
  std::string huge = elements;
  huge.replace(huge.find("$Elements\n1\n"), 12, "$Elements\n9999999\n");
  CHECK_THROWS_WITH(parse_gmsh(huge, "c.msh"),
                    "c.msh:12: element count 9999999: more than the 32 bytes left in the file can "
                    "hold (at most 4)");
}

TEST_CASE("Gmsh reader refuses inverted and flat tetrahedra by their tag", "[mesh][gmsh]") {
  // Nodes 1 2 4 3: the corner tetrahedron turned over (it used to be re-oriented in silence).
  CHECK_THROWS_WITH(parse_gmsh(msh22("7 4 2 0 1 1 2 4 3\n"), "a.msh"),
                    "a.msh:13: tetrahedron 7 (nodes 1 2 4 3) is inverted: signed volume -0.167 "
                    "m^3; allowed: > 0, Gmsh's positive orientation (b-a).((c-a)x(d-a)) > 0");
  CHECK_THROWS_WITH(parse_gmsh(msh22("7 4 2 0 1 1 2 3 4\n8 4 2 0 1 1 2 3 3\n"), "b.msh"),
                    "b.msh:14: tetrahedron 8 (nodes 1 2 3 3) is degenerate: signed volume 0 "
                    "m^3; allowed: > 0, Gmsh's positive orientation (b-a).((c-a)x(d-a)) > 0");
}

TEST_CASE("Gmsh reader refuses a node tag defined twice", "[mesh][gmsh]") {
  CHECK_THROWS_WITH(
      parse_gmsh(msh22(kTet22, "5\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n2 5 5 5\n"), "a.msh"),
      "a.msh:10: node 2 is defined twice: node tags must be unique");
}
