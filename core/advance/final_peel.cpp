#include "core/advance/final_peel.h"

#include <vector>

#include "core/quality/tet_quality.h"

namespace advol {

BoundaryPeelStats peel_flat_tets_near_target(TetMesh& mesh, const ClosestPointQuery& closest,
                                             double max_scaled_jacobian, double max_face_distance) {
  BoundaryPeelStats stats;
  std::vector<int> flat;
  for (int t = 0; t < mesh.tet_slots(); ++t) {
    if (!mesh.alive(t)) continue;
    int boundary_faces = 0;
    for (int i = 0; i < 4; ++i) boundary_faces += mesh.is_boundary_face(t, i);
    if (boundary_faces != 2 && boundary_faces != 3) continue;
    const Tet& v = mesh.tets[t];
    if (tet_scaled_jacobian(mesh.positions[v[0]], mesh.positions[v[1]], mesh.positions[v[2]], mesh.positions[v[3]]) <
        max_scaled_jacobian)
      flat.push_back(t);
  }
  stats.candidates = static_cast<long long>(flat.size());
  for (int t : flat) {
    if (!mesh.alive(t)) continue;
    bool near = true;  // every face that would become boundary stays near T
    for (int i = 0; i < 4 && near; ++i) {
      if (mesh.is_boundary_face(t, i)) continue;
      Vec3 centroid = Vec3::Zero();
      for (int k = 0; k < 4; ++k)
        if (k != i) centroid += mesh.positions[mesh.tets[t][k]] / 3.0;
      near = closest.closest(centroid).distance <= max_face_distance;
    }
    if (!near) continue;
    if (peel_boundary_tet(mesh, t)) ++stats.peeled;
    else ++stats.refused_topology;
  }
  return stats;
}

}  // namespace advol
