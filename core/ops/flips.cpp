#include "core/ops/flips.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "core/geometry/predicates.h"
#include "core/ops/local_topology.h"

namespace advol {
namespace {

bool distinct(std::initializer_list<int> ids) {
  std::vector<int> v(ids);
  std::sort(v.begin(), v.end());
  return std::adjacent_find(v.begin(), v.end()) == v.end();
}

bool all_valid(const TetMesh& mesh, std::initializer_list<int> ids) {
  for (int v : ids) if (!valid_vertex(mesh, v)) return false;
  return true;
}

// Applies a checked replacement; the new tets all copy old tet 0's attributes.
OpResult apply(TetMesh& mesh, const std::vector<int>& old_tets, const std::vector<Tet>& fresh) {
  OpResult r;
  r.applied = true;
  r.new_tets = replace_keeping_attributes(mesh, old_tets, fresh, std::vector<int>(fresh.size(), 0));
  return r;
}

}  // namespace

OpResult flip_23(TetMesh& mesh, int t, int local_face) {
  if (t < 0 || t >= mesh.tet_slots() || !mesh.alive(t) || local_face < 0 || local_face > 3)
    return OpResult::refused(OpRefusal::kBadInput);
  const int n = mesh.neighbours[t][local_face];
  if (n == kNoTet) return OpResult::refused(OpRefusal::kWrongConfiguration);  // boundary face
  // Face (f0,f1,f2) points out of t, towards n: p is t's apex, q is n's.
  const auto f = mesh.face_vertices(t, local_face);
  const int p = mesh.tets[t][local_face];
  int q = -1;
  for (int v : mesh.tets[n]) if (v != f[0] && v != f[1] && v != f[2]) q = v;
  if (q < 0 || q == p) return OpResult::refused(OpRefusal::kWrongConfiguration);
  const std::vector<Tet> fresh = {{p, q, f[0], f[1]}, {p, q, f[1], f[2]}, {p, q, f[2], f[0]}};
  if (!all_positive(mesh, fresh)) return OpResult::refused(OpRefusal::kWouldInvert);
  if (edge_exists(mesh, p, q)) return OpResult::refused(OpRefusal::kWouldDuplicate);
  return apply(mesh, {t, n}, fresh);
}

OpResult flip_32(TetMesh& mesh, int a, int b) {
  if (!all_valid(mesh, {a, b}) || a == b) return OpResult::refused(OpRefusal::kBadInput);
  const EdgeRing er = edge_ring(mesh, a, b);
  if (!er.ok) {
    return OpResult::refused(mesh.edge_shell(a, b).empty() ? OpRefusal::kNoSuchElement
                                                           : OpRefusal::kWrongConfiguration);
  }
  if (!er.closed || er.tets.size() != 3) return OpResult::refused(OpRefusal::kWrongConfiguration);
  // Tets (a,b,u,v), (a,b,v,w), (a,b,w,u) become (a,u,v,w) and (b,u,w,v): the inverse of flip_23.
  const int u = er.ring[0], v = er.ring[1], w = er.ring[2];
  const std::vector<Tet> fresh = {{a, u, v, w}, {b, u, w, v}};
  if (!all_positive(mesh, fresh)) return OpResult::refused(OpRefusal::kWouldInvert);
  if (face_exists(mesh, u, v, w)) return OpResult::refused(OpRefusal::kWouldDuplicate);
  return apply(mesh, er.tets, fresh);
}

OpResult flip_44(TetMesh& mesh, int a, int b, int c, int d) {
  if (!all_valid(mesh, {a, b, c, d}) || !distinct({a, b, c, d}))
    return OpResult::refused(OpRefusal::kBadInput);
  const EdgeRing er = edge_ring(mesh, a, b);
  if (!er.ok) {
    return OpResult::refused(mesh.edge_shell(a, b).empty() ? OpRefusal::kNoSuchElement
                                                           : OpRefusal::kWrongConfiguration);
  }
  if (!er.closed || er.tets.size() != 4) return OpResult::refused(OpRefusal::kWrongConfiguration);
  // Rotate the ring to (c, e, d, f); c and d must be opposite.
  const auto& ring = er.ring;
  const int ic = static_cast<int>(std::find(ring.begin(), ring.end(), c) - ring.begin());
  if (ic == 4 || ring[(ic + 2) % 4] != d) return OpResult::refused(OpRefusal::kWrongConfiguration);
  const int e = ring[(ic + 1) % 4], f = ring[(ic + 3) % 4];
  // Around c -> d the link runs e, a, f, b (same orientation as the old tets).
  const std::vector<Tet> fresh = {{c, d, e, a}, {c, d, a, f}, {c, d, f, b}, {c, d, b, e}};
  if (!all_positive(mesh, fresh)) return OpResult::refused(OpRefusal::kWouldInvert);
  if (edge_exists(mesh, c, d)) return OpResult::refused(OpRefusal::kWouldDuplicate);
  return apply(mesh, er.tets, fresh);
}

OpResult flip_edge_removal(TetMesh& mesh, int a, int b, const std::vector<std::array<int, 3>>& triangles) {
  if (!all_valid(mesh, {a, b}) || a == b) return OpResult::refused(OpRefusal::kBadInput);
  const EdgeRing er = edge_ring(mesh, a, b);
  if (!er.ok) {
    return OpResult::refused(mesh.edge_shell(a, b).empty() ? OpRefusal::kNoSuchElement
                                                           : OpRefusal::kWrongConfiguration);
  }
  const int n = static_cast<int>(er.ring.size());  // closed: n tets; open (a boundary edge): n - 1
  if (n < 3 || static_cast<int>(triangles.size()) != n - 2)
    return OpResult::refused(OpRefusal::kWrongConfiguration);
  // A triangulation of the polygon uses each side once and each diagonal twice (n - 3 of them).
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : triangles) {
    if (!(0 <= t[0] && t[0] < t[1] && t[1] < t[2] && t[2] < n)) return OpResult::refused(OpRefusal::kBadInput);
    for (const auto& [i, j] : {std::pair{t[0], t[1]}, std::pair{t[1], t[2]}, std::pair{t[0], t[2]}}) ++uses[{i, j}];
  }
  auto is_side = [n](const std::pair<int, int>& edge) {  // of the polygon, not a diagonal
    return edge.second - edge.first == 1 || (edge.first == 0 && edge.second == n - 1);
  };
  int diagonals = 0;
  for (const auto& [edge, count] : uses) {
    if (count != (is_side(edge) ? 1 : 2)) return OpResult::refused(OpRefusal::kBadInput);
    diagonals += !is_side(edge);
  }
  // With n - 2 triangles, n - 3 diagonals used twice leave exactly n side uses: every side once.
  if (diagonals != n - 3) return OpResult::refused(OpRefusal::kBadInput);
  std::vector<Tet> fresh;
  fresh.reserve(2 * triangles.size());
  for (const auto& t : triangles) {
    const int i = er.ring[t[0]], j = er.ring[t[1]], k = er.ring[t[2]];
    fresh.push_back({a, i, j, k});
    fresh.push_back({b, i, k, j});
  }
  if (!all_positive(mesh, fresh)) return OpResult::refused(OpRefusal::kWouldInvert);
  for (const auto& [edge, count] : uses)
    if (!is_side(edge) && edge_exists(mesh, er.ring[edge.first], er.ring[edge.second]))
      return OpResult::refused(OpRefusal::kWouldDuplicate);
  if (n == 3 && face_exists(mesh, er.ring[0], er.ring[1], er.ring[2])) return OpResult::refused(OpRefusal::kWouldDuplicate);
  // An open ring's closing side is the new boundary edge.
  if (!er.closed && edge_exists(mesh, er.ring[0], er.ring[n - 1])) return OpResult::refused(OpRefusal::kWouldDuplicate);
  return apply(mesh, er.tets, fresh);
}

