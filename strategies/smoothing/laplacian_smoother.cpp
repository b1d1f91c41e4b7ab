#include "strategies/smoothing/laplacian_smoother.h"

#include <algorithm>

#include "core/advance/move_guard.h"
#include "strategies/smoothing/surface_projector.h"

namespace advol {

LaplacianOptions LaplacianOptions::read(JsonOptions& in) {
  LaplacianOptions o;
  o.relaxation = in.number("relaxation", o.relaxation, 0.0, 1.0);
  o.smooth_boundary = in.boolean("smooth_boundary", o.smooth_boundary);
  o.smooth_interior = in.boolean("smooth_interior", o.smooth_interior);
  return o;
}

std::vector<int> vertex_neighbours(const TetMesh& mesh, int v) {
  std::vector<int> out;
  for (int t : mesh.vertex_star(v))
    for (int u : mesh.tets[t]) if (u != v) out.push_back(u);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

MoveStats LaplacianSmoother::smooth(TetMesh& mesh, MoveGuard& guard) {
  MoveStats stats;
  const BoundaryIndex& boundary = guard.boundary();
  // The pre-smoothing boundary, to project smoothed boundary vertices back onto (limits shrinkage).
  const SurfaceProjector before(mesh, boundary);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (mesh.vertex_tet[v] == kNoTet) continue;
    const bool on_boundary = boundary.is_boundary_vertex(v);
    if (on_boundary ? !options_.smooth_boundary : !options_.smooth_interior) continue;
    const std::vector<int> ring = on_boundary ? boundary.boundary_neighbours(v) : vertex_neighbours(mesh, v);
    if (ring.empty()) continue;
    Vec3 mean = Vec3::Zero();
    for (int u : ring) mean += mesh.positions[u];
    mean /= static_cast<double>(ring.size());
    Vec3 target = mesh.positions[v] + options_.relaxation * (mean - mesh.positions[v]);
    if (on_boundary) target = before.project(target);
    guard.move(v, target, on_boundary ? TargetCheck::kNoCrossing : TargetCheck::kNone, stats);
  }
  return stats;
}

}  // namespace advol
