// Gmsh .msh reader, ASCII versions 2.x and 4.1: nodes and linear tetrahedra (type 4). Elements
// of lower dimension (points, lines, triangles, quads) are skipped; other volume elements are an
// error, since dropping them would leave holes.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <unordered_map>

#include "core/io/input_error.h"
#include "core/io/read_common.h"
#include "core/io/tet_mesh_reader_detail.h"

namespace advol::detail {
namespace {

constexpr int kGmshTetrahedron = 4;

// Nodes per element type (Gmsh's numbering) and whether the type is a volume element; 0 nodes
// for a type this table does not know.
struct ElementType { int nodes; bool volume; };
ElementType element_type(long long type) {
  switch (type) {
    case 1: return {2, false};   case 2: return {3, false};   case 3: return {4, false};
    case 4: return {4, true};    case 5: return {8, true};    case 6: return {6, true};
    case 7: return {5, true};    case 8: return {3, false};   case 9: return {6, false};
    case 10: return {9, false};  case 11: return {10, true};  case 12: return {27, true};
    case 13: return {18, true};  case 14: return {14, true};  case 15: return {1, false};
    case 16: return {8, false};  case 17: return {20, true};  case 18: return {15, true};
    case 19: return {13, true};  case 20: return {9, false};  case 21: return {10, false};
    case 22: return {12, false}; case 23: return {15, false}; case 24: return {15, false};
    case 25: return {21, false}; case 26: return {4, false};  case 27: return {5, false};
    case 28: return {6, false};  case 29: return {20, true};  case 30: return {35, true};
    case 31: return {56, true};  case 92: return {64, true};  case 93: return {125, true};
    default: return {0, false};
  }
}

class MshParser {
 public:
  MshParser(const std::string& path, std::string_view text, int first_line, bool version4)
      : cursor_(path, text, first_line), version4_(version4) {}

  RawTetMesh parse() {
    bool saw_nodes = false;
    while (cursor_.more()) {
      const std::string_view section = cursor_.token("a $Section");
      if (section.empty() || section[0] != '$') cursor_.fail("expected a $Section, found " + quoted(section));
      const std::string name(section.substr(1));
      if (name == "Nodes") {
        if (saw_nodes) cursor_.fail("a second $Nodes section");
        saw_nodes = true;
        version4_ ? nodes_v4() : nodes_v2();
      } else if (name == "Elements") {
        if (!saw_nodes) cursor_.fail("$Elements before $Nodes");
        version4_ ? elements_v4() : elements_v2();
      } else {
        // $MeshFormat was checked already; $PhysicalNames, $Entities, $NodeData, ... are skipped.
        skip_to_end(name);
        continue;
      }
      expect_end(name);
    }
    if (!saw_nodes) cursor_.fail("no $Nodes section");
    return std::move(raw_);
  }

 private:
  void skip_to_end(const std::string& name) {
    const std::string end = "$End" + name;
    while (true) {
      const std::string_view tok = cursor_.token(end.c_str());
      if (tok == end) return;
    }
  }
  void expect_end(const std::string& name) {
    const std::string end = "$End" + name;
    const std::string_view tok = cursor_.token(end.c_str());
    if (tok != end) cursor_.fail("expected " + end + ", found " + quoted(tok));
  }

  void add_node(long long tag, const Vec3& p) {
    if (!node_index_.emplace(tag, static_cast<int>(raw_.vertices.size())).second)
      cursor_.fail("node " + std::to_string(tag) + " is defined twice");
    raw_.vertices.push_back(p);
  }
  Vec3 coordinates() {
    const double x = cursor_.number("node x"), y = cursor_.number("node y"), z = cursor_.number("node z");
    return Vec3(x, y, z);
  }

  void nodes_v2() {
    const long long n = cursor_.count("node count");
    raw_.vertices.reserve(static_cast<size_t>(n));
    for (long long i = 0; i < n; ++i) {
      const long long tag = cursor_.integer("node tag");
      add_node(tag, coordinates());
    }
  }