OpResult flip_22(TetMesh& mesh, int a, int b, int c, int d, double coplanarity_tolerance) {
  if (!all_valid(mesh, {a, b, c, d}) || !distinct({a, b, c, d}) ||
      !(coplanarity_tolerance >= 0.0 && std::isfinite(coplanarity_tolerance)))
    return OpResult::refused(OpRefusal::kBadInput);
  const EdgeRing er = edge_ring(mesh, a, b);
  if (!er.ok) {
    return OpResult::refused(mesh.edge_shell(a, b).empty() ? OpRefusal::kNoSuchElement
                                                           : OpRefusal::kWrongConfiguration);
  }
  if (er.closed || er.tets.size() != 2) return OpResult::refused(OpRefusal::kWrongConfiguration);
  // The open ring is (x0, e, x2) with tets (a,b,x0,e), (a,b,e,x2); name its ends so x0 = c.
  if (er.ring[0] == d && er.ring[2] == c) std::swap(c, d);
  if (er.ring[0] != c || er.ring[2] != d) return OpResult::refused(OpRefusal::kWrongConfiguration);
  const int e = er.ring[1];

  const Vec3 &pa = mesh.positions[a], &pb = mesh.positions[b], &pc = mesh.positions[c],
             &pd = mesh.positions[d];
  if (orient3d(pa, pb, pc, pd) != 0) {
    const double det = (pb - pa).dot((pc - pa).cross(pd - pa));
    const double scale = (pb - pa).norm() * (pc - pa).norm() * (pd - pa).norm();
    if (!(coplanarity_tolerance > 0 && std::abs(det) <= coplanarity_tolerance * scale))
      return OpResult::refused(OpRefusal::kNotCoplanar);
  }
  // The 4-4 rule with the outside vertex f dropped: (c,d,e,a) and (c,d,b,e).
  const std::vector<Tet> fresh = {{c, d, e, a}, {c, d, b, e}};
  if (!all_positive(mesh, fresh)) return OpResult::refused(OpRefusal::kWouldInvert);
  if (edge_exists(mesh, c, d)) return OpResult::refused(OpRefusal::kWouldDuplicate);
  return apply(mesh, er.tets, fresh);
}

}  // namespace advol
