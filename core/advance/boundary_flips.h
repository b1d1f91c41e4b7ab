#pragma once
// Flips M's boundary edges toward a Delaunay triangulation of M's boundary, judged by the tets. Why:
// the quality flips never touch a boundary face, and the advance leaves M's boundary with its own
// triangulation: on table8's output (l = 2%, session 34) 12.9% of the boundary vertices have valence
// 4 and 8.4% valence 8 or more, 12% of the boundary triangles have an angle above 100 degrees and 5.4%
// of the boundary edges are not Delaunay (the two angles opposite them sum to more than 180 degrees);
// a tet standing on such a triangle cannot be well shaped, however its apex moves.
//
// A boundary edge ab with boundary faces (a, b, c) and (b, a, d) is removed by an edge removal
// (core/ops/flips.h): its open ring of tets becomes the best triangulation of its link polygon
// closed by the new boundary edge cd (core/ops/ring_triangulation.h), and (a, b, c), (b, a, d) become
// (a, d, c) and (b, c, d). It is accepted only if the angles opposite ab sum to more than
// min_angle_sum_deg, the faces' normals differ by at most max_normal_angle_deg (a crease of M is
// never flipped: the chord cd would cut it off), the new tets' worst mean ratio beats the old ones'
// by min_gain or reaches accept_mean_ratio, the new faces' centroids are within max_face_distance of
// T or no farther than the old faces' (the needle collapse's rule, core/advance/boundary_needles.h),
// and the new faces keep M's boundary free of self-intersections and, with avoid_target, clear of T
// (the move guard's exact tests). No vertex moves.
//
// Deterministic: candidates by (angle sum, descending; then ids); each is judged on the boundary as
// the flips before it left it (the guard's index is rebuilt lazily, core/advance/lazy_index_rebuild.h).
#include "core/advance/boundary_edit_stats.h"
#include "core/advance/move_guard.h"
#include "core/interfaces/target_queries.h"
#include "core/mesh/tet_mesh.h"

namespace advol {

struct BoundaryFlipOptions {
  double max_normal_angle_deg = 0;  // 0: off
  double min_angle_sum_deg = 180;   // the Delaunay criterion on M's boundary
  double max_face_distance = 0;     // absolute
  double min_gain = 1e-3;           // of the worst mean ratio
  // A flip whose new tets' worst mean ratio is at least this is accepted without a gain (0: never).
  // Why: a flip that brings M's boundary nearer to Delaunay gives the smoothing that follows better
  // faces to stand on, even where the tets around it do not gain at once (session 34, all 35 models
  // at l = 2%, 30 degrees, flips in the loop and the final rounds: mean SJ median 0.7194 without
  // flips, 0.7285 with gains only, 0.7329 with 0.3, 0.7350 with 0.4 (one retry), 0.7256 with 0.2
  // (three retries)).
  double accept_mean_ratio = 0;
  // The new faces must not cross T (exact, the guard's test; touching counts). The loop needs it:
  // where ab is a valley of M the flip adds the tet abcd to M, and a chord cd through T's wall lets
  // the front out of T (session 34, l = 1%: blade and sphinx filled 12x and 2.5x T's volume without
  // it). Off in the final rounds, whose vertices lie on T (every new face would touch it).
  bool avoid_target = false;
};

using BoundaryFlipStats = BoundaryEditStats;

BoundaryFlipStats flip_boundary_edges(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& target,
                                      const BoundaryFlipOptions& options);

}  // namespace advol