  void nodes_v4() {
    const long long blocks = cursor_.count("node block count");
    const long long n = cursor_.count("node count");
    cursor_.integer("minimum node tag");
    cursor_.integer("maximum node tag");
    raw_.vertices.reserve(static_cast<size_t>(n));
    std::vector<long long> tags;
    for (long long b = 0; b < blocks; ++b) {
      const long long dim = cursor_.integer("entity dimension");
      cursor_.integer("entity tag");
      const long long parametric = cursor_.integer("parametric flag");
      const long long in_block = cursor_.count("nodes in block");
      if (dim < 0 || dim > 3) cursor_.fail("entity dimension " + std::to_string(dim));
      tags.resize(static_cast<size_t>(in_block));
      for (auto& t : tags) t = cursor_.integer("node tag");
      for (long long t : tags) {
        add_node(t, coordinates());
        for (long long k = 0; parametric && k < dim; ++k) cursor_.number("parametric coordinate");
      }
    }
    if (static_cast<long long>(raw_.vertices.size()) != n)
      cursor_.fail("$Nodes announces " + std::to_string(n) + " nodes but holds " + std::to_string(raw_.vertices.size()));
  }

  // Reads the nodes of one element of `type`; keeps it if it is a tetrahedron.
  void element(long long tag, long long type) {
    const ElementType et = element_type(type);
    if (et.nodes == 0) cursor_.fail("element " + std::to_string(tag) + " has unknown type " + std::to_string(type));
    if (et.volume && type != kGmshTetrahedron)
      cursor_.fail("element " + std::to_string(tag) + " has type " + std::to_string(type) +
                   "; only linear tetrahedra (type 4) are supported among volume elements");
    std::array<int, 4> tet{};
    for (int k = 0; k < et.nodes; ++k) {
      const long long node = cursor_.integer("element node");
      if (type != kGmshTetrahedron) continue;
      const auto it = node_index_.find(node);
      if (it == node_index_.end())
        cursor_.fail("element " + std::to_string(tag) + " refers to node " + std::to_string(node) + ", which is not defined");
      tet[k] = it->second;
    }
    if (type == kGmshTetrahedron) raw_.tets.push_back(tet);
  }

  void elements_v2() {
    const long long n = cursor_.count("element count");
    for (long long i = 0; i < n; ++i) {
      const long long tag = cursor_.integer("element tag");
      const long long type = cursor_.integer("element type");
      const long long ntags = cursor_.count("element tag count");
      for (long long k = 0; k < ntags; ++k) cursor_.integer("element tag");
      element(tag, type);
    }
  }

  void elements_v4() {
    const long long blocks = cursor_.count("element block count");
    cursor_.count("element count");
    cursor_.integer("minimum element tag");
    cursor_.integer("maximum element tag");
    for (long long b = 0; b < blocks; ++b) {
      cursor_.integer("entity dimension");
      cursor_.integer("entity tag");
      const long long type = cursor_.integer("element type");
      const long long in_block = cursor_.count("elements in block");
      for (long long i = 0; i < in_block; ++i) element(cursor_.integer("element tag"), type);
    }
  }

  TextCursor cursor_;
  bool version4_;
  RawTetMesh raw_;
  std::unordered_map<long long, int> node_index_;
};

}  // namespace

RawTetMesh read_gmsh_raw(const std::string& path, const std::string& text) {
  // The header is read by hand: a binary file has NUL bytes after it, which TextCursor refuses.
  const size_t at = text.find("$MeshFormat");
  if (at == std::string::npos || text.find_first_not_of(" \t\r\n") != at)
    throw file_error(path, "not a Gmsh file (it does not start with $MeshFormat)");
  const size_t line_start = text.find('\n', at);
  const size_t line_end = line_start == std::string::npos ? std::string::npos : text.find('\n', line_start + 1);
  if (line_end == std::string::npos) throw file_error(path, "truncated $MeshFormat");
  const std::string header = text.substr(line_start + 1, line_end - line_start - 1);
  char version[32] = {0};
  int file_type = -1, data_size = 0;
  if (std::sscanf(header.c_str(), "%31s %d %d", version, &file_type, &data_size) != 3)
    throw file_error(path, "line 2: malformed $MeshFormat header");
  const std::string v = version;
  const bool version4 = v == "4.1";
  if (!version4 && v.rfind("2.", 0) != 0)
    throw file_error(path, "MSH version " + v + " is not supported (use 2.2 or 4.1)");
  if (file_type != 0) throw file_error(path, "binary .msh files are not supported (save as ASCII)");
  const size_t end_format = text.find("$EndMeshFormat", line_end);
  if (end_format == std::string::npos) throw file_error(path, "no $EndMeshFormat");
  const size_t body = end_format + std::strlen("$EndMeshFormat");
  // TextCursor counts lines from the start of the body.
  const int first_line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + body, '\n'));
  MshParser parser(path, std::string_view(text).substr(body), first_line, version4);
  return parser.parse();
}

}  // namespace advol::detail
