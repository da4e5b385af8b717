#include "fem/mesh/gmsh_reader.hpp"

#include <algorithm>
#include <charconv>
#include <unordered_map>
#include <vector>

namespace needlesteer::fem {

namespace {

constexpr int kTetrahedronType = 4;

// Whitespace-separated tokens with line numbers, for messages.
class Tokens {
 public:
  Tokens(std::string_view text, std::string source) : text_(text), source_(std::move(source)) {}

  std::string_view next() {
    skip_space();
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) {
      ++pos_;
    }
    if (start == pos_) {
      fail("unexpected end of file");
    }
    return text_.substr(start, pos_ - start);
  }
  template <class T>
  T number() {
    const std::string_view token = next();
    T value{};
    const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (error != std::errc() || end != token.data() + token.size()) {
      fail("expected a number, found '" + std::string(token) + "'");
    }
    return value;
  }
  void expect(std::string_view word) {
    const std::string_view token = next();
    if (token != word) {
      fail("expected " + std::string(word) + ", found '" + std::string(token) + "'");
    }
  }
  /// Skips tokens up to and including word; false at the end of the text.
  bool skip_to(std::string_view word) {
    while (true) {
      skip_space();
      if (pos_ >= text_.size()) {
        return false;
      }
      if (next() == word) {
        return true;
      }
    }
  }
  [[noreturn]] void fail(const std::string& problem) const {
    const auto line = 1 + std::count(text_.begin(), text_.begin() + static_cast<long>(pos_), '\n');
    throw MeshError(source_ + ":" + std::to_string(line) + ": " + problem);
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }
  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      ++pos_;
    }
  }
  std::string_view text_;
  std::string source_;
  std::size_t pos_ = 0;
};

struct RawMesh {
  std::unordered_map<long, Eigen::Vector3d> nodes;  // by Gmsh tag
  std::vector<std::array<long, 4>> tets;            // Gmsh node tags
};

// The header of a 4.1 $Nodes or $Elements section: block count, then total count, min and max
// tag (unused). Returns the block count.
long read_block_count_41(Tokens& in) {
  const auto blocks = in.number<long>();
  for (int unused = 0; unused < 3; ++unused) {
    in.number<long>();
  }
  return blocks;
}

void read_nodes_41(Tokens& in, RawMesh& raw) {
  const long blocks = read_block_count_41(in);
  for (long b = 0; b < blocks; ++b) {
    in.number<int>();  // entity dimension
    in.number<int>();  // entity tag
    const int parametric = in.number<int>();
    const auto count = in.number<long>();
    std::vector<long> tags(static_cast<std::size_t>(count));
    for (auto& tag : tags) {
      tag = in.number<long>();
    }
    for (const long tag : tags) {
      Eigen::Vector3d p;
      p << in.number<double>(), in.number<double>(), in.number<double>();
      for (int extra = 0; extra < parametric * 3; ++extra) {
        in.number<double>();  // parametric coordinates (at most 3), unused
      }
      raw.nodes[tag] = p;
    }
  }
}

// Nodes per element of the Gmsh element types a volume mesh may contain.
int nodes_of_type(int type, Tokens& in) {
  static const std::unordered_map<int, int> kNodesPerType{
      {1, 2}, {2, 3}, {3, 4}, {4, 4}, {5, 8}, {6, 6}, {7, 5}, {8, 3}, {9, 6}, {11, 10}, {15, 1}};
  const auto it = kNodesPerType.find(type);
  if (it == kNodesPerType.end()) {
    in.fail("unsupported element type " + std::to_string(type));
  }
  return it->second;
}

// Reads one element's node tags: keeps a tetrahedron, skips any other type.
void read_element_nodes(Tokens& in, int type, RawMesh& raw) {
  if (type == kTetrahedronType) {
    raw.tets.push_back(
        {in.number<long>(), in.number<long>(), in.number<long>(), in.number<long>()});
    return;
  }
  for (int n = nodes_of_type(type, in); n > 0; --n) {
    in.number<long>();
  }
}

void read_elements_41(Tokens& in, RawMesh& raw) {
  const long blocks = read_block_count_41(in);
  for (long b = 0; b < blocks; ++b) {
    in.number<int>();  // entity dimension
    in.number<int>();  // entity tag
    const int type = in.number<int>();
    const auto count = in.number<long>();
    for (long e = 0; e < count; ++e) {
      in.number<long>();  // element tag
      read_element_nodes(in, type, raw);
    }
  }
}

void read_nodes_22(Tokens& in, RawMesh& raw) {
  const auto count = in.number<long>();
  for (long i = 0; i < count; ++i) {
    const long tag = in.number<long>();
    Eigen::Vector3d p;
    p << in.number<double>(), in.number<double>(), in.number<double>();
    raw.nodes[tag] = p;
  }
}

void read_elements_22(Tokens& in, RawMesh& raw) {
  const auto count = in.number<long>();
  for (long i = 0; i < count; ++i) {
    in.number<long>();  // element number
    const int type = in.number<int>();
    for (int tags = in.number<int>(); tags > 0; --tags) {
      in.number<long>();  // physical and elementary tags
    }
    read_element_nodes(in, type, raw);
  }
}

TetMesh renumber(const RawMesh& raw, const std::string& source) {
  if (raw.tets.empty()) {
    throw MeshError(source +
                    ": no tetrahedra (element type 4) in the file: mesh the volume "
                    "(gmsh -3)");
  }
  std::unordered_map<long, NodeIndex> index;
  std::vector<long> order;
  TetMesh mesh;
  for (const auto& tags : raw.tets) {
    Tet tet{};
    for (std::size_t v = 0; v < 4; ++v) {
      auto [it, inserted] = index.try_emplace(tags[v], static_cast<NodeIndex>(order.size()));
      if (inserted) {
        if (raw.nodes.find(tags[v]) == raw.nodes.end()) {
          throw MeshError(source + ": a tetrahedron refers to node " + std::to_string(tags[v]) +
                          ", which the $Nodes section does not define");
        }
        order.push_back(tags[v]);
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
    if (tet_volume(mesh, e) < 0.0) {
      std::swap(mesh.tets[e][2], mesh.tets[e][3]);
    }
  }
  return mesh;
}

}  // namespace

TetMesh parse_gmsh(std::string_view text, const std::string& source) {
  Tokens in(text, source);
  in.expect("$MeshFormat");
  const std::string version(in.next());
  const int file_type = in.number<int>();
  in.number<int>();  // data size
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
  return renumber(raw, source);
}

}  // namespace needlesteer::fem
