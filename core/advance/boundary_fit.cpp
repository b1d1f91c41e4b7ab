#include "core/advance/boundary_fit.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <vector>

#include "core/advance/fronts.h"
#include "core/ops/edge_sizing.h"

namespace advol {

MoveStats fit_boundary_to_target(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest,
                                 const BoundaryFitOptions& o) {
  MoveStats stats;
  const BoundaryIndex& boundary = guard.boundary();
  const EdgeSizing local(1.0, mesh);
  // Each face's middle and its stray toward T, once: every face is in three umbrellas. Independent
  // queries, so in parallel; the result does not depend on the thread count.
  std::vector<Vec3> stray(boundary.num_faces());
  tbb::parallel_for(0, boundary.num_faces(), [&](int f) {
    const Tri& t = boundary.face(f);
    const Vec3 middle = (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0;
    stray[f] = closest.closest(middle).point - middle;
  });
  const std::vector<int> verts = boundary.boundary_vertices();
  std::vector<Vec3> destination(verts.size());
  for (size_t k = 0; k < verts.size(); ++k) {
    const int v = verts[k];
    const Vec3 n = boundary_vertex_normal(mesh, boundary, v);
    double mean = 0;
    for (const int* f = boundary.umbrella_begin(v); f != boundary.umbrella_end(v); ++f) mean += stray[*f].dot(n);
    mean /= static_cast<double>(std::max<size_t>(1, boundary.umbrella_size(v)));
    const double cap = o.max_offset * local.at_vertex(v);
    destination[k] = mesh.positions[v] + std::clamp(o.share * mean, -cap, cap) * n;
  }
  for (size_t k = 0; k < verts.size(); ++k)
    if (destination[k] != mesh.positions[verts[k]])
      move_keeping_floor(mesh, guard, verts[k], destination[k], o.floors, TargetCheck::kNone, stats);
  return stats;
}

}  // namespace advol
