#pragma once
// Moves M's boundary vertices onto their closest point of T at the end of the run (thesis 3.6), as
// far as the move guard and a quality floor allow. Crossing T by a chord is allowed: the faces are
// chords of T.
//
// Which vertices: those whose distance to T lies in (min_distance, max_distance], both times the
// vertex's local length scale ("size_scale", core/ops/edge_sizing.h) where M has one. The thesis projects
// the inactive ones (within a few d). advol can also pull the vertices the advance left frozen short
// of T (T's creases or thin parts held their umbrella back): measured at l = 2%, most stalled runs
// stop with 1-18 of them 0.3-0.8 l from T (bone 3, duck 3, femur 15), and they alone set the run's
// Hausdorff distance and its "stalled" verdict.
//
// Quality floor: no tet of the vertex's star may fall under a scaled Jacobian of min_scaled_jacobian
// or a dihedral angle of min_dihedral_deg, or, if it was under them already, under its own shape
// before the move; the full move is tried first, then half, a quarter, ... of it. Without a floor a
// projection only keeps tets positive, and one across a crease of T flattens the tets behind the
// vertex. With both floors 0 the move is the guard's own bisecting move (the thesis's projection).
#include <limits>

#include "core/advance/move_guard.h"
#include "core/interfaces/mesh_strategies.h"
#include "core/interfaces/target_queries.h"
#include "core/mesh/tet_mesh.h"

namespace advol {

struct BoundaryProjection {
  double min_distance = 0;  // absolute, exclusive: vertices this near T are not moved (0: every vertex)
  double max_distance = std::numeric_limits<double>::infinity();  // absolute, inclusive
  double min_scaled_jacobian = 0;  // star quality floors (see above); 0: none
  double min_dihedral_deg = 0;
  int max_halvings = 5;
};

MoveStats project_boundary_onto_target(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest,
                                       const BoundaryProjection& options);

// What the floors look at in one tet: its scaled Jacobian and smallest dihedral angle (the angle
// only when there is a dihedral floor; 180 otherwise).
struct FloorShape {
  double scaled_jacobian = 1, min_dihedral_deg = 180;
};

// Tet t's FloorShape with vertex v at p (v = -1, or v not in t: the tet as it is).
FloorShape floor_shape(const TetMesh& mesh, int t, int v, const Vec3& p, const BoundaryProjection& floors);

// The floor rule: `after` is under neither floor, or no worse than `before` where `before` was under
// it already. With a default (perfect) `before` the floors are absolute.
bool keeps_floor(const FloorShape& before, const FloorShape& after, const BoundaryProjection& floors);

// Moves v toward p, halving up to floors.max_halvings times, where every tet of its star keeps the
// floor rule and the guard accepts the position (with `check` against T); records the outcome. With
// both floors 0 it is the guard's own bisecting move.
MoveOutcome move_keeping_floor(TetMesh& mesh, MoveGuard& guard, int v, const Vec3& p, const BoundaryProjection& floors,
                               TargetCheck check, MoveStats& stats);

}  // namespace advol
