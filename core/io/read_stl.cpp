// STL reader, ASCII and binary. Binary is recognised by its size (84 + 50 * triangle count), not by
// the "solid" prefix: many binary writers put "solid" in the 80-byte header.
#include <cctype>
#include <cmath>
#include <cstring>

#include "core/io/read_common.h"
#include "core/io/read_formats.h"

namespace advol {
namespace {

std::vector<Vec3> binary_stl_corners(const std::string& path, const std::string& data, std::uint32_t count) {
  std::vector<Vec3> corners;
  corners.reserve(3 * static_cast<size_t>(count));
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  for (std::uint32_t t = 0; t < count; ++t) {
    const unsigned char* record = bytes + 84 + 50 * static_cast<size_t>(t);
    for (int k = 0; k < 3; ++k) {  // skip the 12-byte normal
      const unsigned char* c = record + 12 + 12 * k;
      const Vec3 p(load_f32_le(c), load_f32_le(c + 4), load_f32_le(c + 8));
      if (!p.allFinite()) throw file_error(path, "triangle " + std::to_string(t + 1) + " has a non-finite coordinate");
      corners.push_back(p);
    }
  }
  return corners;
}

void expect_keyword(TextCursor& in, const char* keyword) {
  const std::string_view tok = in.token(keyword);
  if (!iequals(tok, keyword)) in.fail(std::string("expected '") + keyword + "', found " + quoted(tok));
}

std::vector<Vec3> ascii_stl_corners(const std::string& path, const std::string& data) {
  TextCursor in(path, data);
  std::vector<Vec3> corners;
  while (in.more()) {  // a file may hold several solids
    expect_keyword(in, "solid");
    in.skip_line();  // the solid's name
    for (;;) {
      const std::string_view tok = in.token("'facet' or 'endsolid'");
      if (iequals(tok, "endsolid")) { in.skip_line(); break; }
      if (!iequals(tok, "facet")) in.fail("expected 'facet' or 'endsolid', found " + quoted(tok));
      expect_keyword(in, "normal");
      for (int i = 0; i < 3; ++i) in.token("a normal component");  // recomputed from the corners anyway
      expect_keyword(in, "outer");
      expect_keyword(in, "loop");
      for (int k = 0; k < 3; ++k) {
        expect_keyword(in, "vertex");
        const double x = in.number("x coordinate");
        const double y = in.number("y coordinate");
        const double z = in.number("z coordinate");
        corners.emplace_back(x, y, z);
      }
      expect_keyword(in, "endloop");
      expect_keyword(in, "endfacet");
    }
  }
  return corners;
}

bool starts_with_solid(const std::string& data) {
  size_t i = 0;
  while (i < data.size() && std::isspace(static_cast<unsigned char>(data[i]))) ++i;
  return data.size() - i >= 5 && iequals(std::string_view(data).substr(i, 5), "solid");
}

}  // namespace

TriMesh read_stl(const std::string& path) { return read_stl_from_bytes(path, read_whole_file(path)); }

TriMesh read_stl_from_bytes(const std::string& path, const std::string& data) {
  std::vector<Vec3> corners;
  const bool has_count = data.size() >= 84;
  const std::uint32_t count = has_count ? load_u32_le(reinterpret_cast<const unsigned char*>(data.data()) + 80) : 0;
  if (has_count && data.size() == 84 + 50 * static_cast<std::uint64_t>(count)) {
    corners = binary_stl_corners(path, data, count);
  } else if (starts_with_solid(data) && std::memchr(data.data(), 0, data.size()) == nullptr) {
    corners = ascii_stl_corners(path, data);
  } else if (!has_count) {
    throw file_error(path, "not an STL file: " + std::to_string(data.size()) +
                               " bytes is too short for binary STL and it does not start with 'solid'");
  } else {
    throw file_error(path, "binary STL header says " + std::to_string(count) + " triangles, which takes " +
                               std::to_string(84 + 50 * static_cast<std::uint64_t>(count)) + " bytes, but the file has " +
                               std::to_string(data.size()) + " (truncated or not STL)");
  }
  TriMesh mesh = weld_triangle_soup(corners);
  check_read_surface(path, mesh);
  return mesh;
}

}  // namespace advol
