#pragma once
// Internals of read_tet_mesh: one raw reader per format that is not Medit.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry/vec3.h"

namespace advol::detail {

struct RawTetMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 4>> tets;  // 0-based, as written
  // Named scalar fields (one value per vertex / per tet of `tets`).
  std::vector<std::pair<std::string, std::vector<double>>> vertex_fields, tet_fields;
};

// `path` names the file in messages; `text` is its whole content.
RawTetMesh read_vtu_raw(const std::string& path, std::string text);
RawTetMesh read_gmsh_raw(const std::string& path, const std::string& text);

}  // namespace advol::detail
