#pragma once
// The last resort for a boundary vertex the advance, the pulls and the relaxation all left short of
// T: merge it into a boundary neighbour that is on T (a half-edge collapse, core/ops/edge_collapse.h).
// Measured at l = 2% on session 16's default: 7 of the 8 stalled runs end with 1-3 such vertices
// (fandisk, horse, table4 one each, 0.31-0.55 l from T), tips with umbrellas of 3 or 4 faces beside
// a crease of T, where moving the vertex onto T would invert a tet of its star.
//
// Candidates: the neighbours on T whose collapse keeps M a manifold with positive tets, whose new
// boundary faces keep their centroids within the relaxation's max_face_distance of T (the run's
// chord distance) and keep M's boundary embedded (the move guard's replacement check); best first by
// their worst new tet. Each is applied, the tets around relaxed (core/advance/worst_tet_relaxation.h),
// and kept only if every tet touching the relaxed ones keeps the floors, or no worse than the worst
// tet around the straggler was; otherwise the mesh is put back and the next is tried.
#include "core/advance/move_guard.h"
#include "core/advance/worst_tet_relaxation.h"
#include "core/interfaces/target_queries.h"
#include "core/mesh/tet_mesh.h"

namespace advol {

struct StragglerCollapse {
  double reach = 0;                // absolute: boundary vertices farther than this from T are stragglers,
                                   // and only neighbours this near T may take them in
  WorstTetRelaxation relaxation;   // its floors and max_face_distance are the collapse's too
};

struct StragglerCollapseStats {
  long long stragglers = 0;  // boundary vertices farther than reach from T when the stage began
  long long collapsed = 0;
  long long refused_topology = 0;      // no neighbour on T whose collapse keeps M a manifold with positive tets
  long long refused_distance = 0;      // ... and whose new faces stay near T
  long long refused_intersection = 0;  // ... and keep M's boundary embedded
  long long refused_quality = 0;       // ... and leaves the tets around it above the floors once relaxed
};

// Rebuilds the guard after each change; leaves the collapsed vertices without tets (compact after).
StragglerCollapseStats collapse_stragglers(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest,
                                           const StragglerCollapse& options);

}  // namespace advol
