#include "core/advance/straggler_collapse.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "core/advance/boundary_projection.h"
#include "core/ops/edge_collapse.h"
#include "core/quality/mesh_quality.h"

namespace advol {
namespace {

struct Candidate {
  double worst_new_sj;
  int keep;
  CollapsePlan plan;  // for the mesh as it is before any try (each failed try is put back)
  bool operator<(const Candidate& o) const { return std::pair(-worst_new_sj, keep) < std::pair(-o.worst_new_sj, o.keep); }
};

// The worst shape (each measure on its own) over the tets.
FloorShape worst_shape(const TetMesh& mesh, const std::vector<int>& tets, const BoundaryProjection& floors) {
  FloorShape worst;
  for (int t : tets) {
    const FloorShape s = floor_shape(mesh, t, -1, Vec3::Zero(), floors);
    worst.scaled_jacobian = std::min(worst.scaled_jacobian, s.scaled_jacobian);
    worst.min_dihedral_deg = std::min(worst.min_dihedral_deg, s.min_dihedral_deg);
  }
  return worst;
}

}  // namespace

StragglerCollapseStats collapse_stragglers(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest,
                                           const StragglerCollapse& options) {
  StragglerCollapseStats stats;
  const BoundaryProjection& floors = options.relaxation.floors;
  auto distance = [&](const Vec3& p) { return closest.closest(p).distance; };
  std::vector<int> stragglers;
  for (int v : guard.boundary().boundary_vertices())
    if (distance(mesh.positions[v]) > options.reach) stragglers.push_back(v);
  stats.stragglers = static_cast<long long>(stragglers.size());
  // Ids hold: a collapse leaves the removed vertex without tets and renumbers nothing.
  for (int v : stragglers) {
    if (mesh.vertex_tet[v] == kNoTet || !guard.boundary().is_boundary_vertex(v)) continue;
    if (distance(mesh.positions[v]) <= options.reach) continue;  // an earlier relaxation brought it to T
    const std::vector<int> umbrella(guard.boundary().umbrella_begin(v), guard.boundary().umbrella_end(v));
    // Why no candidate was kept: the furthest check any neighbour passed.
    enum Stage { kTopology, kDistance, kIntersection, kQuality } reached = kTopology;
    std::vector<Candidate> candidates;
    for (int u : guard.boundary().boundary_neighbours(v)) {
      if (distance(mesh.positions[u]) > options.reach) continue;
      CollapsePlan plan = plan_edge_collapse(mesh, u, v);
      if (!plan.feasible()) continue;
      reached = std::max(reached, kDistance);
      const std::vector<Tri> added = guard.boundary().umbrella_after_collapse(u, v);
      if (std::any_of(added.begin(), added.end(), [&](const Tri& t) {
            return distance(centroid(mesh.positions, t)) > options.relaxation.max_face_distance;
          }))
        continue;
      reached = std::max(reached, kIntersection);
      if (!guard.replacement_keeps_boundary_embedded(umbrella, added)) continue;
      reached = kQuality;
      const double worst_new_sj = worst_scaled_jacobian(mesh, plan.new_tets);
      candidates.push_back({worst_new_sj, u, std::move(plan)});
    }
    std::sort(candidates.begin(), candidates.end());
    const std::vector<int> around_before = tets_touching(mesh, mesh.vertex_star(v));
    const FloorShape was = worst_shape(mesh, around_before, floors);
    bool kept = false;
    for (const Candidate& c : candidates) {
      const TetMesh snapshot = mesh;
      const OpResult collapse = apply_edge_collapse(mesh, c.plan);
      if (collapse.applied) {
        guard.rebuild();
        relax_worst_tets_among(mesh, guard, closest, collapse.new_tets, options.relaxation);
        const std::vector<int> checked = tets_touching(mesh, tets_touching(mesh, collapse.new_tets));
        kept = std::all_of(checked.begin(), checked.end(), [&](int t) {
          return keeps_floor(was, floor_shape(mesh, t, -1, Vec3::Zero(), floors), floors);
        });
      }
      if (kept) break;
      mesh = snapshot;
      guard.rebuild();
    }
    if (kept) {
      ++stats.collapsed;
      continue;
    }
    switch (reached) {
      case kTopology: ++stats.refused_topology; break;
      case kDistance: ++stats.refused_distance; break;
      case kIntersection: ++stats.refused_intersection; break;
      case kQuality: ++stats.refused_quality; break;
    }
  }
  return stats;
}

}  // namespace advol
