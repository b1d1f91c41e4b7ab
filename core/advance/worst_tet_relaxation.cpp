#include "core/advance/worst_tet_relaxation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include "core/advance/fronts.h"
#include "core/ops/local_topology.h"

namespace advol {
namespace {

// A tet's shape against the floors: 1 at the floors, below 1 under one of them.
double floor_score(const FloorShape& s, const BoundaryProjection& floors) {
  double score = std::numeric_limits<double>::infinity();
  if (floors.min_scaled_jacobian > 0) score = std::min(score, s.scaled_jacobian / floors.min_scaled_jacobian);
  if (floors.min_dihedral_deg > 0) score = std::min(score, s.min_dihedral_deg / floors.min_dihedral_deg);
  return score;
}

double tet_score(const TetMesh& mesh, int t, int v, const Vec3& p, const BoundaryProjection& floors) {
  return floor_score(floor_shape(mesh, t, v, p, floors), floors);
}

double star_score(const TetMesh& mesh, const std::vector<int>& star, int v, const Vec3& p, const BoundaryProjection& floors) {
  double worst = std::numeric_limits<double>::infinity();
  for (int t : star) worst = std::min(worst, tet_score(mesh, t, v, p, floors));
  return worst;
}

// Unit search directions: the 6 axes and 8 cube diagonals, or 8 directions in the plane normal to `n`.
std::vector<Vec3> search_directions(const Vec3* n) {
  std::vector<Vec3> dirs;
  if (!n) {
    for (int k = 0; k < 3; ++k)
      for (double s : {-1.0, 1.0}) dirs.push_back(s * Vec3::Unit(k));
    for (double x : {-1.0, 1.0})
      for (double y : {-1.0, 1.0})
        for (double z : {-1.0, 1.0}) dirs.push_back(Vec3(x, y, z).normalized());
    return dirs;
  }
  const Vec3 a = std::abs(n->x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 t1 = n->cross(a).normalized(), t2 = n->cross(t1);
  for (int k = 0; k < 8; ++k) {
    const double angle = k * M_PI / 4;
    dirs.push_back(std::cos(angle) * t1 + std::sin(angle) * t2);
  }
  return dirs;
}

// Whether every face of v's umbrella, with v at p, has its centroid within `distance` of T.
bool umbrella_stays_near_target(const TetMesh& mesh, const BoundaryIndex& boundary, const ClosestPointQuery& closest,
                                int v, const Vec3& p, double distance) {
  for (const int* f = boundary.umbrella_begin(v); f != boundary.umbrella_end(v); ++f) {
    Vec3 centroid = Vec3::Zero();
    for (int u : boundary.face(*f)) centroid += (u == v ? p : mesh.positions[u]) / 3.0;
    if (closest.closest(centroid).distance > distance) return false;
  }
  return true;
}

// Compass search for v's position of best worst tet; returns whether v moved.
bool relax_vertex(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest, int v,
                  const WorstTetRelaxation& o) {
  const BoundaryIndex& boundary = guard.boundary();
  const bool on_boundary = boundary.is_boundary_vertex(v);
  // A boundary vertex left away from T (frozen short of it) moves in its tangent plane without being
  // put onto T (it would jump there), and may not get farther from T or cross it.
  const double away = on_boundary ? closest.closest(mesh.positions[v]).distance : 0.0;
  const bool on_target = on_boundary && away <= o.max_face_distance;
  const std::vector<int> star = mesh.vertex_star(v);
  double h = 0.3 * mean_star_edge_length(mesh, star, v);
  if (!(h > 0)) return false;
  double best = star_score(mesh, star, v, mesh.positions[v], o.floors);
  bool moved = false;
  for (int k = 0; k <= o.halvings && best < 1;) {
    const Vec3 x = mesh.positions[v];
    const Vec3 n = on_boundary ? boundary_vertex_normal(mesh, boundary, v) : Vec3::Zero();
    Vec3 best_p = x;
    double best_score = best;
    for (const Vec3& d : search_directions(on_boundary ? &n : nullptr)) {
      Vec3 p = x + h * d;
      if (on_target) p = closest.closest(p).point;
      const double score = star_score(mesh, star, v, p, o.floors);
      if (score <= best_score) continue;
      if (on_target && !umbrella_stays_near_target(mesh, boundary, closest, v, p, o.max_face_distance)) continue;
      if (on_boundary && !on_target && closest.closest(p).distance > away) continue;
      if (!guard.position_is_valid(v, p, on_target ? TargetCheck::kNone : TargetCheck::kNoCrossing)) continue;
      best_p = p;
      best_score = score;
    }
    if (best_p == x) { h *= 0.5; ++k; continue; }
    guard.place(v, best_p, on_target ? TargetCheck::kNone : TargetCheck::kNoCrossing);
    best = best_score;
    moved = true;
  }
  return moved;
}

}  // namespace

double tet_floor_score(const TetMesh& mesh, int t, const BoundaryProjection& floors) {
  return tet_score(mesh, t, -1, Vec3::Zero(), floors);
}

std::vector<int> tets_under_floors(const TetMesh& mesh, const BoundaryProjection& floors, const std::vector<int>& tets) {
  std::vector<int> out;
  for (int t : tets)
    if (mesh.alive(t) && tet_floor_score(mesh, t, floors) < 1) out.push_back(t);
  return out;
}

WorstTetRelaxationStats relax_worst_tets_among(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest,
                                               const std::vector<int>& tets, const WorstTetRelaxation& o) {
  WorstTetRelaxationStats stats;
  std::vector<int> bad = tets_under_floors(mesh, o.floors, tets);
  stats.tets_under_floors_before = static_cast<long long>(bad.size());
  for (int round = 0; round < o.rounds && !bad.empty(); ++round) {
    long long moved = 0;
    for (int t : bad)
      for (int v : mesh.tets[t]) moved += relax_vertex(mesh, guard, closest, v, o);
    stats.moves += moved;
    bad = tets_under_floors(mesh, o.floors, tets);
    if (moved == 0) break;
  }
  stats.tets_under_floors_after = static_cast<long long>(bad.size());
  return stats;
}

std::vector<int> tets_touching(const TetMesh& mesh, const std::vector<int>& tets) {
  std::set<int> out;
  for (int t : tets)
    for (int u : mesh.tets[t])
      for (int s : mesh.vertex_star(u)) out.insert(s);
  return {out.begin(), out.end()};
}

WorstTetRelaxationStats relax_worst_tets(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest,
                                         const WorstTetRelaxation& o) {
  return relax_worst_tets_among(mesh, guard, closest, mesh.live_tets(), o);
}

}  // namespace advol
