#pragma once
// What every tet-mesh writer needs: the live part of a TetMesh renumbered compactly (only the
// vertices live tets use, in id order; live tets in slot order), its outward boundary triangles,
// and exact text for doubles.
#include <ostream>
#include <string>
#include <vector>

#include "core/mesh/tet_mesh.h"

namespace advol {

struct TetWriteView {
  std::vector<Vec3> positions;   // used vertices, in increasing old id
  std::vector<int> old_vertex;   // new vertex id -> vertex id in the mesh
  std::vector<Tet> tets;         // live tets with new vertex ids
  std::vector<int> tet_slot;     // new tet id -> tet slot in the mesh
  std::vector<Tri> boundary;     // boundary faces (outward), new vertex ids
};

// Throws std::logic_error if a live tet is not positively oriented by the exact predicate (an
// inverted or flat tet is never written) or refers to a vertex that does not exist.
TetWriteView make_write_view(const TetMesh& mesh);

// The values of a per-vertex / per-tet attribute array in view order (0 past the array's end).
std::vector<double> vertex_values(const TetWriteView& view, const std::vector<double>& by_vertex);
std::vector<double> tet_values(const TetWriteView& view, const std::vector<double>& by_slot);

// Shortest decimal text that reads back to exactly the same double (std::to_chars).
void write_double(std::ostream& out, double x);
// "x y z" with write_double, no line end.
void write_point(std::ostream& out, const Vec3& p);
std::string format_double(double x);

// Lower-case extension of a path including the dot ("" if none).
std::string lowercase_extension(const std::string& path);

}  // namespace advol
