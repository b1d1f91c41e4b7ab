// OFF reader (ASCII). Records are read as tokens and the rest of each record's line is dropped, so
// colours or normals after the coordinates or the corner list do not matter.
#include <algorithm>

#include "core/io/read_common.h"
#include "core/io/read_formats.h"

namespace advol {

TriMesh read_off(const std::string& path) { return read_off_from_bytes(path, read_whole_file(path)); }

TriMesh read_off_from_bytes(const std::string& path, const std::string& data) {
  TextCursor in(path, data);
  const std::string_view header = in.token("the OFF header");
  const bool is_off = header.size() >= 3 && header.substr(header.size() - 3) == "OFF" &&
                      header.find_first_not_of("STCN") == header.size() - 3;
  if (!is_off) {
    if (header.size() >= 3 && header.substr(header.size() - 3) == "OFF")
      in.fail("unsupported OFF variant " + quoted(header) + " (only 3D OFF, COFF, NOFF, CNOFF, STOFF)");
    in.fail("missing OFF header (found " + quoted(header) + ")");
  }
  std::string_view tok;
  if (in.token_on_line(&tok) && iequals(tok, "BINARY")) in.fail("binary OFF is not supported");
  const long long nv = tok.empty() ? in.count("vertex count") : in.to_integer(tok, "vertex count");
  if (nv < 0) in.fail("negative vertex count");
  const long long nf = in.count("face count");
  if (in.token_on_line(&tok)) in.to_integer(tok, "edge count");  // present in the header, unused
  in.skip_line();

  TriMesh mesh;
  mesh.vertices.reserve(static_cast<size_t>(std::min<long long>(nv, static_cast<long long>(data.size()))));
  for (long long i = 0; i < nv; ++i) {
    if (!in.more())
      in.fail("file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices (truncated?)");
    const double x = in.number("x coordinate");
    const double y = in.number("y coordinate");
    const double z = in.number("z coordinate");
    mesh.vertices.emplace_back(x, y, z);
    in.skip_line();
  }
  std::vector<int> corners;
  for (long long f = 0; f < nf; ++f) {
    if (!in.more())
      in.fail("file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces (truncated?)");
    const long long k = in.integer("corner count of a face");
    if (k < 3) in.fail("face with " + std::to_string(k) + " corners (needs 3 or more)");
    if (static_cast<unsigned long long>(k) > in.bytes_left()) in.fail("face corner count " + std::to_string(k) + " is too large (truncated?)");
    corners.resize(static_cast<size_t>(k));
    for (int& c : corners) {
      const long long v = in.integer("vertex index");
      if (v < 0 || v >= nv)
        in.fail("vertex index " + std::to_string(v) + " out of range (the file has " + std::to_string(nv) +
                " vertices, indexed from 0)");
      c = static_cast<int>(v);
    }
    add_polygon_fan(mesh.faces, corners.data(), static_cast<int>(k));
    in.skip_line();
  }
  check_read_surface(path, mesh);
  return mesh;
}

}  // namespace advol
