#include "core/advance/boundary_projection.h"

#include <algorithm>
#include <vector>

#include "core/ops/edge_sizing.h"
#include "core/quality/tet_quality.h"

namespace advol {

FloorShape floor_shape(const TetMesh& mesh, int t, int v, const Vec3& p, const BoundaryProjection& floors) {
  Vec3 x[4];
  for (int k = 0; k < 4; ++k) x[k] = mesh.tets[t][k] == v ? p : mesh.positions[mesh.tets[t][k]];
  FloorShape shape;
  shape.scaled_jacobian = tet_scaled_jacobian(x[0], x[1], x[2], x[3]);
  if (floors.min_dihedral_deg > 0)
    shape.min_dihedral_deg = std::min(shape.min_dihedral_deg, tet_min_dihedral_deg(x[0], x[1], x[2], x[3]));
  return shape;
}

bool keeps_floor(const FloorShape& before, const FloorShape& after, const BoundaryProjection& floors) {
  return after.scaled_jacobian >= std::min(floors.min_scaled_jacobian, before.scaled_jacobian) &&
         after.min_dihedral_deg >= std::min(floors.min_dihedral_deg, before.min_dihedral_deg);
}

MoveOutcome move_keeping_floor(TetMesh& mesh, MoveGuard& guard, int v, const Vec3& p, const BoundaryProjection& o,
                               TargetCheck check, MoveStats& stats) {
  if (!(o.min_scaled_jacobian > 0 || o.min_dihedral_deg > 0)) return guard.move(v, p, check, stats);
  const std::vector<int> star = mesh.vertex_star(v);
  const Vec3 from = mesh.positions[v];
  std::vector<FloorShape> now(star.size());
  for (size_t i = 0; i < star.size(); ++i) now[i] = floor_shape(mesh, star[i], -1, from, o);
  auto star_keeps_floor = [&](const Vec3& q) {
    for (size_t i = 0; i < star.size(); ++i)
      if (!keeps_floor(now[i], floor_shape(mesh, star[i], v, q, o), o)) return false;
    return true;
  };
  double fraction = 1;
  for (int k = 0; k <= o.max_halvings; ++k, fraction *= 0.5) {
    const Vec3 q = from + fraction * (p - from);
    if (q == from) break;
    if (!star_keeps_floor(q)) continue;  // the cheap test first
    if (guard.place(v, q, check)) {
      ++(k == 0 ? stats.accepted : stats.bisected);
      return k == 0 ? MoveOutcome::kAccepted : MoveOutcome::kBisected;
    }
  }
  ++stats.undone;
  return MoveOutcome::kUndone;
}

MoveStats project_boundary_onto_target(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest,
                                       const BoundaryProjection& o) {
  MoveStats stats;
  const std::vector<int> verts = guard.boundary().boundary_vertices();
  const EdgeSizing local(1.0, mesh);
  for (int v : verts) {
    const ClosestPoint c = closest.closest(mesh.positions[v]);
    const double s = local.at_vertex(v);
    if (o.min_distance > 0 && c.distance <= s * o.min_distance) continue;
    if (c.distance > s * o.max_distance) continue;
    move_keeping_floor(mesh, guard, v, c.point, o, TargetCheck::kNone, stats);
  }
  return stats;
}

}  // namespace advol
