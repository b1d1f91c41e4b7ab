#pragma once
// The last step of a run: M's boundary vertices move off T along their normals so that M's faces
// straddle T instead of lying under it as chords.
//
// Why: with every vertex on T, a face over a curved part of T is a chord that strays from T by its
// sagitta s (l^2 / 8R), all of it on one side, and so does every face around a convex or concave
// vertex. A vertex moved out by half the mean stray of its faces' middles leaves its faces crossing T:
// measured on bone and duck at l = 2% (a prototype without the guard), the mean distance between M's
// boundary and T falls by a third and the largest middle-of-face distance by a sixth. The vertices
// end up to s/2 from T instead of on it.
//
// Each vertex's offset is computed from the boundary as it is before any of them moves (so the order
// does not matter), capped at max_offset times the vertex's local length scale, and applied with the
// floor rule of boundary_projection.h (halved where the floors or the guard refuse; T itself is not a
// wall here: the faces are meant to cross it).
#include "core/advance/boundary_projection.h"
#include "core/advance/move_guard.h"
#include "core/interfaces/target_queries.h"
#include "core/mesh/tet_mesh.h"

namespace advol {

struct BoundaryFitOptions {
  double share = 0.5;       // of the mean stray of the umbrella's face middles, along the vertex normal
  double max_offset = 0;    // absolute cap on a vertex's offset (times its local length scale)
  BoundaryProjection floors;  // min_scaled_jacobian, min_dihedral_deg, max_halvings
};

// Returns the moves: accepted whole, halved, refused.
MoveStats fit_boundary_to_target(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest,
                                 const BoundaryFitOptions& options);

}  // namespace advol
