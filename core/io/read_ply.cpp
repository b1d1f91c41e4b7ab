// PLY reader: a text header that declares elements and their properties, then an ASCII or binary
// body. Every property of every element is read (or skipped) by its declared type, so extra vertex
// properties (normals, colours) and extra elements (edges, materials) are passed over correctly.
#include <algorithm>
#include <climits>
#include <cstring>
#include <type_traits>

#include "core/io/read_common.h"
#include "core/io/read_formats.h"

namespace advol {
namespace {

enum class PlyType { kInt8, kUInt8, kInt16, kUInt16, kInt32, kUInt32, kFloat32, kFloat64 };

bool parse_type(std::string_view name, PlyType* type) {
  static const struct { const char* name; PlyType type; } kTypes[] = {
      {"char", PlyType::kInt8},     {"int8", PlyType::kInt8},     {"uchar", PlyType::kUInt8},
      {"uint8", PlyType::kUInt8},   {"short", PlyType::kInt16},   {"int16", PlyType::kInt16},
      {"ushort", PlyType::kUInt16}, {"uint16", PlyType::kUInt16}, {"int", PlyType::kInt32},
      {"int32", PlyType::kInt32},   {"uint", PlyType::kUInt32},   {"uint32", PlyType::kUInt32},
      {"float", PlyType::kFloat32}, {"float32", PlyType::kFloat32}, {"double", PlyType::kFloat64},
      {"float64", PlyType::kFloat64}};
  for (const auto& t : kTypes)
    if (name == t.name) { *type = t.type; return true; }
  return false;
}

size_t type_size(PlyType t) {
  switch (t) {
    case PlyType::kInt8: case PlyType::kUInt8: return 1;
    case PlyType::kInt16: case PlyType::kUInt16: return 2;
    case PlyType::kInt32: case PlyType::kUInt32: case PlyType::kFloat32: return 4;
    case PlyType::kFloat64: return 8;
  }
  return 0;
}

bool is_integer(PlyType t) { return t != PlyType::kFloat32 && t != PlyType::kFloat64; }

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::kFloat32;  // of the items, for a list
  bool list = false;
  PlyType count_type = PlyType::kUInt8;
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyFormat { kAscii, kBinaryLittle, kBinaryBig };

struct PlyHeader {
  PlyFormat format = PlyFormat::kAscii;
  std::vector<PlyElement> elements;
  size_t body_offset = 0;
  int body_line = 1;
};

PlyHeader parse_header(const std::string& path, const std::string& data) {
  if (!(data.rfind("ply\n", 0) == 0 || data.rfind("ply\r\n", 0) == 0))
    throw file_error(path, "not a PLY file (it does not start with a 'ply' line)");
  const size_t end_pos = data.find("\nend_header");
  if (end_pos == std::string::npos) throw file_error(path, "no 'end_header' line (truncated header or not PLY)");
  size_t body = end_pos + std::strlen("\nend_header");
  while (body < data.size() && (data[body] == ' ' || data[body] == '\t' || data[body] == '\r')) ++body;
  if (body < data.size() && data[body] != '\n') throw file_error(path, "'end_header' is followed by other text");
  if (body < data.size()) ++body;

  PlyHeader header;
  header.body_offset = body;
  TextCursor in(path, std::string_view(data).substr(0, end_pos + 1));
  bool have_format = false;
  std::string_view tok;
  while (in.skip_line()) {  // the first line is "ply"
    if (!in.token_on_line(&tok)) continue;
    if (tok == "comment" || tok == "obj_info") continue;
    if (tok == "format") {
      if (!in.token_on_line(&tok)) in.fail("format line without a format");
      if (tok == "ascii") header.format = PlyFormat::kAscii;
      else if (tok == "binary_little_endian") header.format = PlyFormat::kBinaryLittle;
      else if (tok == "binary_big_endian") header.format = PlyFormat::kBinaryBig;
      else in.fail("unknown PLY format " + quoted(tok));
      have_format = true;
    } else if (tok == "element") {
      PlyElement e;
      if (!in.token_on_line(&tok)) in.fail("element without a name");
      e.name = std::string(tok);
      if (!in.token_on_line(&tok)) in.fail("element " + quoted(e.name) + " without a count");
      e.count = in.to_integer(tok, "element count");
      if (e.count < 0) in.fail("negative element count");
      header.elements.push_back(std::move(e));
    } else if (tok == "property") {
      if (header.elements.empty()) in.fail("property before any element");
      PlyProperty p;
      if (!in.token_on_line(&tok)) in.fail("property without a type");
      if (tok == "list") {
        p.list = true;
        if (!in.token_on_line(&tok) || !parse_type(tok, &p.count_type) || !is_integer(p.count_type))
          in.fail("list property needs an integer count type, found " + quoted(tok));
        if (!in.token_on_line(&tok)) in.fail("list property without an item type");
      }
      if (!parse_type(tok, &p.type)) in.fail("unknown property type " + quoted(tok));
      if (!in.token_on_line(&tok)) in.fail("property without a name");
      p.name = std::string(tok);
      header.elements.back().properties.push_back(std::move(p));
    } else {
      in.fail("unknown header line " + quoted(tok));
    }
  }
  if (!have_format) throw file_error(path, "no 'format' line in the PLY header");
  header.body_line = in.line() + 1;
  return header;
}

// Body sources: the same element walk reads ASCII tokens or binary values.
class AsciiBody {
 public:
  AsciiBody(const std::string& path, std::string_view text, int first_line) : in_(path, text, first_line) {}
  double scalar(PlyType t) {
    if (is_integer(t)) return static_cast<double>(in_.integer("an integer property"));
    return in_.number("a number");
  }
  long long integer(PlyType t) {
    if (!is_integer(t)) in_.fail("expected an integer");
    return in_.integer("an integer");
  }
  void skip(PlyType, long long n) { for (long long i = 0; i < n; ++i) in_.token("a property value"); }
  [[noreturn]] void fail(const std::string& message) const { in_.fail(message); }

