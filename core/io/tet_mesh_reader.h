#pragma once
// Reads a tet mesh from .mesh (Medit, through read_medit_tet_mesh), .vtu (VTK XML ASCII, cell type
// 10: advol's own output and files like it) or .msh (Gmsh 2.2 and 4.1 ASCII, element type 4).
// The result has its adjacency built. Tets are kept exactly as written: an inverted or flat tet in
// the file stays inverted or flat, so `advol quality` can report it. Bad files are an InputError
// "path: problem".
#include <array>
#include <string>
#include <vector>

#include "core/mesh/tet_mesh.h"

namespace advol {

TetMesh read_tet_mesh(const std::string& path);
// The same over bytes in memory; `name` picks the format by its extension and names the file in messages.
TetMesh read_tet_mesh_from_bytes(const std::string& name, const std::string& bytes);

// A TetMesh from raw arrays (0-based ids) with adjacency built. InputError (naming `path`) if the
// mesh has no tets, or a tet has an id out of range or the same vertex twice.
TetMesh tet_mesh_from_arrays(const std::string& path, const std::vector<Vec3>& vertices,
                             const std::vector<std::array<int, 4>>& tets);

// True for the extensions read_tet_mesh knows: .mesh, .vtu, .msh (any case).
bool is_tet_mesh_input_extension(const std::string& path);

}  // namespace advol
