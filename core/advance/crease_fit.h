#pragma once
// Puts M's boundary on T's sharp features at the end of a run (core/mesh/surface_features.h). Why:
// chords of M's boundary cut across T's creases and corners, which set the Hausdorff distance of
// every CAD-like model; measured at l = 2% of the diagonal before this stage, T's crease points lay
// 0.42-0.44% of the diagonal from M on average on chamfer and fandisk (the smooth parts 0.02-0.04%),
// and their Hausdorff distances were 1.39% and 1.19%.
//
// Three steps, each only where M cuts the feature off (the feature point is farther than min_gap from
// the umbrella of the vertex that would go there; elsewhere M passes near it already and a move
// would cost quality for nothing):
// 1. each corner of T takes the nearest boundary vertex of M within corner_reach;
// 2. every other boundary vertex within crease_reach of a crease moves onto its nearest crease
//    point, nearest first;
// 3. for up to split_rounds rounds, boundary edges whose middle is farther than split_distance from
//    T (chords across a crease) and within crease_reach of a crease are split at the crease point
//    nearest their middle (core/advance/boundary_edge_splits.h).
// Every move and split keeps the floors (scaled Jacobian and dihedral angle of each tet, or no worse
// than it was; core/advance/boundary_projection.h) and the guard's checks; a refused move is halved
// up to floors.max_halvings times. Lengths are multiples of l times the vertex's local scale.
#include "core/advance/boundary_projection.h"
#include "core/advance/move_guard.h"
#include "core/interfaces/target_queries.h"
#include "core/mesh/surface_features.h"
#include "core/mesh/tet_mesh.h"

namespace advol {

struct CreaseFitOptions {
  BoundaryProjection floors;
  double edge_length = 0;      // l, absolute
  double corner_reach = 1.0;   // x l
  double crease_reach = 1.0;   // x l
  double min_gap = 0.1;        // x l
  double split_distance = 0.05;  // x l
  int split_rounds = 3;
};

struct CreaseFitStats {
  MoveStats corners, creases;
  long long splits = 0;
};

// Leaves M compacted and the guard rebuilt.
CreaseFitStats fit_creases(TetMesh& mesh, MoveGuard& guard, const TriMesh& target, const ClosestPointQuery& closest,
                           const SurfaceFeatures& features, const CreaseQuery& creases, const CreaseFitOptions& options);

}  // namespace advol
