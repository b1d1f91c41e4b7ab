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
//
// Where the crease is folded nearly shut the ear tet is too flat to keep: measured on table4's
// output (l = 2%), 34 of the 57 ears left open had a scaled Jacobian under 0.1, at a median exterior
// angle of 1.6 degrees (the two faces lie almost on top of each other). There the fold is merged
// instead (if merge_min_scaled_jacobian > 0): p and q become one vertex, which glues the two faces
// into one interior face, as if the ear tet were added and its edge pq collapsed, which is how it is
// done (core/ops/edge_collapse.h: link condition on the closed complex, exact orientation of every
// new tet). The vertex kept is the one whose new tets are better; they must all reach
// merge_min_scaled_jacobian, the merged vertex's new boundary faces must cut neither the rest of M's
// boundary nor T, and p and q may be at most |xy| apart (a merge moves the faces of the vertex removed
// by that much).
//
// Where pq is an edge of M the ear tet would usually leave pq with four boundary faces, and the ear
// is refused; but where x's whole umbrella is the ear's two faces and (x, p, q), a pit (x at the
// bottom of a three-sided dent of M's boundary, left where fronts meet), the ear tet's new face
// (x, q, p) is that third face turned over, so with fill_pits the tet covers all three and x goes
// inside M; only (y, p, q) is exposed (none if y is a pit too: the tet fills a closed void). Measured
// at the loop's end on the four models whose first attempt stalls at l = 2% (buste, hand_olivier,
// table4_2, table8) 1-3 such pits were left each (devil at 3%: about 20), each refused at its three
// edges; filling them, all 35 models converge on their first attempt at 2% (README, row 21).
#include "core/advance/move_guard.h"
#include "core/mesh/tet_mesh.h"

namespace advol {

struct EarClosing {
  double max_angle_deg = 0;  // exterior angle at the edge; 0: off
  double min_scaled_jacobian = 0.1;
  double merge_min_scaled_jacobian = 0;  // flat ears: merge p and q if the new tets reach this; 0: off
  bool fill_pits = false;  // ears whose tet would cover a third boundary face too (see above)
  int max_passes = 8;  // each pass closes ears that do not touch each other, then re-indexes the boundary
};

struct EarClosingStats {
  long long candidates = 0;  // concave boundary edges under the angle (summed over passes)
  long long closed = 0;
  long long pits = 0;    // of those closed, ears whose tet covered a pit's third face (or two: a void)
  long long merged = 0;  // flat ears whose fold was merged instead (not counted as refused_shape)
  // Why the others were left (first failing test; ears skipped for touching an ear closed in the
  // same pass are not counted: they are tried again in the next pass).
  long long refused_shape = 0;     // not positive, or under min_scaled_jacobian, and not merged
  long long refused_topology = 0;  // pq is an edge of M already
  long long refused_boundary = 0;  // a new face would cut M's boundary
  long long refused_target = 0;    // a new face would cut T
};

// Rebuilds the guard's boundary index after each pass that closed an ear.
EarClosingStats close_boundary_ears(TetMesh& mesh, MoveGuard& guard, const EarClosing& options);

}  // namespace advol
