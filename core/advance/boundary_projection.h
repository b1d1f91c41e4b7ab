#pragma once
// Moves M's boundary vertices onto their closest point of T at the end of the run (thesis 3.6), as
// far as the move guard and a quality floor allow. Crossing T by a chord is allowed: the faces are
// chords of T.
//
// Which vertices: those whose distance to T lies in (min_distance, max_distance]. The thesis projects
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

// The same for one boundary vertex, whatever its distance (the distance band is not applied).
void project_vertex_onto_target(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest, int v,
                                const BoundaryProjection& options, MoveStats& stats);

}  // namespace advol
