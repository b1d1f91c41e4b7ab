#include "strategies/smoothing/surface_projector.h"

#include "core/advance/move_guard.h"
#include "core/geometry/triangle_distance.h"

namespace advol {

SurfaceProjector::SurfaceProjector(const TetMesh& mesh, const BoundaryIndex& boundary) {
  surface_.vertices = mesh.positions;
  surface_.faces.reserve(boundary.num_faces());
  for (int f = 0; f < boundary.num_faces(); ++f) surface_.faces.push_back(boundary.face(f));
  tree_.build(face_boxes(surface_));
}

Vec3 SurfaceProjector::project(const Vec3& p) const {
  auto corners = [&](int f) {
    const Tri& t = surface_.faces[f];
    return std::array<const Vec3*, 3>{&surface_.vertices[t[0]], &surface_.vertices[t[1]], &surface_.vertices[t[2]]};
  };
  double best2 = 0;
  const int f = tree_.nearest(p, [&](int g) {
    const auto c = corners(g);
    return point_triangle_distance_squared(p, *c[0], *c[1], *c[2]);
  }, &best2);
  if (f < 0) return p;
  const auto c = corners(f);
  return closest_point_on_triangle(p, *c[0], *c[1], *c[2]);
}

}  // namespace advol
