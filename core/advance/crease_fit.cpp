#include "core/advance/crease_fit.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include "core/advance/boundary_edge_splits.h"
#include "core/geometry/triangle_distance.h"
#include "core/ops/edge_sizing.h"

namespace advol {
namespace {

// Whether the feature point p is farther than the gap from every face of v's umbrella.
bool cut_off(const TetMesh& mesh, const BoundaryIndex& boundary, int v, const Vec3& p, double gap) {
  for (const int* f = boundary.umbrella_begin(v); f != boundary.umbrella_end(v); ++f) {
    const Tri& t = boundary.face(*f);
    if (point_triangle_distance_squared(p, mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]) <= gap * gap)
      return false;
  }
  return true;
}

// Step 1: returns the vertices it claimed for a corner (moved, or refused by the floors).
std::vector<char> put_corners(TetMesh& mesh, MoveGuard& guard, const TriMesh& target, const SurfaceFeatures& features,
                              const CreaseFitOptions& o, MoveStats& stats) {
  const std::vector<int> verts = guard.boundary().boundary_vertices();
  const EdgeSizing local(o.edge_length, mesh);
  std::vector<char> claimed(mesh.num_vertices(), 0);
  for (int c : features.corners) {
    const Vec3& p = target.vertices[c];
    int best = -1;
    double best2 = std::numeric_limits<double>::infinity();
    for (int v : verts) {
      const double d2 = (mesh.positions[v] - p).squaredNorm(), reach = o.corner_reach * local.at_vertex(v);
      if (!claimed[v] && d2 <= reach * reach && d2 < best2) { best2 = d2; best = v; }
    }
    if (best < 0 || !cut_off(mesh, guard.boundary(), best, p, o.min_gap * local.at_vertex(best))) continue;
    claimed[best] = 1;
    move_keeping_floor(mesh, guard, best, p, o.floors, TargetCheck::kNone, stats);
  }
  return claimed;
}

// Step 2, nearest first (ties by id).
void put_crease_vertices(TetMesh& mesh, MoveGuard& guard, const CreaseQuery& creases, const std::vector<char>& claimed,
                         const CreaseFitOptions& o, MoveStats& stats) {
  const EdgeSizing local(o.edge_length, mesh);
  struct Candidate { double distance; int v; Vec3 point; };
  std::vector<Candidate> near;
  for (int v : guard.boundary().boundary_vertices()) {
    Vec3 q;
    if (claimed[v] || !creases.nearest(mesh.positions[v], o.crease_reach * local.at_vertex(v), &q)) continue;
    if (cut_off(mesh, guard.boundary(), v, q, o.min_gap * local.at_vertex(v))) near.push_back({(q - mesh.positions[v]).norm(), v, q});
  }
  std::sort(near.begin(), near.end(), [](const Candidate& a, const Candidate& b) { return std::tie(a.distance, a.v) < std::tie(b.distance, b.v); });
  for (const Candidate& c : near) move_keeping_floor(mesh, guard, c.v, c.point, o.floors, TargetCheck::kNone, stats);
}

// Step 3: one round; returns the splits.
long long split_chords_across_creases(TetMesh& mesh, const MoveGuard& guard, const ClosestPointQuery& closest,
                                      const CreaseQuery& creases, const CreaseFitOptions& o) {
  const EdgeSizing local(o.edge_length, mesh);
  const BoundaryIndex& boundary = guard.boundary();
  std::set<std::pair<int, int>> edges;
  for (int f = 0; f < boundary.num_faces(); ++f) {
    const Tri& t = boundary.face(f);
    for (int k = 0; k < 3; ++k) edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
  }
  return split_boundary_edges(mesh, guard, edges, o.floors, [&](int a, int b) -> std::optional<Vec3> {
    const Vec3 middle = 0.5 * (mesh.positions[a] + mesh.positions[b]);
    const double s = 0.5 * (local.at_vertex(a) + local.at_vertex(b));
    // The crease test first: it prunes by distance, where T's closest point is a full search, and
    // most of the boundary is far from any crease.
    Vec3 q;
    if (!creases.nearest(middle, o.crease_reach * s, &q) || !(closest.closest(middle).distance > o.split_distance * s))
      return std::nullopt;
    return q;
  });
}

}  // namespace

CreaseFitStats fit_creases(TetMesh& mesh, MoveGuard& guard, const TriMesh& target, const ClosestPointQuery& closest,
                           const SurfaceFeatures& features, const CreaseQuery& creases, const CreaseFitOptions& o) {
  CreaseFitStats stats;
  if (features.empty()) return stats;
  const std::vector<char> claimed = put_corners(mesh, guard, target, features, o, stats.corners);
  put_crease_vertices(mesh, guard, creases, claimed, o, stats.creases);
  for (int round = 0; round < o.split_rounds; ++round) {
    const long long splits = split_chords_across_creases(mesh, guard, closest, creases, o);
    stats.splits += splits;
    mesh.compact();  // drops the splits' probe vertex too
    guard.rebuild();
    if (splits == 0) break;
  }
  return stats;
}

}  // namespace advol
