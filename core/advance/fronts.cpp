#include "core/advance/fronts.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>

#include "core/ops/edge_sizing.h"

namespace advol {

Vec3 boundary_vertex_normal(const TetMesh& mesh, const BoundaryIndex& boundary, int v) {
  Vec3 n = Vec3::Zero();
  for (const int* f = boundary.umbrella_begin(v); f != boundary.umbrella_end(v); ++f) {
    const Tri& t = boundary.face(*f);
    const Vec3& a = mesh.positions[t[0]];
    n += (mesh.positions[t[1]] - a).cross(mesh.positions[t[2]] - a);  // |n| = 2 * area
  }
  const double len = n.norm();
  return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

Vec3 advance_direction(const TetMesh& mesh, const BoundaryIndex& boundary, const ClosestPointQuery& closest, int v,
                       double stalled_iterations, int toward_target_after) {
  if (toward_target_after > 0 && stalled_iterations >= toward_target_after) {
    const ClosestPoint c = closest.closest(mesh.positions[v]);
    if (c.distance > 0) return (c.point - mesh.positions[v]) / c.distance;
  }
  return boundary_vertex_normal(mesh, boundary, v);
}

std::optional<Vec3> reflex_crease_destination(const Vec3& p, const SurfaceFeatures& features, const CreaseQuery& reflex,
                                              double reach, double depth) {
  // |inward| = 1 / cos(half the angle between the faces' normals): sqrt 2 at a 90-degree crease, 4
  // where the empty wedge between the faces is 29 degrees wide. Narrower, and the point at depth d
  // below both faces lies more than 4 d beyond the crease, too far to be where M should turn: no snap.
  constexpr double kMaxInward = 4.0;
  Vec3 c;
  int crease = -1;
  if (!reflex.nearest(p, reach, &c, &crease)) return std::nullopt;
  const Vec3& w = features.inward[crease];
  if (!(w.norm() <= kMaxInward)) return std::nullopt;
  return c + depth * w;
}

std::vector<VertexActivity> classify_activity(const TetMesh& mesh, const BoundaryIndex& boundary,
                                              const TargetQueries& target, const ActivityOptions& options,
                                              ActivityMemo* memo) {
  std::vector<VertexActivity> activity(mesh.num_vertices());
  const auto& verts = boundary.boundary_vertices();
  // Where the local target length is shorter (vertex attribute "size_scale"), so is d: a vertex a
  // whole small tet away from T is not "at" T.
  const EdgeSizing local(1.0, mesh);
  // What each vertex asked, for the memo (NaN distance, zero normal: not asked).
  std::vector<double> exact_of(verts.size(), std::numeric_limits<double>::quiet_NaN());
  std::vector<ActivityMemo::Ray> ray_of(verts.size(), ActivityMemo::Ray{Vec3::Zero(), RayHit{}});
  // Each vertex is independent: queries run in parallel, results land in fixed slots (deterministic).
  tbb::parallel_for(size_t(0), verts.size(), [&](size_t k) {
    const int v = verts[k];
    const Vec3& p = mesh.positions[v];
    VertexActivity& a = activity[v];
    const double d = options.inactive_threshold * local.at_vertex(v);
    const double sampled = target.field.signed_distance(p);
    if (sampled > d + options.field_tolerance) {
      a.active = true;
      a.distance = sampled;
      return;
    }
    const double* known = memo ? memo->distances.find(p) : nullptr;
    const double exact = exact_of[k] = known ? *known : target.closest.closest(p).distance;
    if (exact > d) {
      a.active = true;
      a.distance = exact;
      return;
    }
    // Candidate for inactive: confirmed only if T is within d along the normal too.
    const Vec3 n = boundary_vertex_normal(mesh, boundary, v);
    if (n == Vec3::Zero()) return;
    const ActivityMemo::Ray* cast = memo ? memo->rays.find(p) : nullptr;
    ray_of[k] = cast && cast->normal == n
                    ? *cast
                    : ActivityMemo::Ray{n, target.rays.first_hit(p, n, std::numeric_limits<double>::infinity())};
    const RayHit& hit = ray_of[k].hit;
    if (hit.hit && hit.distance > d) {
      a.active = true;
      a.by_ray = true;
      a.distance = hit.distance;
    }
  });
  if (memo) {
    for (size_t k = 0; k < verts.size(); ++k) {
      const Vec3& p = mesh.positions[verts[k]];
      if (!std::isnan(exact_of[k])) memo->distances.keep(p, exact_of[k]);
      if (ray_of[k].normal != Vec3::Zero()) memo->rays.keep(p, ray_of[k]);
    }
    memo->distances.next_pass();
    memo->rays.next_pass();
  }
  return activity;
}

std::vector<std::vector<int>> find_fronts(const BoundaryIndex& boundary,
                                          const std::vector<VertexActivity>& activity) {
  std::vector<std::vector<int>> fronts;
  std::vector<char> seen(activity.size(), 0);
  for (int start : boundary.boundary_vertices()) {  // ascending ids
    if (!activity[start].active || seen[start]) continue;
    std::vector<int> front{start};
    seen[start] = 1;
    for (size_t k = 0; k < front.size(); ++k)
      for (int u : boundary.boundary_neighbours(front[k]))
        if (activity[u].active && !seen[u]) { seen[u] = 1; front.push_back(u); }
    fronts.push_back(std::move(front));
  }
  return fronts;
}

}  // namespace advol
