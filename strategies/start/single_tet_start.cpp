#include "strategies/start/single_tet_start.h"

#include <cmath>

namespace advol {

SingleTetOptions SingleTetOptions::read(JsonOptions& in) {
  SingleTetOptions o;
  o.scale = in.number("scale", o.scale, 1e-3, 1.0);
  return o;
}

TetMesh SingleTetStart::build(const Vec3& centre, double bbox_diagonal) const {
  // Alternate corners of a cube: a regular tet whose bbox is that cube, diagonal sqrt(3) * side.
  const double half = 0.5 * options_.scale * bbox_diagonal / std::sqrt(3.0);
  TetMesh m;
  m.add_vertex(centre + half * Vec3(1, 1, 1));
  m.add_vertex(centre + half * Vec3(1, -1, -1));
  m.add_vertex(centre + half * Vec3(-1, 1, -1));
  m.add_vertex(centre + half * Vec3(-1, -1, 1));
  // det[v1-v0, v2-v0, v3-v0] of these corners is negative, so swap two to make it positive.
  m.add_tet({0, 2, 1, 3});
  m.rebuild_adjacency();
  return m;
}

}  // namespace advol
