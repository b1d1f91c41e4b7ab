#pragma once
// Closest points on a snapshot of M's boundary, taken before a smoothing pass: smoothed boundary
// vertices are put back onto it so the volume does not shrink (thesis 3.5).
#include "core/advance/boundary_index.h"
#include "core/geometry/aabb_tree.h"
#include "core/mesh/tet_mesh.h"
#include "core/mesh/tri_mesh.h"

namespace advol {

class SurfaceProjector {
 public:
  SurfaceProjector(const TetMesh& mesh, const BoundaryIndex& boundary);
  // The closest point to p on the snapshot (p itself if the snapshot is empty).
  Vec3 project(const Vec3& p) const;

 private:
  TriMesh surface_;
  AabbTree tree_;
};

}  // namespace advol
