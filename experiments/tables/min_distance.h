#pragma once
// The smallest distance from M to T, which summary.json does not record: the exact distance from
// every boundary vertex of the saved mesh to the nearest triangle of T, minimised. (Over the whole
// boundary the minimum can only be smaller; at a boundary vertex projected onto T it is ~0.)
#include <string>

namespace advol {

// In the units of the files; NaN if either file is missing or unreadable.
double min_boundary_vertex_distance(const std::string& tet_mesh_path, const std::string& surface_path);

}  // namespace advol
