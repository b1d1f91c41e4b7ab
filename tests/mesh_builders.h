#pragma once
// Small tet meshes built by hand for the tests. Inline so any test file can include them.
// Every builder returns a mesh with adjacency built and all tets positively oriented.
#include <algorithm>
#include <vector>

#include "core/geometry/predicates.h"
#include "core/mesh/tet_mesh.h"
#include "core/ops/red_refinement.h"

namespace advol::test {

// Adds t, swapping two vertices first if it is negatively oriented.
inline int add_positive_tet(TetMesh& m, Tet t) {
  if (orient3d(m.positions[t[0]], m.positions[t[1]], m.positions[t[2]], m.positions[t[3]]) < 0)
    std::swap(t[1], t[2]);
  return m.add_tet(t);
}

inline TetMesh single_tet(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  TetMesh m;
  for (const Vec3& p : {a, b, c, d}) m.add_vertex(p);
  add_positive_tet(m, {0, 1, 2, 3});
  m.rebuild_adjacency();
  return m;
}

// The corner tet of the unit cube.
inline TetMesh single_tet() {
  return single_tet(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1));
}

// A unit cube split into 6 tets around the diagonal 0-6 (Kuhn simplices).
inline TetMesh cube_six_tets() {
  TetMesh m;
  const double c[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (auto& p : c) m.add_vertex(Vec3(p[0], p[1], p[2]));
  const int ring[6] = {1, 2, 3, 7, 4, 5};
  for (int k = 0; k < 6; ++k) add_positive_tet(m, {0, ring[k], ring[(k + 1) % 6], 6});
  m.rebuild_adjacency();
  return m;
}

// Two tets glued on the triangle 0,1,2 (z = 0); apex 3 below, apex 4 above.
inline TetMesh two_tets_sharing_face(const Vec3& below = Vec3(0.3, 0.3, -1), const Vec3& above = Vec3(0.3, 0.3, 1)) {
  TetMesh m;
  for (const Vec3& p : {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), below, above}) m.add_vertex(p);
  add_positive_tet(m, {0, 1, 2, 3});
  add_positive_tet(m, {0, 1, 2, 4});
  m.rebuild_adjacency();
  return m;
}

// Four tets around the axis 0 = (0,0,-1) -> 1 = (0,0,1); the ring 2..5 is the square
// (1,0,0), (0,1,0), (-1,0,0), (0,-1,0) (heights may be changed by `ring_z`).
inline TetMesh octahedron_four_tets(const double ring_z[4] = nullptr) {
  TetMesh m;
  m.add_vertex(Vec3(0, 0, -1));
  m.add_vertex(Vec3(0, 0, 1));
  const double xy[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  for (int k = 0; k < 4; ++k) m.add_vertex(Vec3(xy[k][0], xy[k][1], ring_z ? ring_z[k] : 0.0));
  for (int k = 0; k < 4; ++k) add_positive_tet(m, {0, 1, 2 + k, 2 + (k + 1) % 4});
  m.rebuild_adjacency();
  return m;
}

// Two tets on the boundary edge 0-1, whose boundary faces 0,1,2 and 0,1,3 lie in z = 0 (unless d
// is moved); apex 4 above.
inline TetMesh flat_boundary_pair(const Vec3& d = Vec3(0, 1, 0)) {
  TetMesh m;
  for (const Vec3& p : {Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(1, 0, 0), d, Vec3(0.5, 0.5, 1)}) m.add_vertex(p);
  add_positive_tet(m, {0, 1, 2, 4});
  add_positive_tet(m, {0, 1, 3, 4});
  m.rebuild_adjacency();
  return m;
}

// The octahedron |x|+|y|+|z| <= 1 as 8 tets around the origin.
inline TetMesh octahedron_ball() {
  TetMesh m;
  m.add_vertex(Vec3(0, 0, 0));
  const double axes[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (auto& p : axes) m.add_vertex(Vec3(p[0], p[1], p[2]));
  for (int x : {1, 2})
    for (int y : {3, 4})
      for (int z : {5, 6}) add_positive_tet(m, {0, x, y, z});
  m.rebuild_adjacency();
  return m;
}

// An icosphere-like tet ball: the octahedron ball red-refined `levels` times, each time pushing the
// boundary vertices radially onto the unit sphere (a push that would invert a tet is skipped).
inline TetMesh tet_ball(int levels) {
  TetMesh m = octahedron_ball();
  for (int level = 0; level < levels; ++level) {
    // Below the shortest edge every tet is refined: one uniform level.
    double shortest = 1e300;
    for (int t = 0; t < m.tet_slots(); ++t)
      if (m.alive(t))
        for (const auto& e : kTetEdge)
          shortest = std::min(shortest, (m.positions[m.tets[t][e[0]]] - m.positions[m.tets[t][e[1]]]).norm());
    red_refine_long_edges(m, 0.99 * shortest);
    for (int v = 0; v < m.num_vertices(); ++v) {
      if (m.vertex_tet[v] == kNoTet || !m.is_boundary_vertex(v)) continue;
      const Vec3 old = m.positions[v];
      m.positions[v] = old.normalized();
      for (int t : m.vertex_star(v)) {
        const Tet& q = m.tets[t];
        if (orient3d(m.positions[q[0]], m.positions[q[1]], m.positions[q[2]], m.positions[q[3]]) <= 0) {
          m.positions[v] = old;
          break;
        }
      }
    }
  }
  m.compact();
  return m;
}

}  // namespace advol::test
