#pragma once
// Flips: replace the tets of a small convex cluster by another triangulation of the same cluster.
// Each one checks its configuration combinatorially, refuses if a new tet would have
// orient3d <= 0 (exact) or if the new edge/face already exists elsewhere, and otherwise calls
// TetMesh::replace_tets. A refused flip leaves the mesh untouched. Cost: the stars involved.
//
// Per-tet attributes: every new tet copies the values of the first old tet (the tet t of flip_23,
// the first tet around the edge for the others). Exact when the old tets agree, e.g. region labels.
#include <array>
#include <vector>

#include "core/mesh/tet_mesh.h"
#include "core/ops/op_result.h"

namespace advol {

// 2-3: tet t and its neighbour across local face `local_face` (an interior face) become three tets
// around the new edge joining their two opposite vertices.
OpResult flip_23(TetMesh& mesh, int t, int local_face);

// 3-2: interior edge ab with exactly three tets becomes the face of its three link vertices.
OpResult flip_32(TetMesh& mesh, int a, int b);

// 4-4: interior edge ab with exactly four tets whose link is a 4-cycle with c and d opposite each
// other; replaced by the four tets around edge cd. The caller picks the diagonal (c, d).
OpResult flip_44(TetMesh& mesh, int a, int b, int c, int d);

// Edge removal (n to 2n - 4, Shewchuk's generalisation of 3-2): interior edge ab with a closed ring
// of n tets is removed and the ring's link polygon r0 .. r(n-1) (edge_ring order) is triangulated by
// the n - 2 triangles given as ring indices i < j < k; each triangle (ri, rj, rk) becomes the tets
// (a, ri, rj, rk) and (b, ri, rk, rj). Refused unless the triangles triangulate the polygon (n - 2 of
// them, every diagonal shared by two, every ring side used once), every new tet is positive and no
// diagonal already is an edge of the mesh. n = 3 is flip_32, n = 4 with one diagonal flip_44.
// A boundary edge ab (an open ring r0 .. r(n-1) of n - 1 tets, whose ends are the third vertices of
// its two boundary faces) is removed the same way: the polygon's side r(n-1) r0 becomes a boundary
// edge, with boundary faces (a, r0, r(n-1)) and (b, r(n-1), r0) in place of (a, b, r0) and
// (a, b, r(n-1)); it must not be an edge yet. The boundary changes shape, so whether the new faces
// may stand is the caller's to judge (core/advance/boundary_flips.h); n = 3 is flip_22 without its
// coplanarity test.
OpResult flip_edge_removal(TetMesh& mesh, int a, int b, const std::vector<std::array<int, 3>>& triangles);

// 2-2: boundary edge ab with exactly two tets whose boundary faces are abc and abd (c, d in either
// order); replaced by boundary edge cd. The two faces must be coplanar, or the boundary's shape
// would change: with coplanarity_tolerance == 0 (default) orient3d(a,b,c,d) must be exactly 0.
// A positive tolerance also accepts |det[b-a,c-a,d-a]| <= tolerance * |b-a| |c-a| |d-a| (a sine-like,
// scale-free measure); it exists for faces that are flat up to rounding, e.g. the pieces of one
// face cut at rounded midpoints. The new tets must still be positively oriented, exactly.
OpResult flip_22(TetMesh& mesh, int a, int b, int c, int d, double coplanarity_tolerance = 0.0);

}  // namespace advol
