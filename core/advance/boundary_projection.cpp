#include "core/advance/boundary_projection.h"

#include <algorithm>
#include <vector>

#include "core/quality/tet_quality.h"

namespace advol {
namespace {

// Scaled Jacobian and smallest dihedral angle of each tet of v's star with v at p.
struct TetShape {
  double scaled_jacobian = 1, dihedral_deg = 180;
};

std::vector<TetShape> star_shapes(const TetMesh& mesh, int v, const Vec3& p, const std::vector<int>& star, bool dihedrals) {
  std::vector<TetShape> shapes(star.size());
  for (size_t i = 0; i < star.size(); ++i) {
    Vec3 x[4];
    for (int k = 0; k < 4; ++k) x[k] = mesh.tets[star[i]][k] == v ? p : mesh.positions[mesh.tets[star[i]][k]];
    shapes[i].scaled_jacobian = tet_scaled_jacobian(x[0], x[1], x[2], x[3]);
    if (dihedrals)
      for (double a : tet_dihedral_angles_deg(x[0], x[1], x[2], x[3])) shapes[i].dihedral_deg = std::min(shapes[i].dihedral_deg, a);
  }
  return shapes;
}

// Moves v toward p, halving, while no tet of its star falls under the floors, or under its own shape
// where it was under them already; records the outcome.
void move_keeping_quality(TetMesh& mesh, MoveGuard& guard, int v, const Vec3& p, const BoundaryProjection& o,
                          MoveStats& stats) {
  const std::vector<int> star = mesh.vertex_star(v);
  const Vec3 from = mesh.positions[v];
  const bool dihedrals = o.min_dihedral_deg > 0;
  const std::vector<TetShape> now = star_shapes(mesh, v, from, star, dihedrals);
  auto keeps_floor = [&](const std::vector<TetShape>& at) {
    for (size_t i = 0; i < at.size(); ++i) {
      if (at[i].scaled_jacobian < std::min(o.min_scaled_jacobian, now[i].scaled_jacobian)) return false;
      if (dihedrals && at[i].dihedral_deg < std::min(o.min_dihedral_deg, now[i].dihedral_deg)) return false;
    }
    return true;
  };
  double fraction = 1;
  for (int k = 0; k <= o.max_halvings; ++k, fraction *= 0.5) {
    const Vec3 q = from + fraction * (p - from);
    if (q == from) break;
    if (!keeps_floor(star_shapes(mesh, v, q, star, dihedrals))) continue;  // the cheap test first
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
