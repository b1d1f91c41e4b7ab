// Wavefront OBJ reader: line by line over the whole-file buffer.
#include <climits>

#include "core/io/read_common.h"
#include "core/io/read_formats.h"

namespace advol {
namespace {

// Statements that carry no surface geometry (attributes, grouping, materials, curves, points, lines).
bool ignored_statement(std::string_view s) {
  static const char* const kIgnored[] = {"vn", "vt", "vp", "o", "g", "s", "usemtl", "mtllib", "l", "p",
                                         "mg", "lod", "maplib", "usemap", "shadow_obj", "trace_obj",
                                         "bevel", "c_interp", "d_interp", "cstype", "deg", "bmat", "step",
                                         "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp",
                                         "end", "con", "ctech", "stech", "call", "csh"};
  for (const char* k : kIgnored)
    if (s == k) return true;
  return false;
}

// The vertex index of a face corner "i", "i/t", "i//n" or "i/t/n", resolved to 0-based.
int corner_index(const TextCursor& in, std::string_view tok, long long vertices_so_far) {
  const std::string_view head = tok.substr(0, tok.find('/'));
  if (head.empty()) in.fail("face corner " + quoted(tok) + " has no vertex index");
  const long long i = in.to_integer(head, "vertex index");
  if (i == 0) in.fail("vertex index 0 in face (OBJ indices start at 1)");
  const long long resolved = i > 0 ? i - 1 : vertices_so_far + i;
  if (resolved < 0)
    in.fail("relative vertex index " + std::to_string(i) + " reaches before the first vertex (" +
            std::to_string(vertices_so_far) + " vertices so far)");
  if (resolved > INT_MAX) in.fail("vertex index " + std::to_string(i) + " is too large");
  return static_cast<int>(resolved);
}

}  // namespace

TriMesh read_obj(const std::string& path) { return read_obj_from_bytes(path, read_whole_file(path)); }

TriMesh read_obj_from_bytes(const std::string& path, const std::string& data) {
  TextCursor in(path, data);
  TriMesh mesh;
  std::vector<int> triangle_line;  // source line of every triangle, for index errors found at the end
  std::vector<int> corners;
  std::string_view tok;
  if (!data.empty()) do {
    if (!in.token_on_line(&tok)) continue;
    if (tok == "v") {
      double c[3];
      for (double& x : c) {
        if (!in.token_on_line(&tok)) in.fail("vertex needs 3 coordinates");
        x = in.to_double(tok, "coordinate");
      }
      mesh.vertices.emplace_back(c[0], c[1], c[2]);  // a 4th (w) or colour values are ignored
    } else if (tok == "f" || tok == "fo") {
      corners.clear();
      while (in.token_on_line(&tok))
        corners.push_back(corner_index(in, tok, static_cast<long long>(mesh.vertices.size())));
      if (corners.size() < 3) in.fail("face with " + std::to_string(corners.size()) + " corners (needs 3 or more)");
      add_polygon_fan(mesh.faces, corners.data(), static_cast<int>(corners.size()));
      triangle_line.resize(mesh.faces.size(), in.line());
    } else if (!ignored_statement(tok)) {
      in.fail("unknown OBJ statement " + quoted(tok));
    }
  } while (in.skip_line());

  // Positive indices may point forward, so their range is known only now.
  const long long nv = static_cast<long long>(mesh.vertices.size());
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    for (int v : mesh.faces[f])
      if (v >= nv)
        throw file_error(path, "line " + std::to_string(triangle_line[f]) + ": vertex index " +
                                   std::to_string(v + 1) + " out of range (the file has " + std::to_string(nv) +
                                   " vertices)");
  check_read_surface(path, mesh);
  return mesh;
}

}  // namespace advol
