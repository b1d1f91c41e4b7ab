#pragma once
// Which boundary vertices of M still move (active), how far they may go, and the fronts they form.
#include <optional>
#include <vector>

#include "core/advance/boundary_index.h"
#include "core/geometry/position_memo.h"
#include "core/interfaces/target_queries.h"
#include "core/mesh/surface_features.h"
#include "core/mesh/tet_mesh.h"

namespace advol {

struct ActivityOptions {
  double inactive_threshold = 0;  // d, absolute length (times the vertex's "size_scale" where M has one)
  double field_tolerance = 0;     // how far the sampled field may be off; below d + this, ask exactly
};

struct VertexActivity {
  bool active = false;
  bool by_ray = false;      // kept moving because the ray along the normal is still long
  double distance = 0;      // the distance that sets the speed (field, exact, or ray)
};

struct TargetQueries {
  const DistanceField& field;
  const ClosestPointQuery& closest;
  const RayCaster& rays;
};

// Area-weighted outward normal of boundary vertex v (unit; zero if the umbrella is degenerate).
Vec3 boundary_vertex_normal(const TetMesh& mesh, const BoundaryIndex& boundary, int v);

// The direction front vertex v advances in: its normal (thesis 3.3) or, once it has made no progress
// for `toward_target_after` iterations (0: never), toward its closest point of T (unit either way).
Vec3 advance_direction(const TetMesh& mesh, const BoundaryIndex& boundary, const ClosestPointQuery& closest, int v,
                       double stalled_iterations, int toward_target_after);

// Where a front vertex at p that T holds back goes when a reflex crease of T is within reach: the
// nearest crease point, offset inward to `depth` below both of its faces (SurfaceFeatures::inward).
// A chord of M's boundary from one face of a reflex crease to the other passes outside T, so until
// M has vertices along the crease the guard refuses every move of a vertex whose umbrella spans it.
// nullopt where no reflex crease is that near.
std::optional<Vec3> reflex_crease_destination(const Vec3& p, const SurfaceFeatures& features, const CreaseQuery& reflex,
                                              double reach, double depth);

// What classify_activity asked T at each boundary vertex, kept for its next call: the exact distance,
// and the ray along the normal with the normal it was cast along. Late in a run most of the
// boundary sits still at T, and these queries were 6% of a long-tailed run (horse, l = 2%).
struct ActivityMemo {
  struct Ray {
    Vec3 normal;
    RayHit hit;
  };
  PositionMemo<double> distances;
  PositionMemo<Ray> rays;
};

// Activity of every vertex (inactive for interior ones), by the thesis rule: active while D(v) > d,
// else confirmed inactive only if the ray along the normal reaches T within d. With a memo, a vertex
// where one was at the last call reuses its answers (the same queries give the same answers).
std::vector<VertexActivity> classify_activity(const TetMesh& mesh, const BoundaryIndex& boundary,
                                              const TargetQueries& target, const ActivityOptions& options,
                                              ActivityMemo* memo = nullptr);

// Connected components of active boundary vertices over boundary edges (flood fill). Each front lists
// its vertices in breadth-first order from its smallest vertex id; fronts are ordered by that id.
std::vector<std::vector<int>> find_fronts(const BoundaryIndex& boundary,
                                          const std::vector<VertexActivity>& activity);

}  // namespace advol
