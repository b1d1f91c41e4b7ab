#pragma once
// Edge split: a new vertex on edge ab; every tet of the shell of ab becomes two (one keeps a, the
// other keeps b). Works for interior and boundary edges.
//
// Attributes: the new vertex gets, for every vertex attribute, the mean of the values at a and b
// (so a flag set on both ends stays set, a distance is interpolated). Each new tet copies every
// per-tet attribute of the tet it was cut from.
//
// Refused (mesh untouched) when a or b is not a vertex, ab is not an edge, or a new tet would have
// orient3d <= 0. The midpoint (the default) always passes in exact arithmetic; a rounded midpoint
// of a near-degenerate tet may not, and is refused like any other position.
// A boundary edge split elsewhere than on the segment ab changes the boundary's shape: keeping that
// shape (or checking it against T) is the caller's job, as for any vertex move.
// Cost: the star of a.
#include "core/mesh/tet_mesh.h"
#include "core/ops/op_result.h"

namespace advol {

OpResult split_edge(TetMesh& mesh, int a, int b, const Vec3& new_position);
OpResult split_edge(TetMesh& mesh, int a, int b);  // at the midpoint

}  // namespace advol
