#include "core/advance/boundary_edge_splits.h"

#include <algorithm>
#include <vector>

#include "core/ops/edge_split.h"

namespace advol {

bool split_keeps_floor(const TetMesh& mesh, int a, int b, const Vec3& p, const BoundaryProjection& floors) {
  for (int t : mesh.edge_shell(a, b))
    for (int replaced : {b, a})
      if (!keeps_floor(FloorShape{}, floor_shape(mesh, t, replaced, p, floors), floors)) return false;
  return true;
}

long long split_boundary_edges(TetMesh& mesh, const MoveGuard& guard, const std::set<std::pair<int, int>>& edges,
                               const BoundaryProjection& floors,
                               const std::function<std::optional<Vec3>(int, int)>& position) {
  const BoundaryIndex& boundary = guard.boundary();
  std::vector<Box3> changed;
  const int probe = mesh.add_vertex(Vec3::Zero());  // stands for the new vertex in the checks; no tet uses it
  long long splits = 0;
  for (const auto& [a, b] : edges) {
    std::vector<int> faces;  // the two boundary faces on ab
    for (const int* f = boundary.umbrella_begin(a); f != boundary.umbrella_end(a); ++f) {
      const Tri& t = boundary.face(*f);
      if (t[0] == b || t[1] == b || t[2] == b) faces.push_back(*f);
    }
    if (faces.size() != 2) continue;
    const std::optional<Vec3> at = position(a, b);
    if (!at) continue;
    const Vec3 p = *at;
    if (!split_keeps_floor(mesh, a, b, p, floors)) continue;
    mesh.positions[probe] = p;
    std::vector<Tri> added;
    Box3 box;
    for (int f : faces) {
      const Tri& t = boundary.face(f);
      for (int k = 0; k < 3; ++k)
        if (t[k] == a || t[k] == b) {
          Tri half = t;
          half[k] = probe;  // the half that keeps the other end of ab
          added.push_back(half);
        }
      for (int u : t) box.extend(mesh.positions[u]);
    }
    box.extend(p);
    if (std::any_of(changed.begin(), changed.end(), [&](const Box3& c) { return c.overlaps(box); })) continue;
    if (!guard.replacement_keeps_boundary_embedded(faces, added)) continue;
    if (!split_edge(mesh, a, b, p).applied) continue;
    changed.push_back(box);
    ++splits;
  }
  return splits;
}

}  // namespace advol
