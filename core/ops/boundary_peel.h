#pragma once
// Peeling flat tets off M's boundary. A tet with two or three faces on the boundary and almost no
// volume (a "cap" whose apex was projected onto T, or a "wedge" folded over a boundary edge) cannot be
// improved by moving its vertices, which all lie on T, nor by interior flips. Removing it exposes its
// other faces as boundary: they were faces of an embedded mesh, so the boundary stays free of
// self-intersections, and since the tet is flat the boundary moves by no more than its height.
//
// Topology: a three-face tet is removed only if its apex has no other tet (the apex then disappears);
// a two-face tet only if the edge its exposed faces share is not already a boundary edge (or that
// edge would carry four boundary faces). Tets with four boundary faces (a lone tet) are kept.
// Attributes of the dead slot are left as they were; compact() drops the slot and a vertex left
// without tets.
#include <functional>

#include "core/mesh/tet_mesh.h"

namespace advol {

struct BoundaryPeelStats {
  long long candidates = 0;  // tets with two or three boundary faces below the quality bound
  long long peeled = 0;
  long long refused_topology = 0;
};

// Removes tet t if it has two or three boundary faces and the topology allows it. Returns whether
// it did.
bool peel_boundary_tet(TetMesh& mesh, int t);

// Peels, until none is left (at most max_passes rounds), every tet with two or three boundary faces
// whose scaled Jacobian is below max_scaled_jacobian and, if given, for which may_peel(mesh, t) holds
// (a candidate it rejects is left alone and not counted as refused).
BoundaryPeelStats peel_flat_boundary_tets(TetMesh& mesh, double max_scaled_jacobian, int max_passes = 5,
                                          const std::function<bool(const TetMesh&, int)>& may_peel = {});

}  // namespace advol
