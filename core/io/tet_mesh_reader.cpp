#include "core/io/tet_mesh_reader.h"

#include <algorithm>

#include "core/io/input_error.h"
#include "core/io/medit_reader.h"
#include "core/io/read_common.h"
#include "core/io/tet_mesh_reader_detail.h"
#include "core/io/tet_writers.h"
#include "core/io/write_common.h"

namespace advol {

bool is_tet_mesh_input_extension(const std::string& path) {
  const std::string ext = lowercase_extension(path);
  return ext == ".mesh" || ext == ".vtu" || ext == ".msh";
}

TetMesh tet_mesh_from_arrays(const std::string& path, const std::vector<Vec3>& vertices,
                             const std::vector<std::array<int, 4>>& tets) {
  if (tets.empty()) throw file_error(path, "has no tetrahedra");
  const long nv = static_cast<long>(vertices.size());
  for (size_t t = 0; t < tets.size(); ++t) {
    const auto& v = tets[t];
    for (int i = 0; i < 4; ++i) {
      if (v[i] < 0 || v[i] >= nv)
        throw file_error(path, "tetrahedron " + std::to_string(t + 1) + " refers to vertex " + std::to_string(v[i] + 1) +
                                   " of " + std::to_string(nv));
      for (int j = 0; j < i; ++j)
        if (v[i] == v[j])
          throw file_error(path, "tetrahedron " + std::to_string(t + 1) + " uses vertex " + std::to_string(v[i] + 1) + " twice");
    }
  }
  TetMesh mesh;
  mesh.positions.reserve(vertices.size());
  for (const Vec3& p : vertices) mesh.add_vertex(p);
  mesh.tets.reserve(tets.size());
  for (const auto& t : tets) mesh.add_tet(t);
  mesh.rebuild_adjacency();
  return mesh;
}

namespace {

[[noreturn]] void unknown_format(const std::string& path, const std::string& ext) {
  throw file_error(path, "unknown tet mesh format '" + ext + "' (use .mesh, .vtu or .msh)");
}

}  // namespace

TetMesh read_tet_mesh(const std::string& path) {
  if (!is_tet_mesh_input_extension(path)) unknown_format(path, lowercase_extension(path));
  return read_tet_mesh_from_bytes(path, read_whole_file(path));
}

TetMesh read_tet_mesh_from_bytes(const std::string& path, const std::string& bytes) {
  const std::string ext = lowercase_extension(path);
  if (ext == ".mesh") {
    const MeditTets m = read_medit_tet_mesh_from_bytes(path, bytes);
    return tet_mesh_from_arrays(path, m.vertices, m.tets);
  }
  detail::RawTetMesh raw;
  if (ext == ".vtu") raw = detail::read_vtu_raw(path, bytes);
  else if (ext == ".msh") raw = detail::read_gmsh_raw(path, bytes);
  else unknown_format(path, ext);
  TetMesh mesh = tet_mesh_from_arrays(path, raw.vertices, raw.tets);
  // Fields the writer derives from the geometry are not attributes: they would go stale.
  const auto& derived = vtu_quality_field_names();
  for (auto& [name, values] : raw.vertex_fields) mesh.vertex_attributes.get_or_add(name) = std::move(values);
  for (auto& [name, values] : raw.tet_fields) {
    if (std::find(derived.begin(), derived.end(), name) != derived.end()) continue;
    mesh.tet_attributes.get_or_add(name) = std::move(values);
  }
  return mesh;
}

}  // namespace advol
