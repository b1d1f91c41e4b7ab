#include "core/advance/worst_tet_splits.h"

#include <algorithm>
#include <array>
#include <limits>
#include <vector>

#include "core/ops/edge_split.h"

namespace advol {
namespace {

struct RegionShape {
  double worst = std::numeric_limits<double>::infinity();  // the lowest floor score
  long long under = 0;                                      // tets under the floors
};

RegionShape region_shape(const TetMesh& mesh, const std::vector<int>& tets, const BoundaryProjection& floors) {
  RegionShape r;
  for (int t : tets) {
    if (!mesh.alive(t)) continue;
    const double score = tet_floor_score(mesh, t, floors);
    r.worst = std::min(r.worst, score);
    r.under += score < 1;
  }
  return r;
}

// t's edges that are not on M's boundary (an edge between two boundary vertices may still cross the
// interior), longest first; ties in local order.
std::vector<std::array<int, 2>> interior_edges(const TetMesh& mesh, const BoundaryIndex& boundary, int t) {
  std::vector<std::array<int, 2>> edges;
  for (const auto& e : kTetEdge) {
    const int a = mesh.tets[t][e[0]], b = mesh.tets[t][e[1]];
    if (boundary.is_boundary_vertex(a) && boundary.is_boundary_vertex(b)) {
      const std::vector<int> ring = boundary.boundary_neighbours(a);
      if (std::binary_search(ring.begin(), ring.end(), b)) continue;
    }
    edges.push_back({a, b});
  }
  std::stable_sort(edges.begin(), edges.end(), [&](const auto& x, const auto& y) {
    return (mesh.positions[x[0]] - mesh.positions[x[1]]).squaredNorm() >
           (mesh.positions[y[0]] - mesh.positions[y[1]]).squaredNorm();
  });
  return edges;
}

// Splits a-b at its midpoint and relaxes the tets around the new vertex; true if that made the
// neighbourhood better (see the header). The caller puts the mesh back if not.
bool split_and_relax(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest, int a, int b,
                     const WorstTetRelaxation& relaxation) {
  const RegionShape before =
      region_shape(mesh, tets_touching(mesh, tets_touching(mesh, mesh.edge_shell(a, b))), relaxation.floors);
  const OpResult split = split_edge(mesh, a, b);
  if (!split.applied) return false;
  guard.rebuild();  // the boundary faces of the shell's tets now belong to new slots
  const std::vector<int> around = tets_touching(mesh, mesh.vertex_star(split.new_vertex));
  relax_worst_tets_among(mesh, guard, closest, around, relaxation);
  const RegionShape after = region_shape(mesh, tets_touching(mesh, around), relaxation.floors);
  return after.worst > before.worst && after.under <= before.under;
}

}  // namespace

WorstTetSplitStats split_worst_tets(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest,
                                    const WorstTetRelaxation& relaxation, int max_tets) {
  WorstTetSplitStats stats;
  const std::vector<int> bad = tets_under_floors(mesh, relaxation.floors, mesh.live_tets());
  stats.tets_under_floors_before = stats.tets_under_floors_after = static_cast<long long>(bad.size());
  if (static_cast<int>(bad.size()) > max_tets) {
    stats.skipped = true;
    return stats;
  }
  for (int t : bad) {
    // A kept split reuses slots: the tet there now may be another one, under the floors or not.
    if (!mesh.alive(t) || tet_floor_score(mesh, t, relaxation.floors) >= 1) continue;
    for (const auto& e : interior_edges(mesh, guard.boundary(), t)) {
      const TetMesh snapshot = mesh;
      if (split_and_relax(mesh, guard, closest, e[0], e[1], relaxation)) {
        ++stats.splits;
        break;
      }
      ++stats.put_back;
      mesh = snapshot;
      guard.rebuild();
    }
  }
  stats.tets_under_floors_after =
      static_cast<long long>(tets_under_floors(mesh, relaxation.floors, mesh.live_tets()).size());
  return stats;
}

}  // namespace advol
