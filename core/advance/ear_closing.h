#pragma once
// Where two fronts of M meet inside T they fold M's boundary into a narrow crease: measured on bird
// (l = 2%), 17 of the 22 vertices left away from T face another part of M's boundary across a gap of
// 0.1-0.3 l, 4-18 rings away along the boundary, with opposite normals. The guard keeps the two
// sides from crossing, so neither can advance, and the crease stays in the output as a crack.
//
// Ear closing fills such a crease from its bottom: a boundary edge xy whose two boundary faces
// (x, y, p) and (y, x, q) enclose an exterior angle below max_angle_deg gets the tet xypq, which
// turns both faces into interior ones and exposes xpq and ypq; the crease's next edge then becomes
// the bottom, and repeated passes zip it shut (the advancing-front mesher's ear rule). A tet is
// added only if it is positively oriented (exact), its scaled Jacobian is at least
// min_scaled_jacobian, pq is not an edge of M yet (the boundary stays a manifold), and its two new
// faces intersect neither the rest of M's boundary nor T (exact, through the move guard). Positive
// tets plus an embedded boundary keep M a valid embedding, as every guarded move does.
#include "core/advance/move_guard.h"
#include "core/mesh/tet_mesh.h"

namespace advol {

struct EarClosing {
  double max_angle_deg = 0;  // exterior angle at the edge; 0: off
  double min_scaled_jacobian = 0.1;
  int max_passes = 8;  // each pass closes ears that do not touch each other, then re-indexes the boundary
};

struct EarClosingStats {
  long long candidates = 0;  // concave boundary edges under the angle (summed over passes)
  long long closed = 0;
  // Why the others were left (first failing test; ears skipped for touching an ear closed in the
  // same pass are not counted: they are tried again in the next pass).
  long long refused_shape = 0;     // not positive, or under min_scaled_jacobian
  long long refused_topology = 0;  // pq is an edge of M already
  long long refused_boundary = 0;  // a new face would cut M's boundary
  long long refused_target = 0;    // a new face would cut T
};

// Rebuilds the guard's boundary index after each pass that closed an ear.
EarClosingStats close_boundary_ears(TetMesh& mesh, MoveGuard& guard, const EarClosing& options);

}  // namespace advol
