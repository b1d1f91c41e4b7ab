#include "core/io/tet_writers.h"

#include "core/io/input_error.h"
#include "core/io/write_common.h"

namespace advol {

bool is_tet_mesh_output_extension(const std::string& path) {
  const std::string ext = lowercase_extension(path);
  return ext == ".mesh" || ext == ".vtu" || ext == ".msh" || ext == ".obj";
}

void write_tet_mesh(const TetMesh& mesh, const std::string& path) {
  const std::string ext = lowercase_extension(path);
  if (ext == ".mesh") return write_medit_mesh(mesh, path);
  if (ext == ".vtu") return write_vtu(mesh, path);
  if (ext == ".msh") return write_gmsh_msh(mesh, path);
  if (ext == ".obj") return write_boundary_obj(mesh, path);
  throw file_error(path, "unknown tet mesh output format '" + ext + "' (use .mesh, .vtu, .msh or .obj)");
}

}  // namespace advol
