#include "core/advance/boundary_projection.h"

#include <algorithm>
#include <vector>

#include "core/quality/tet_quality.h"

namespace advol {
namespace {

// The star's worst tet with v at p (the other vertices where they are): scaled Jacobian and dihedral.
struct StarWorst {
  double scaled_jacobian = 1, dihedral_deg = 180;
};

StarWorst star_worst(const TetMesh& mesh, int v, const Vec3& p, const std::vector<int>& star, bool dihedrals) {
  StarWorst worst;
  for (int t : star) {
    Vec3 x[4];
    for (int k = 0; k < 4; ++k) x[k] = mesh.tets[t][k] == v ? p : mesh.positions[mesh.tets[t][k]];
    worst.scaled_jacobian = std::min(worst.scaled_jacobian, tet_scaled_jacobian(x[0], x[1], x[2], x[3]));
    if (dihedrals)
      for (double a : tet_dihedral_angles_deg(x[0], x[1], x[2], x[3])) worst.dihedral_deg = std::min(worst.dihedral_deg, a);
  }
  return worst;
}

// Moves v toward p, halving, while its star keeps the floor; records the outcome.
void move_keeping_quality(TetMesh& mesh, MoveGuard& guard, int v, const Vec3& p, const BoundaryProjection& o,
                          MoveStats& stats) {
  const std::vector<int> star = mesh.vertex_star(v);
  const Vec3 from = mesh.positions[v];
  const bool dihedrals = o.min_dihedral_deg > 0;
  const StarWorst now = star_worst(mesh, v, from, star, dihedrals);
  const double sj_floor = std::min(o.min_scaled_jacobian, now.scaled_jacobian);
  const double dihedral_floor = std::min(o.min_dihedral_deg, now.dihedral_deg);
  double fraction = 1;
  for (int k = 0; k <= o.max_halvings; ++k, fraction *= 0.5) {
    const Vec3 q = from + fraction * (p - from);
    if (q == from) break;
    const StarWorst at_q = star_worst(mesh, v, q, star, dihedrals);  // the cheap test first
    if (at_q.scaled_jacobian < sj_floor || (dihedrals && at_q.dihedral_deg < dihedral_floor)) continue;
    if (guard.place(v, q, TargetCheck::kNone)) {
      ++(k == 0 ? stats.accepted : stats.bisected);
      return;
    }
  }
  ++stats.undone;
}

void move_to(TetMesh& mesh, MoveGuard& guard, int v, const Vec3& p, const BoundaryProjection& o, MoveStats& stats) {
  if (o.min_scaled_jacobian > 0 || o.min_dihedral_deg > 0) move_keeping_quality(mesh, guard, v, p, o, stats);
  else guard.move(v, p, TargetCheck::kNone, stats);
}

}  // namespace

MoveStats project_boundary_onto_target(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest,
                                       const BoundaryProjection& o) {
  MoveStats stats;
  const std::vector<int> verts = guard.boundary().boundary_vertices();
  for (int v : verts) {
    const ClosestPoint c = closest.closest(mesh.positions[v]);
    if (c.distance <= o.min_distance && o.min_distance > 0) continue;
    if (c.distance > o.max_distance) continue;
    move_to(mesh, guard, v, c.point, o, stats);
  }
  return stats;
}

void project_vertex_onto_target(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest, int v,
                                const BoundaryProjection& o, MoveStats& stats) {
  move_to(mesh, guard, v, closest.closest(mesh.positions[v]).point, o, stats);
}

}  // namespace advol