 private:
  TextCursor in_;
};

class BinaryBody {
 public:
  BinaryBody(const std::string& path, std::string_view bytes, bool big_endian)
      : path_(path), p_(reinterpret_cast<const unsigned char*>(bytes.data())), end_(p_ + bytes.size()),
        big_(big_endian) {}
  void set_context(const std::string& element, long long record) { element_ = &element; record_ = record; }
  double scalar(PlyType t) {
    unsigned char b[8];
    take(t, b);
    switch (t) {
      case PlyType::kFloat32: { float f; std::memcpy(&f, b, 4); return f; }
      case PlyType::kFloat64: { double d; std::memcpy(&d, b, 8); return d; }
      default: return static_cast<double>(as_integer(t, b));
    }
  }
  long long integer(PlyType t) {
    unsigned char b[8];
    take(t, b);
    return as_integer(t, b);
  }
  void skip(PlyType t, long long n) {
    const unsigned long long bytes = static_cast<unsigned long long>(n) * type_size(t);
    if (n < 0 || bytes > static_cast<unsigned long long>(end_ - p_)) truncated();
    p_ += bytes;
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw file_error(path_, "element '" + *element_ + "' " + std::to_string(record_ + 1) + ": " + message);
  }

 private:
  [[noreturn]] void truncated() const { fail("data ends early (truncated?)"); }
  // Copies one value into `b` in host (little-endian) order.
  void take(PlyType t, unsigned char* b) {
    const size_t n = type_size(t);
    if (static_cast<size_t>(end_ - p_) < n) truncated();
    std::memcpy(b, p_, n);
    if (big_) std::reverse(b, b + n);
    p_ += n;
  }
  static long long as_integer(PlyType t, const unsigned char* b) {
    switch (t) {
      case PlyType::kInt8: return static_cast<std::int8_t>(b[0]);
      case PlyType::kUInt8: return b[0];
      case PlyType::kInt16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
      case PlyType::kUInt16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
      case PlyType::kInt32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
      case PlyType::kUInt32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
      default: return 0;
    }
  }
  std::string path_;
  const unsigned char* p_;
  const unsigned char* end_;
  bool big_;
  const std::string* element_ = nullptr;
  long long record_ = 0;
};

int find_property(const PlyElement& e, const char* name) {
  for (size_t i = 0; i < e.properties.size(); ++i)
    if (e.properties[i].name == name) return static_cast<int>(i);
  return -1;
}

template <class Body>
void set_context(Body& body, const std::string& element, long long record) {
  if constexpr (std::is_same_v<Body, BinaryBody>) body.set_context(element, record);
}

template <class Body>
TriMesh read_body(const std::string& path, const PlyHeader& header, Body& body, size_t body_bytes) {
  // Which properties hold the geometry; checked before reading so errors name the header.
  const PlyElement* vertex = nullptr;
  const PlyElement* face = nullptr;
  for (const auto& e : header.elements) {
    if (e.name == "vertex") vertex = &e;
    if (e.name == "face") face = &e;
  }
  if (!vertex) throw file_error(path, "no 'vertex' element in the PLY header");
  if (!face) throw file_error(path, "no 'face' element in the PLY header (no faces)");
  int xyz[3];
  const char* axis_names[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    xyz[k] = find_property(*vertex, axis_names[k]);
    if (xyz[k] < 0 || vertex->properties[xyz[k]].list)
      throw file_error(path, std::string("PLY vertex element has no scalar '") + axis_names[k] + "' property");
  }
  int corners_prop = find_property(*face, "vertex_indices");
  if (corners_prop < 0) corners_prop = find_property(*face, "vertex_index");
  if (corners_prop < 0 || !face->properties[corners_prop].list || !is_integer(face->properties[corners_prop].type))
    throw file_error(path, "PLY face element has no integer list 'vertex_indices' (or 'vertex_index')");
  const long long nv = vertex->count;

  TriMesh mesh;
  std::vector<int> corners;
  for (const auto& e : header.elements) {
    // A record without properties reads nothing: skipping them all keeps a count of 10^18 from
    // spinning for ever. Every other record takes at least one byte, which bounds the count.
    if (e.properties.empty()) continue;
    if (static_cast<unsigned long long>(e.count) > body_bytes)
      throw file_error(path, "element '" + e.name + "' count " + std::to_string(e.count) +
                                 " is more than the rest of the file can hold (truncated?)");
    const bool is_vertex = &e == vertex, is_face = &e == face;
    if (is_vertex) mesh.vertices.reserve(static_cast<size_t>(e.count));
    for (long long r = 0; r < e.count; ++r) {
      set_context(body, e.name, r);
      double c[3] = {0, 0, 0};
      for (size_t p = 0; p < e.properties.size(); ++p) {
        const PlyProperty& prop = e.properties[p];
        if (prop.list) {
          const long long n = body.integer(prop.count_type);
          if (n < 0) body.fail("negative list length " + std::to_string(n));
          if (!(is_face && static_cast<int>(p) == corners_prop)) { body.skip(prop.type, n); continue; }
          if (n < 3) body.fail("face " + std::to_string(r + 1) + " has " + std::to_string(n) + " corners (needs 3 or more)");
          corners.clear();
          for (long long i = 0; i < n; ++i) {
            const long long v = body.integer(prop.type);
            if (v < 0 || v >= nv)
              body.fail("face " + std::to_string(r + 1) + " refers to vertex " + std::to_string(v) +
                        ", out of range (the file has " + std::to_string(nv) + " vertices, indexed from 0)");
            corners.push_back(static_cast<int>(v));
          }
          add_polygon_fan(mesh.faces, corners.data(), static_cast<int>(n));
        } else if (is_vertex) {
          const double value = body.scalar(prop.type);
          for (int k = 0; k < 3; ++k)
            if (static_cast<int>(p) == xyz[k]) c[k] = value;
        } else {
          body.skip(prop.type, 1);
        }
      }
      if (is_vertex) {
        const Vec3 point(c[0], c[1], c[2]);
        if (!point.allFinite()) body.fail("vertex " + std::to_string(r + 1) + " has a non-finite coordinate");
        mesh.vertices.push_back(point);
      }
    }
  }
  return mesh;
}

}  // namespace

TriMesh read_ply(const std::string& path) { return read_ply_from_bytes(path, read_whole_file(path)); }

TriMesh read_ply_from_bytes(const std::string& path, const std::string& data) {
  const PlyHeader header = parse_header(path, data);
  const std::string_view body_bytes = std::string_view(data).substr(header.body_offset);
  TriMesh mesh;
  if (header.format == PlyFormat::kAscii) {
    AsciiBody body(path, body_bytes, header.body_line);
    mesh = read_body(path, header, body, body_bytes.size());
  } else {
    BinaryBody body(path, body_bytes, header.format == PlyFormat::kBinaryBig);
    mesh = read_body(path, header, body, body_bytes.size());
  }
  check_read_surface(path, mesh);
  return mesh;
}

}  // namespace advol
