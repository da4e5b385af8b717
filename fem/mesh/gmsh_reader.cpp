#include "fem/mesh/gmsh_reader.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <unordered_map>
#include <vector>

#include "fem/mesh/gmsh_tokens.hpp"

namespace needlesteer::fem {

namespace {

constexpr int kTetrahedronType = 4;
// Fewest tokens an item of a section takes, for GmshTokens::count: a node is a tag and three
// coordinates; an element at least its tag and one node (4.1), or number, type, tag count and
// one node (2.2); a 4.1 entity block's header is four integers. (A 4.1 element block knows its
// type: an element takes its tag and that type's nodes.)
constexpr long kNodeTokens = 4;
constexpr long kElementTokens41 = 2;
constexpr long kElementTokens22 = 4;
constexpr long kBlockTokens = 4;

struct RawTet {
  long tag = 0;                 // Gmsh element tag, for messages
  std::size_t offset = 0;       // where it is in the text, for the message's line
  std::array<long, 4> nodes{};  // Gmsh node tags
};

struct RawMesh {
  std::unordered_map<long, Eigen::Vector3d> nodes;  // by Gmsh tag
  std::vector<RawTet> tets;
};

// A node coordinate: finite, and a place in the gel's frame in metres. The bound is that of the
// scenario's positions (gel.position_m in [-10, 10]); it keeps products of coordinates (volumes)
// finite, and it catches a mesh written in millimetres.
double coordinate(GmshTokens& in, const std::string& what) {
  constexpr double kMaxCoordinate_m = 10.0;
  const double value = in.finite(what);
  if (std::abs(value) > kMaxCoordinate_m) {
    char text[64];
    std::snprintf(text, sizeof text, " = %g: allowed -%g .. %g", value, kMaxCoordinate_m,
                  kMaxCoordinate_m);
    in.fail(what + text + " (metres in the gel frame: a mesh in millimetres needs scaling)");
  }
  return value;
}

void add_node(GmshTokens& in, long tag, RawMesh& raw) {
  const std::string node = "node " + std::to_string(tag) + ": ";
  // One coordinate at a time: a comma initializer left unfinished by a throw asserts.
  Eigen::Vector3d p;
  p.x() = coordinate(in, node + "x");
  p.y() = coordinate(in, node + "y");
  p.z() = coordinate(in, node + "z");
  if (!raw.nodes.try_emplace(tag, p).second) {
    in.fail("node " + std::to_string(tag) + " is defined twice: node tags must be unique");
  }
}

// The header of a 4.1 $Nodes or $Elements section: block count, then the total count and the
// smallest and largest tag (unused, but a count all the same). Returns the block count.
long read_block_count_41(GmshTokens& in, const std::string& items, long item_tokens) {
  const long blocks = in.count("entity block count", kBlockTokens);
  in.count(items + " count", item_tokens);
  in.integer();
  in.integer();
  return blocks;
}

void read_nodes_41(GmshTokens& in, RawMesh& raw) {
  const long blocks = read_block_count_41(in, "node", kNodeTokens);
  for (long b = 0; b < blocks; ++b) {
    const int dimension = in.integer_in(0, 3, "entity dimension");
    in.integer();  // entity tag
    const int parametric = in.integer_in(0, 1, "parametric flag");
    const long count = in.count("node count of the block", kNodeTokens);
    std::vector<long> tags(static_cast<std::size_t>(count));
    for (auto& tag : tags) {
      tag = in.integer();
    }
    for (const long tag : tags) {
      add_node(in, tag, raw);
      for (int u = 0; u < parametric * dimension; ++u) {
        in.finite("node " + std::to_string(tag) + ": parametric coordinate");  // unused
      }
    }
  }
}

// Nodes per element of the Gmsh element types a volume mesh may contain.
int nodes_of_type(int type, GmshTokens& in) {
  static const std::unordered_map<int, int> kNodesPerType{
      {1, 2}, {2, 3}, {3, 4}, {4, 4}, {5, 8}, {6, 6}, {7, 5}, {8, 3}, {9, 6}, {11, 10}, {15, 1}};
  const auto it = kNodesPerType.find(type);
  if (it == kNodesPerType.end()) {
    in.fail("unsupported element type " + std::to_string(type));
  }
  return it->second;
}

// Reads one element's node tags: keeps a tetrahedron, skips any other type.
void read_element_nodes(GmshTokens& in, long tag, std::size_t offset, int type, RawMesh& raw) {
  if (type == kTetrahedronType) {
    RawTet tet{tag, offset, {}};
    for (long& node : tet.nodes) {
      node = in.integer();
    }
    raw.tets.push_back(tet);
    return;
  }
  for (int n = nodes_of_type(type, in); n > 0; --n) {
    in.integer();
  }
}

void read_elements_41(GmshTokens& in, RawMesh& raw) {
  const long blocks = read_block_count_41(in, "element", kElementTokens41);
  for (long b = 0; b < blocks; ++b) {
    in.integer();  // entity dimension
    in.integer();  // entity tag
    const int type = in.integer_in(0, 1000, "element type");
    const long count = in.count("element count of the block", 1 + nodes_of_type(type, in));
    for (long e = 0; e < count; ++e) {
      const long tag = in.integer();
      read_element_nodes(in, tag, in.offset(), type, raw);
    }
  }
}

void read_nodes_22(GmshTokens& in, RawMesh& raw) {
  const long count = in.count("node count", kNodeTokens);
  for (long i = 0; i < count; ++i) {
    add_node(in, in.integer(), raw);
  }
}

void read_elements_22(GmshTokens& in, RawMesh& raw) {
  const long count = in.count("element count", kElementTokens22);
  for (long i = 0; i < count; ++i) {
    const long tag = in.integer();
    const std::size_t offset = in.offset();
    const int type = in.integer_in(0, 1000, "element type");
    for (long tags = in.count("tag count of element " + std::to_string(tag), 1); tags > 0; --tags) {
      in.integer();  // physical and elementary tags
    }
    read_element_nodes(in, tag, offset, type, raw);
  }
}

// Gmsh orients its tetrahedra positively; one that is not is a broken file, not a convention
// to repair (a node listed in the wrong place would move the element, and turning it over would
// hide that).
void require_positive(const GmshTokens& in, const RawTet& tet, const TetMesh& mesh, std::size_t e) {
  const double volume = tet_volume(mesh, e);
  if (volume > 0.0) {
    return;
  }
  char number[32];
  std::snprintf(number, sizeof number, "%.3g", volume);
  std::string nodes;
  for (const long node : tet.nodes) {
    nodes += " " + std::to_string(node);
  }
  const std::string text = "tetrahedron " + std::to_string(tet.tag) + " (nodes" + nodes + ") is " +
                           (volume < 0.0 ? "inverted" : "degenerate") + ": signed volume " +
                           number +
                           " m^3; allowed: > 0, Gmsh's positive orientation "
                           "(b-a).((c-a)x(d-a)) > 0";
  in.fail_at(tet.offset, text);
}

TetMesh renumber(const GmshTokens& in, const RawMesh& raw) {
  if (raw.tets.empty()) {
    throw MeshError(in.source() +
                    ": no tetrahedra (element type 4) in the file: mesh the volume "
                    "(gmsh -3)");
  }
  std::unordered_map<long, NodeIndex> index;
  std::vector<long> order;
  TetMesh mesh;
  for (const RawTet& raw_tet : raw.tets) {
    Tet tet{};
    for (std::size_t v = 0; v < 4; ++v) {
      const long tag = raw_tet.nodes[v];
      auto [it, inserted] = index.try_emplace(tag, static_cast<NodeIndex>(order.size()));
      if (inserted) {
        if (raw.nodes.find(tag) == raw.nodes.end()) {
          in.fail_at(raw_tet.offset, "tetrahedron " + std::to_string(raw_tet.tag) +
                                         " refers to node " + std::to_string(tag) +
                                         ", which the $Nodes section does not define");
        }
        order.push_back(tag);
      }
      tet[v] = it->second;
    }
    mesh.tets.push_back(tet);
  }
  mesh.rest_positions_G_m.resize(3, static_cast<Eigen::Index>(order.size()));
  for (std::size_t i = 0; i < order.size(); ++i) {
    mesh.rest_positions_G_m.col(static_cast<Eigen::Index>(i)) = raw.nodes.at(order[i]);
  }
  for (std::size_t e = 0; e < mesh.tets.size(); ++e) {
    require_positive(in, raw.tets[e], mesh, e);
  }
  return mesh;
}

}  // namespace

TetMesh parse_gmsh(std::string_view text, const std::string& source) {
  GmshTokens in(text, source);
  in.expect("$MeshFormat");
  const std::string version(in.next());
  const long file_type = in.integer();
  in.integer();  // data size
  if (file_type != 0) {
    in.fail("binary .msh files are not supported: save as ASCII");
  }
  const bool v41 = version.rfind("4.1", 0) == 0;
  if (!v41 && version.rfind("2.2", 0) != 0) {
    in.fail("unsupported .msh version " + version + ": allowed 4.1 or 2.2");
  }
  RawMesh raw;
  if (!in.skip_to("$Nodes")) {
    in.fail("no $Nodes section");
  }
  v41 ? read_nodes_41(in, raw) : read_nodes_22(in, raw);
  in.expect("$EndNodes");
  if (!in.skip_to("$Elements")) {
    in.fail("no $Elements section");
  }
  v41 ? read_elements_41(in, raw) : read_elements_22(in, raw);
  in.expect("$EndElements");
  return renumber(in, raw);
}

}  // namespace needlesteer::fem
