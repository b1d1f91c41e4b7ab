#pragma once
// A triangle surface: the target T and the boundary of a tet mesh.
#include <array>
#include <string>
#include <vector>

#include "core/geometry/vec3.h"

namespace advol {

using Tri = std::array<int, 3>;

// The centroid of triangle t of `points` (T's vertices, or M's positions for a boundary face).
inline Vec3 centroid(const std::vector<Vec3>& points, const Tri& t) { return (points[t[0]] + points[t[1]] + points[t[2]]) / 3.0; }

struct TriMesh {
  std::vector<Vec3> vertices;
  std::vector<Tri> faces;

  Box3 bounding_box() const {
    Box3 b;
    for (const auto& v : vertices) b.extend(v);
    return b;
  }
  double bbox_diagonal() const { return bounding_box().diagonal(); }
  // Volume enclosed by the faces (positive when they are oriented outward).
  double signed_volume() const {
    double six_v = 0;
    for (const auto& f : faces)
      six_v += vertices[f[0]].dot(vertices[f[1]].cross(vertices[f[2]]));
    return six_v / 6.0;
  }
};

}  // namespace advol
