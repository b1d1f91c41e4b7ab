#include "core/advance/final_peel.h"

namespace advol {

BoundaryPeelStats peel_flat_tets_near_target(TetMesh& mesh, const ClosestPointQuery& closest,
                                             double max_scaled_jacobian, double max_face_distance) {
  // Every face that would become boundary (the tet's interior faces) stays near T.
  auto exposes_only_faces_near_target = [&](const TetMesh& m, int t) {
    for (int i = 0; i < 4; ++i) {
      if (m.is_boundary_face(t, i)) continue;
      Vec3 centroid = Vec3::Zero();
      for (int k = 0; k < 4; ++k)
        if (k != i) centroid += m.positions[m.tets[t][k]] / 3.0;
      if (closest.closest(centroid).distance > max_face_distance) return false;
    }
    return true;
  };
  return peel_flat_boundary_tets(mesh, max_scaled_jacobian, 1, exposes_only_faces_near_target);
}

}  // namespace advol
