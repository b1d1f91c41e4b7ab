#include "core/advance/boundary_needles.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>
#include <vector>

#include "core/advance/lazy_index_rebuild.h"
#include "core/ops/edge_collapse.h"
#include "core/ops/local_topology.h"
#include "core/quality/mesh_quality.h"

namespace advol {
namespace {

struct Needle {
  double angle_deg;  // the triangle's smallest angle
  int a, b;          // its shortest edge, a < b
  bool operator<(const Needle& o) const { return std::tie(angle_deg, a, b) < std::tie(o.angle_deg, o.a, o.b); }
};

std::vector<Needle> find_needles(const TetMesh& mesh, const BoundaryIndex& boundary, double max_angle_deg) {
  std::vector<Needle> needles;
  for (int f = 0; f < boundary.num_faces(); ++f) {
    const Tri& t = boundary.face(f);
    double smallest = 180;
    int opposite = 0;  // the smallest angle is opposite the shortest edge
    for (int k = 0; k < 3; ++k) {
      const double a = angle_at_deg(mesh.positions[t[k]], mesh.positions[t[(k + 1) % 3]], mesh.positions[t[(k + 2) % 3]]);
      if (a < smallest) { smallest = a; opposite = k; }
    }
    if (smallest >= max_angle_deg) continue;
    const int a = t[(opposite + 1) % 3], b = t[(opposite + 2) % 3];
    needles.push_back({smallest, std::min(a, b), std::max(a, b)});
  }
  std::sort(needles.begin(), needles.end());
  return needles;
}

}  // namespace

NeedleCollapseStats collapse_boundary_needles(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& target,
                                              const NeedleCollapseOptions& options) {
  NeedleCollapseStats stats;
  const std::vector<Needle> needles = find_needles(mesh, guard.boundary(), options.max_angle_deg);
  stats.candidates = static_cast<long long>(needles.size());
  LazyIndexRebuild index(guard);  // a collapse's faces all lie in the box of its old umbrella
  auto umbrella_box = [&](int v) {
    Box3 box;
    const BoundaryIndex& boundary = guard.boundary();
    for (const int* f = boundary.umbrella_begin(v); f != boundary.umbrella_end(v); ++f) box.extend(boundary.face_box(mesh, *f));
    return box;
  };
  for (const Needle& n : needles) {
    // An earlier collapse may have removed an end or the edge.
    if (mesh.vertex_tet[n.a] == kNoTet || mesh.vertex_tet[n.b] == kNoTet || !edge_exists(mesh, n.a, n.b)) continue;
    Box3 ends;
    ends.extend(mesh.positions[n.a]);
    ends.extend(mesh.positions[n.b]);
    index.refresh_if_meets(ends);
    const BoundaryIndex& boundary = guard.boundary();
    if (!boundary.is_boundary_vertex(n.a) || !boundary.is_boundary_vertex(n.b)) continue;

    // The better of the two directions by the worst new tet; it must beat the worst tet it replaces.
    CollapsePlan best;
    int keep = -1, remove = -1;
    double best_quality = -1;
    bool any_feasible = false;
    for (const auto& [k, r] : {std::pair{n.a, n.b}, std::pair{n.b, n.a}}) {
      CollapsePlan plan = plan_edge_collapse(mesh, k, r);
      if (!plan.feasible()) continue;
      any_feasible = true;
      const double q = worst_scaled_jacobian(mesh, plan.new_tets);
      if (q > worst_scaled_jacobian(mesh, plan.old_tets) && q > best_quality) {
        best = std::move(plan);
        best_quality = q;
        keep = k;
        remove = r;
      }
    }
    if (keep < 0) { ++(any_feasible ? stats.refused_quality : stats.refused_topology); continue; }

    // The boundary faces of `remove` are replaced by the same faces with `keep` in its place; the
    // ones that contained both ends vanish. Every new face lies in the box of the old ones.
    const Box3 footprint = umbrella_box(remove);
    index.refresh_if_meets(footprint);
    std::vector<int> removed(boundary.umbrella_begin(remove), boundary.umbrella_end(remove));
    auto centroid_distance = [&](const Tri& t) {
      return target.closest(centroid(mesh.positions, t)).distance;
    };
    // Where the front stopped short of T the old faces are farther already: no farther than they were.
    double allowed = options.max_face_distance;
    for (int f : removed) allowed = std::max(allowed, centroid_distance(boundary.face(f)));
    const std::vector<Tri> added = boundary.umbrella_after_collapse(keep, remove);
    if (std::any_of(added.begin(), added.end(), [&](const Tri& t) { return centroid_distance(t) > allowed; })) {
      ++stats.refused_distance;
      continue;
    }
    if (!guard.replacement_keeps_boundary_embedded(removed, added)) { ++stats.refused_intersection; continue; }
    if (!apply_edge_collapse(mesh, best)) { ++stats.refused_topology; continue; }
    ++stats.applied;
    index.record_change(footprint);
  }
  index.finish();
  return stats;
}

}  // namespace advol
