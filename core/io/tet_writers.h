#pragma once
// Writers for tet meshes and surfaces. Every file goes through write_file_atomically (a crash or
// an error never leaves a half-written file), every double is written so that it reads back to
// the same bits, and only live tets and the vertices they use are written (renumbered in order).
// A live tet that is not positively oriented (exact orient3d) is a bug upstream: std::logic_error,
// and nothing is written. An unwritable path is an InputError.
#include <string>

#include "core/mesh/tet_mesh.h"
#include "core/mesh/tri_mesh.h"

namespace advol {

// Medit ASCII: MeshVersionFormatted 2, Dimension 3, Vertices, Tetrahedra (reference 1),
// Triangles of the boundary (outward, reference 1), End. Indices are 1-based.
void write_medit_mesh(const TetMesh& mesh, const std::string& path);

// VTK XML UnstructuredGrid, ASCII, cell type 10 (VTK_TETRA). Cell fields: scaled_jacobian,
// min_dihedral, radius_ratio, volume, then every array of mesh.tet_attributes (an attribute with
// the name of a quality field is skipped: the field is recomputed). Point fields: every array of
// mesh.vertex_attributes.
void write_vtu(const TetMesh& mesh, const std::string& path);
// The names of the cell fields write_vtu derives from the geometry (read_tet_mesh skips them).
const std::vector<std::string>& vtu_quality_field_names();

// Gmsh MSH 4.1 ASCII: one volume entity holding every node and the tets (type 4, physical group 2
// "volume"), one surface entity holding the boundary triangles (type 2, physical group 1
// "boundary").
void write_gmsh_msh(const TetMesh& mesh, const std::string& path);

// The boundary surface as OBJ: only the vertices the boundary uses, faces oriented outward.
void write_boundary_obj(const TetMesh& mesh, const std::string& path);

// A triangle surface as OBJ, every vertex as it is (v lines, then 1-based f lines).
void write_surface_obj(const TriMesh& surface, const std::string& path);

// Picks the writer by extension: .mesh, .vtu, .msh, .obj (boundary). InputError otherwise.
void write_tet_mesh(const TetMesh& mesh, const std::string& path);

// True for the extensions write_tet_mesh knows.
bool is_tet_mesh_output_extension(const std::string& path);

}  // namespace advol
