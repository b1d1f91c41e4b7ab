#pragma once
// Uniform red subdivision: every live tet into 8 in one sweep (4 corner tets, each a half-size copy
// of its parent, and the inner octahedron cut along one diagonal into 4), every edge halved at its
// midpoint. The same pattern red_refine_long_edges (red_refinement.h) reaches by splitting edges one
// at a time and repairing with flips, built here directly: the whole mesh is rewritten and its
// adjacency rebuilt once, about ten times faster than the local operators at 100k tets. For the
// switch from the coarse loop to l (advancing_volumes.cpp), where every edge of M is halved anyway.
//
// Each octahedron takes the diagonal whose four tets have the best worst scaled Jacobian (ties: the
// lowest diagonal index, so the result is deterministic). Boundary faces are cut into 4 at their
// edges' midpoints, so M's boundary stays where it was (up to the midpoints' rounding, as with
// split_edge). Vertex attributes of a midpoint are the means of its edge's ends (as split_edge);
// tet attributes are the parent's. Old vertices keep their ids; the midpoints follow, in the order
// of their edges (lower id, then higher id); tets are renumbered, parents' children in slot order.
#include "core/mesh/tet_mesh.h"

namespace advol {

struct RedSubdivisionStats {
  bool applied = false;  // false: some child would not be positive (exact orient3d); mesh unchanged
  long long new_vertices = 0;
  long long new_tets = 0;  // live tets after, 8 per tet before
};

// Dead tet slots are dropped (the result is compact). Never leaves a tet that is not positive:
// if rounding the midpoints would make any child flat or inverted, nothing changes.
RedSubdivisionStats red_subdivide_all(TetMesh& mesh);

}  // namespace advol
