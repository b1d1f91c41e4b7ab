#pragma once
// Reads the target surface T from any supported file, chosen by extension (case-insensitive):
// .obj, .off, .stl (ASCII or binary), .ply (ascii / binary), .mesh (Medit: boundary of the tets, or
// its triangles). Polygons are fan-triangulated. Throws InputError "path: problem" for anything it
// cannot read: missing file, unknown extension, truncated data, garbage, bad indices, NaN/Inf, no faces.
#include <string>

#include "core/mesh/tri_mesh.h"

namespace advol {

TriMesh read_surface(const std::string& path);
// The same over bytes in memory; `name` picks the format by its extension and names the file in messages.
TriMesh read_surface_from_bytes(const std::string& name, const std::string& bytes);

// The extensions read_surface() knows, for usage messages: ".obj, .off, .stl, .ply, .mesh".
const char* surface_extensions();

}  // namespace advol
