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
  // Per crease: whether it is reflex (T folds into its inside there: each face's far corner lies
  // outside the other face's plane), and the inward vector w for which c + h w lies at depth h below
  // both faces' planes, for any point c of the crease (w = (a + b) / (1 + a.b), a and b the faces'
  // inward unit normals).
  std::vector<char> reflex;
  std::vector<Vec3> inward;
  bool empty() const { return creases.empty(); }
};

// Creases are the edges with exactly two faces whose normals differ by more than crease_angle_deg.
SurfaceFeatures find_surface_features(const TriMesh& surface, double crease_angle_deg);

// The reflex creases that lie on a line of reflex creases (joined at their ends) at least min_length
// long, as a mask over features.creases. Why: CAD models' reflex creases run 15-34 l along their
// parts (fandisk, chamfer at l = 2% of the diagonal); on organic models the few edges that fold
// that sharply form lines under 4 l (gargoyle, ramses, sphinx, hand_olivier), often single edges.
std::vector<char> long_reflex_lines(const TriMesh& surface, const SurfaceFeatures& features, double min_length);

// Nearest points on the creases of T.
class CreaseQuery {
 public:
  // Over every crease, or only those with keep[i] != 0 (i indexing features.creases).
  CreaseQuery(const TriMesh& surface, const SurfaceFeatures& features, const std::vector<char>* keep = nullptr);
  bool empty() const { return tree_.empty(); }
  // The point of the creases nearest p within max_distance; false if none is that near. `crease`, if
  // given, receives that crease's index in features.creases.
  bool nearest(const Vec3& p, double max_distance, Vec3* point, int* crease = nullptr) const;

 private:
  std::vector<Vec3> from_, to_;  // segment ends
  std::vector<int> crease_;      // each segment's index in features.creases
  AabbTree tree_;
};

}  // namespace advol
