#include "core/ops/boundary_peel.h"

#include <algorithm>

#include "core/quality/tet_quality.h"

namespace advol {
namespace {

int boundary_face_count(const TetMesh& mesh, int t) {
  int n = 0;
  for (int i = 0; i < 4; ++i) n += mesh.is_boundary_face(t, i);
  return n;
}

// True if some boundary face contains both c and d.
bool is_boundary_edge(const TetMesh& mesh, int c, int d) {
  for (int t : mesh.vertex_star(c)) {
    const int ic = mesh.local_index(t, c), id = mesh.local_index(t, d);
    if (id < 0) continue;
    for (int i = 0; i < 4; ++i)
      if (i != ic && i != id && mesh.is_boundary_face(t, i)) return true;
  }
  return false;
}

}  // namespace

bool peel_boundary_tet(TetMesh& mesh, int t) {
  if (t < 0 || t >= mesh.tet_slots() || !mesh.alive(t)) return false;
  const int faces = boundary_face_count(mesh, t);
  const Tet v = mesh.tets[t];
  if (faces == 3) {
    int apex = -1;  // the vertex shared by the three boundary faces: opposite the interior face
    for (int i = 0; i < 4; ++i) if (!mesh.is_boundary_face(t, i)) apex = v[i];
    if (mesh.vertex_star(apex).size() != 1) return false;
  } else if (faces == 2) {
    // The boundary faces share the edge ab; the exposed faces (opposite a and b) share the edge cd
    // through the vertices c, d opposite the boundary faces.
    int c = -1, d = -1;
    for (int i = 0; i < 4; ++i) {
      if (!mesh.is_boundary_face(t, i)) continue;
      (c < 0 ? c : d) = v[i];
    }
    if (is_boundary_edge(mesh, c, d)) return false;
  } else {
    return false;
  }
  mesh.tet_alive[t] = 0;
  for (int i = 0; i < 4; ++i) {
    const int n = mesh.neighbours[t][i];
    if (n == kNoTet) continue;
    for (int j = 0; j < 4; ++j)
      if (mesh.neighbours[n][j] == t) mesh.neighbours[n][j] = kNoTet;
  }
  for (int u : v) {
    if (mesh.vertex_tet[u] != t) continue;
    mesh.vertex_tet[u] = kNoTet;
    for (int i = 0; i < 4; ++i) {
      const int n = mesh.neighbours[t][i];
      if (n != kNoTet && mesh.local_index(n, u) >= 0) { mesh.vertex_tet[u] = n; break; }
    }
  }
  mesh.neighbours[t] = {kNoTet, kNoTet, kNoTet, kNoTet};
  return true;
}

BoundaryPeelStats peel_flat_boundary_tets(TetMesh& mesh, double max_scaled_jacobian, int max_passes,
                                          const std::function<bool(const TetMesh&, int)>& may_peel) {
  BoundaryPeelStats s;
  for (int pass = 0; pass < max_passes; ++pass) {
    std::vector<int> flat;
    for (int t = 0; t < mesh.tet_slots(); ++t) {
      if (!mesh.alive(t)) continue;
      const int faces = boundary_face_count(mesh, t);
      if (faces != 2 && faces != 3) continue;
      const Tet& v = mesh.tets[t];
      if (tet_scaled_jacobian(mesh.positions[v[0]], mesh.positions[v[1]], mesh.positions[v[2]],
                              mesh.positions[v[3]]) < max_scaled_jacobian)
        flat.push_back(t);
    }
    s.candidates += static_cast<long long>(flat.size());
    long long peeled = 0;
    for (int t : flat) {
      if (may_peel && !may_peel(mesh, t)) continue;
      if (peel_boundary_tet(mesh, t)) ++peeled;
      else ++s.refused_topology;
    }
    s.peeled += peeled;
    if (peeled == 0) break;
  }
  return s;
}

}  // namespace advol
