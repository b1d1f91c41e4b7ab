#pragma once
// Sharp features of a closed triangle surface T: its creases (edges whose two faces' normals differ
// by more than an angle) and corners (vertices where three or more creases meet). Where T is sharp,
// chords of M's boundary cut across it: at l = 2% of the diagonal, on chamfer, fandisk and
// octa_flower, T's crease points lie 0.29-0.44% of the diagonal from M on average (its smooth parts
// 0.02-0.04%) and set the Hausdorff distance (1.2-1.4%), unless M's vertices are put on them.
#include <vector>

#include "core/geometry/aabb_tree.h"
#include "core/mesh/tri_mesh.h"

namespace advol {

struct SurfaceFeatures {
  std::vector<std::array<int, 2>> creases;  // vertex ids of T, lower first, sorted
  std::vector<int> corners;                 // vertex ids of T, ascending
  bool empty() const { return creases.empty(); }
};

// Creases are the edges with exactly two faces whose normals differ by more than crease_angle_deg.
SurfaceFeatures find_surface_features(const TriMesh& surface, double crease_angle_deg);

// Nearest points on the creases of T.
class CreaseQuery {
 public:
  CreaseQuery(const TriMesh& surface, const SurfaceFeatures& features);
  bool empty() const { return tree_.empty(); }
  // The point of the creases nearest p within max_distance; false if none is that near.
  bool nearest(const Vec3& p, double max_distance, Vec3* point) const;

 private:
  std::vector<Vec3> from_, to_;  // segment ends
  AabbTree tree_;
};

}  // namespace advol
