#pragma once
// Removes needle triangles from M's boundary by collapsing their shortest edge, one boundary vertex
// into its neighbour. Why: at creases of T the front's vertices get projected onto the crease from
// both sides and end up close together; the thin boundary triangle between them caps a flat tet that
// no vertex move can fix (measured at l = 2%: 48 of chamfer's 57 tets under scaled Jacobian 0.2, and
// 17 of fandisk's 18, stand on a boundary triangle with an angle below 20 degrees). Interior-only
// coarsening (core/ops/short_edge_collapse.h) never touches them.
//
// A collapse is accepted only if: the link condition holds and every new tet is positive (exact;
// core/ops/edge_collapse.h); the worst scaled Jacobian of the new tets beats that of the tets they
// replace; every new boundary face's centroid is within max_face_distance of T, or no farther than
// the farthest centroid of the faces it replaces (the boundary keeps following T); and the new faces
// keep M's boundary free of self-intersections (the move guard's exact tests). Crossing T by a chord is allowed, as for the final projection: the kept vertex is on T.
//
// Deterministic: candidates by (smallest angle, sorted ids); each is judged on the boundary as the
// collapses before it left it (the guard's index is rebuilt where they changed it, and on return).
#include "core/advance/boundary_edit_stats.h"
#include "core/advance/move_guard.h"
#include "core/interfaces/target_queries.h"
#include "core/mesh/tet_mesh.h"

namespace advol {

struct NeedleCollapseOptions {
  double max_angle_deg = 20;      // a boundary triangle with a smaller angle is a needle
  double max_face_distance = 0;   // absolute; new boundary faces' centroids must be this near T
};

using NeedleCollapseStats = BoundaryEditStats;  // candidates: the needles' shortest edges

NeedleCollapseStats collapse_boundary_needles(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& target,
                                              const NeedleCollapseOptions& options);

}  // namespace advol
