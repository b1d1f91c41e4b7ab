#pragma once
// Raises the worst tets left at the end of a run. The smoother lowers a star's energy, a sum over its
// tets, so a star whose other tets gain can keep one bad tet; here each vertex of a tet under the
// floors moves where the worst tet of its star is best (max-min). Measured at l = 2%: the few tets
// left under scaled Jacobian 0.2 (angel1: 3 of 32,710) have 1-2 faces on M's boundary and sit where
// T is curved or creased, so their vertices are mostly on T.
//
// The search is a compass search: from the vertex, steps along 14 directions (axes and cube
// diagonals; in the tangent plane for a vertex on M's boundary, whose candidates are then put back
// onto T), the best improving one taken, the step halved when none improves. A boundary vertex's move
// must keep every face of its umbrella within `max_face_distance` of T (so a vertex on a crease of T
// does not slide off it and let a face cut the crease). A boundary vertex farther than that from T
// (frozen short of it) moves in its tangent plane, not onto T, and may not get farther from T or
// cross it. Every move goes through the move guard.
#include <vector>

#include "core/advance/boundary_projection.h"
#include "core/advance/move_guard.h"
#include "core/interfaces/target_queries.h"
#include "core/mesh/tet_mesh.h"

namespace advol {

struct WorstTetRelaxation {
  BoundaryProjection floors;     // min_scaled_jacobian and min_dihedral_deg: what "under the floors" means
  double max_face_distance = 0;  // absolute; umbrella faces of a moved boundary vertex stay this near T
  int rounds = 3;                // passes over the tets still under the floors
  int halvings = 5;              // step sizes: 0.3 x the vertex's mean edge length, then halved this often
};

struct WorstTetRelaxationStats {
  long long tets_under_floors_before = 0, tets_under_floors_after = 0;
  long long moves = 0;
};

WorstTetRelaxationStats relax_worst_tets(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest,
                                         const WorstTetRelaxation& options);
// The same, over the given tets only (their vertices still move within their whole stars).
WorstTetRelaxationStats relax_worst_tets_among(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest,
                                               const std::vector<int>& tets, const WorstTetRelaxation& options);
// Every tet that shares a vertex with one of `tets`, in slot order: the neighbourhood a relaxation of
// those tets' vertices changes.
std::vector<int> tets_touching(const TetMesh& mesh, const std::vector<int>& tets);
// Tet t's shape against the floors: 1 at the floors, below 1 under one of them (the worse one).
double tet_floor_score(const TetMesh& mesh, int t, const BoundaryProjection& floors);
// The live ones of `tets` under the floors, in the given order.
std::vector<int> tets_under_floors(const TetMesh& mesh, const BoundaryProjection& floors, const std::vector<int>& tets);

}  // namespace advol
