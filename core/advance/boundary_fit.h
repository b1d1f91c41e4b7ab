#pragma once
// The last step of a run: M's boundary vertices move off T along their normals so that M's faces
// straddle T instead of lying under it as chords.
//
// Why: with every vertex on T, a face over a curved part of T is a chord that strays from T by its
// sagitta s (l^2 / 8R), all of it on one side, and so does every face around a convex or concave
// vertex. A vertex moved out by part of the mean stray of its faces' middles leaves its faces crossing
// T: measured on the 35 models at l = 2% (share 0.75), the mean distance between M's boundary and T
// falls from a median of 0.047% to 0.029% of the diagonal and the Hausdorff distance from 0.70% to
// 0.63% (lower on every model), with the same tets and the quality floors kept. The vertices end up
// off T by a fraction of the sagitta instead of on it.
//
// Why 0.75 in default.json: on a sphere of radius R, a face of edge h with its corners on it strays by
// (h^2 / 2R)(ab + bc + ca) at barycentric point (a, b, c), h^2 / 6R at its middle; the offset that
// minimises the mean squared distance between the faces and the sphere (the L2 projection of that
// stray onto functions linear on each face) is h^2 / 8R, three quarters of the middle's stray. Shares
// of 0.5, 0.75 and 1 on bone and duck: the mean distance is lowest at 0.75, the Hausdorff distance
// keeps falling up to 1 (it sits where T is sharpest, which no offset along the normal fits).
//
// Each vertex's offset is computed from the boundary as it is before any of them moves (so the offsets
// do not depend on the order; whether the guard takes each move may), capped at max_offset times the
// vertex's local length scale, and applied with the floor rule of boundary_projection.h (halved where the floors or the guard refuse; T itself is not a
// wall here: the faces are meant to cross it).
#include "core/advance/boundary_projection.h"
#include "core/advance/move_guard.h"
#include "core/interfaces/target_queries.h"
#include "core/mesh/tet_mesh.h"

namespace advol {

struct BoundaryFitOptions {
  double share = 0.75;      // of the mean stray of the umbrella's face middles, along the vertex normal
  double max_offset = 0;    // absolute cap on a vertex's offset (times its local length scale)
  BoundaryProjection floors;  // min_scaled_jacobian, min_dihedral_deg, max_halvings
};

// Returns the moves: accepted whole, halved, refused.
MoveStats fit_boundary_to_target(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest,
                                 const BoundaryFitOptions& options);

}  // namespace advol
