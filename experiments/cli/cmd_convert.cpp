// advol convert IN OUT: between tet mesh formats (.mesh, .vtu, .msh), from a tet mesh to its
// boundary (.obj), and from any surface format to OBJ.
#include <iostream>

#include "core/geometry/predicates.h"
#include "core/io/input_error.h"
#include "core/io/medit_reader.h"
#include "core/io/surface_reader.h"
#include "core/io/tet_mesh_reader.h"
#include "core/io/tet_writers.h"
#include "core/io/write_common.h"
#include "experiments/cli/args.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/exit_codes.h"

namespace advol {
namespace {

const char* const kUsage = "advol convert IN OUT";

void print_help() {
  std::cout << "usage: " << kUsage << "\n\n"
            << "Converts by the file extensions:\n"
            << "  tet mesh (.mesh with tetrahedra, .vtu, .msh) -> .mesh, .vtu (with per-tet quality fields),\n"
            << "                                                  .msh (Gmsh 4.1 ASCII) or .obj (its boundary)\n"
            << "  surface (" << surface_extensions() << ")          -> .obj\n"
            << "A .mesh file without tetrahedra is a surface. Tet meshes with inverted or flat tets are refused\n"
            << "(advol writes only positively oriented tets; `advol quality` reports them).\n\n"
            << "exit codes: 0 ok, 2 unreadable input, unsupported conversion or unwritable output\n";
}

// A .mesh holds a tet mesh when it has tetrahedra; .vtu and .msh always do.
bool input_is_tet_mesh(const std::string& path) {
  const std::string ext = lowercase_extension(path);
  if (ext == ".vtu" || ext == ".msh") return true;
  if (ext == ".mesh") return !read_medit_tet_mesh(path).tets.empty();
  return false;
}

void refuse_bad_orientation(const std::string& path, const TetMesh& mesh) {
  long inverted = 0, flat = 0;
  for (int t = 0; t < mesh.tet_slots(); ++t) {
    if (!mesh.alive(t)) continue;
    const Tet& v = mesh.tets[t];
    const int s = orient3d(mesh.positions[v[0]], mesh.positions[v[1]], mesh.positions[v[2]], mesh.positions[v[3]]);
    inverted += s < 0;
    flat += s == 0;
  }
  if (inverted || flat)
    throw file_error(path, "has " + std::to_string(inverted) + " inverted and " + std::to_string(flat) +
                               " flat tets; advol writes only positively oriented tets (see advol quality)");
}

}  // namespace

int cmd_convert(const CommandArgs& argv) {
  const Args args(argv, {}, {});
  if (args.flag("--help")) { print_help(); return kExitOk; }
  args.expect_positionals(2, 2, kUsage);
  const std::string& in = args.positionals()[0];
  const std::string& out = args.positionals()[1];
  if (!is_tet_mesh_output_extension(out))
    throw file_error(out, "unknown output format '" + lowercase_extension(out) + "' (use .mesh, .vtu, .msh or .obj)");

  if (input_is_tet_mesh(in)) {
    const TetMesh mesh = read_tet_mesh(in);
    refuse_bad_orientation(in, mesh);
    write_tet_mesh(mesh, out);
    std::cout << "wrote " << out << ": " << (lowercase_extension(out) == ".obj" ? "boundary of " : "")
              << mesh.num_live_tets() << " tets, " << mesh.boundary_faces().size() << " boundary triangles\n";
    return kExitOk;
  }
  const TriMesh surface = read_surface(in);
  if (lowercase_extension(out) != ".obj")
    throw file_error(out, "a surface can only be converted to .obj (" + in + " has no tetrahedra)");
  write_surface_obj(surface, out);
  std::cout << "wrote " << out << ": " << surface.vertices.size() << " vertices, " << surface.faces.size() << " triangles\n";
  return kExitOk;
}

}  // namespace advol
