#pragma once
// Medit `.mesh` (ASCII) reader: vertices, tetrahedra and triangles. `advol quality` reads tet meshes
// with read_medit_tet_mesh(); read_surface() takes the surface of a .mesh from read_medit_surface().
#include <array>
#include <string>
#include <vector>

#include "core/geometry/vec3.h"
#include "core/mesh/tri_mesh.h"

namespace advol {

struct MeditTets {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 4>> tets;  // 0-based, as written (orientation not changed)
  std::vector<Tri> triangles;            // 0-based; the file's Triangles section, if any
};

// Reads Vertices, Tetrahedra and Triangles; skips the other standard sections (Edges, Corners,
// Ridges, Normals, ...). Needs a Vertices section; tets and triangles may be empty (the caller decides
// whether that is an error). Indices are checked against the vertex count; coordinates must be finite.
MeditTets read_medit_tet_mesh(const std::string& path);
// The same over bytes in memory; `name` stands for the file in messages.
MeditTets read_medit_tet_mesh_from_bytes(const std::string& name, const std::string& bytes);

// The faces that belong to exactly one tet, each oriented outward (turned by the sign of its tet's
// exact volume; flat tets keep the written order), in order of first appearance. Vertices that no
// boundary face uses are dropped; the rest keep their order.
TriMesh tet_boundary(const std::vector<Vec3>& vertices, const std::vector<std::array<int, 4>>& tets);

// The surface of a .mesh: the boundary of its tets if it has any, otherwise its Triangles.
TriMesh read_medit_surface(const std::string& path);
TriMesh read_medit_surface_from_bytes(const std::string& name, const std::string& bytes);

}  // namespace advol
