#include "core/advance/move_guard.h"

#include <algorithm>
#include <chrono>

#include "core/geometry/predicates.h"

namespace advol {
namespace {

// Adds the seconds from its construction to its destruction to `total` (the guard's check time).
struct ScopedSeconds {
  double& total;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  ~ScopedSeconds() { total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); }
};

}  // namespace

std::vector<Box3> face_boxes(const TriMesh& mesh) {
  std::vector<Box3> boxes(mesh.faces.size());
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    for (int v : mesh.faces[f]) boxes[f].extend(mesh.vertices[v]);
  return boxes;
}

MoveGuard::MoveGuard(TetMesh& mesh, const TriMesh& target, const AabbTree& target_tree, double cell_size,
                     GuardOptions options)
    : mesh_(mesh), target_(target), target_tree_(target_tree), cell_size_(cell_size), options_(options) {
  rebuild();
}

void MoveGuard::rebuild() { boundary_.build(mesh_, cell_size_); }

MoveOutcome MoveGuard::move(int v, const Vec3& destination, TargetCheck check, MoveStats& stats) {
  const MoveOutcome o = move(v, destination, check);
  if (o == MoveOutcome::kAccepted) ++stats.accepted;
  else if (o == MoveOutcome::kBisected) ++stats.bisected;
  else ++stats.undone;
  return o;
}

MoveOutcome MoveGuard::move(int v, const Vec3& destination, TargetCheck check) {
  return move_halving(v, destination, check, options_.max_bisections);
}

bool MoveGuard::place(int v, const Vec3& p, TargetCheck check) {
  return move_halving(v, p, check, 0) == MoveOutcome::kAccepted;
}

MoveOutcome MoveGuard::move_halving(int v, const Vec3& destination, TargetCheck check, int max_bisections) {
  const Vec3 start = mesh_.positions[v];
  if (!destination.allFinite()) return MoveOutcome::kUndone;
  const ScopedSeconds timer{check_seconds_};
  std::vector<int>& star = star_scratch_;  // a member: no allocation per move
  mesh_.vertex_star(v, star);
  Vec3 step = destination - start;
  for (int attempt = 0; attempt <= max_bisections; ++attempt, step *= 0.5) {
    const Vec3 p = start + step;
    if (p == start) break;
    if (!star_stays_positive(v, p, star)) { ++refusals_.inverted; continue; }
    if (boundary_.is_boundary_vertex(v)) {
      if (check == TargetCheck::kNoCrossing && !umbrella_avoids_target(v, p)) { ++refusals_.target_crossing; continue; }
      if (!umbrella_avoids_boundary(v, p)) { ++refusals_.self_intersection; continue; }
    }
    mesh_.positions[v] = p;
    boundary_.update_vertex(mesh_, v);
    return attempt == 0 ? MoveOutcome::kAccepted : MoveOutcome::kBisected;
  }
  return MoveOutcome::kUndone;
}

bool MoveGuard::position_is_valid(int v, const Vec3& p, TargetCheck check) const {
  if (!p.allFinite()) return false;
  if (!star_stays_positive(v, p, mesh_.vertex_star(v))) return false;
  if (!boundary_.is_boundary_vertex(v)) return true;
  if (check == TargetCheck::kNoCrossing && !umbrella_avoids_target(v, p)) return false;
  return umbrella_avoids_boundary(v, p);
}

bool MoveGuard::star_stays_positive(int v, const Vec3& p, const std::vector<int>& star) const {
  for (int t : star) {
    const Tet& tet = mesh_.tets[t];
    const Vec3* q[4];
    for (int i = 0; i < 4; ++i) q[i] = tet[i] == v ? &p : &mesh_.positions[tet[i]];
    if (orient3d(*q[0], *q[1], *q[2], *q[3]) <= 0) return false;
  }
  return true;
}

bool MoveGuard::triangle_avoids_target(const Vec3& a, const Vec3& b, const Vec3& c) const {
  Box3 box;
  for (const Vec3* q : {&a, &b, &c}) box.extend(*q);
  return target_tree_.for_each_overlap(box, [&](int g) {
    const Tri& t = target_.faces[g];
    return !triangles_intersect(a, b, c, target_.vertices[t[0]], target_.vertices[t[1]], target_.vertices[t[2]]);
  });
}

Box3 MoveGuard::umbrella_at(int v, const Vec3& p) const {
  const int* begin = boundary_.umbrella_begin(v);
  const int n = static_cast<int>(boundary_.umbrella_size(v));
  umbrella_boxes_.assign(n, Box3());
  umbrella_corners_.resize(3 * static_cast<size_t>(n));
  Box3 all;
  for (int i = 0; i < n; ++i) {
    const Tri& tri = boundary_.face(begin[i]);
    for (int k = 0; k < 3; ++k) {
      umbrella_corners_[3 * i + k] = tri[k] == v ? p : mesh_.positions[tri[k]];
      umbrella_boxes_[i].extend(umbrella_corners_[3 * i + k]);
    }
    all.extend(umbrella_boxes_[i]);
  }
  return all;
}

bool MoveGuard::umbrella_avoids_target(int v, const Vec3& p) const {
  // One tree query for the whole umbrella (with v at p), each face of T it finds tested against the
  // umbrella faces whose box it meets: the same tests as a query per face (triangles in disjoint
  // boxes cannot meet), with one descent of the tree instead of one per face.
  const int n = static_cast<int>(boundary_.umbrella_size(v));
  const Box3 all = umbrella_at(v, p);
  return target_tree_.for_each_overlap(all, [&](int g) {
    const Tri& t = target_.faces[g];
    const Vec3 &a = target_.vertices[t[0]], &b = target_.vertices[t[1]], &c = target_.vertices[t[2]];
    Box3 g_box;
    for (const Vec3* q : {&a, &b, &c}) g_box.extend(*q);
    for (int i = 0; i < n; ++i) {
      if (!umbrella_boxes_[i].overlaps(g_box)) continue;
      const Vec3* q = &umbrella_corners_[3 * i];
      if (triangles_intersect(q[0], q[1], q[2], a, b, c)) return false;
    }
    return true;
  });
}

bool MoveGuard::triangles_avoid_target(const std::vector<Tri>& triangles) const {
  const ScopedSeconds timer{check_seconds_};
  for (const Tri& t : triangles)
    if (!triangle_avoids_target(mesh_.positions[t[0]], mesh_.positions[t[1]], mesh_.positions[t[2]])) {
      ++refusals_.target_crossing;
      return false;
    }
  return true;
}

namespace {

// Whether two boundary triangles of M clash (intersect beyond what they share): the vertices they
// share decide which exact test applies. `pos` gives each vertex's position.
template <class Position>
bool boundary_triangles_clash(const Tri& a, const Tri& b, const Box3& a_box, Position pos) {
  int shared[3], na = 0;
  int a_only[3], nao = 0, b_only[3], nbo = 0;
  for (int x : a) (std::find(b.begin(), b.end(), x) != b.end() ? shared[na++] : a_only[nao++]) = x;
  for (int y : b) if (std::find(a.begin(), a.end(), y) == a.end()) b_only[nbo++] = y;
  if (na == 0) {
    // The grid cell matched, the boxes need not: disjoint closed boxes cannot hold touching triangles.
    Box3 b_box;
    for (int y : b) b_box.extend(pos(y));
    if (!a_box.overlaps(b_box)) return false;
    return triangles_intersect(pos(a[0]), pos(a[1]), pos(a[2]), pos(b[0]), pos(b[1]), pos(b[2]));
  }
  if (na == 1)
    return triangles_sharing_vertex_intersect(pos(shared[0]), pos(a_only[0]), pos(a_only[1]), pos(b_only[0]),
                                              pos(b_only[1]));
  if (na == 2) return triangles_sharing_edge_overlap(pos(shared[0]), pos(shared[1]), pos(a_only[0]), pos(b_only[0]));
  return false;  // the same triangle twice cannot happen on a manifold boundary
}

}  // namespace

bool MoveGuard::umbrella_avoids_boundary(int v, const Vec3& p) const {
  auto pos = [&](int u) -> const Vec3& { return u == v ? p : mesh_.positions[u]; };
  // One grid query for the whole umbrella (with v at p) instead of one per face, each pair of its
  // own faces tested once, and a face elsewhere tested only against the umbrella faces whose box it
  // meets: the same tests as face by face (disjoint closed boxes cannot hold touching triangles),
  // the hottest check of the smoothing passes.
  const int* begin = boundary_.umbrella_begin(v);
  const int n = static_cast<int>(boundary_.umbrella_size(v));
  const Box3 all = umbrella_at(v, p);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (boundary_triangles_clash(boundary_.face(begin[i]), boundary_.face(begin[j]), umbrella_boxes_[i], pos)) return false;
  return boundary_.for_each_face_near(all, [&](int g) {
    const Tri& b = boundary_.face(g);
    if (b[0] == v || b[1] == v || b[2] == v) return true;  // a face of the umbrella: tested above
    Box3 b_box;
    for (int u : b) b_box.extend(mesh_.positions[u]);
    for (int i = 0; i < n; ++i)
      if (umbrella_boxes_[i].overlaps(b_box) && boundary_triangles_clash(boundary_.face(begin[i]), b, umbrella_boxes_[i], pos))
        return false;
    return true;
  });
}

bool MoveGuard::replacement_keeps_boundary_embedded(const std::vector<int>& removed,
                                                    const std::vector<Tri>& added) const {
  const ScopedSeconds timer{check_seconds_};
  auto pos = [&](int u) -> const Vec3& { return mesh_.positions[u]; };
  bool clear = true;
  for (size_t i = 0; i < added.size() && clear; ++i) {
    Box3 box;
    for (int u : added[i]) box.extend(pos(u));
    clear = boundary_.for_each_face_near(box, [&](int g) {
      if (std::find(removed.begin(), removed.end(), g) != removed.end()) return true;
      return !boundary_triangles_clash(added[i], boundary_.face(g), box, pos);
    });
    for (size_t j = i + 1; j < added.size() && clear; ++j) clear = !boundary_triangles_clash(added[i], added[j], box, pos);
  }
  if (!clear) ++refusals_.self_intersection;
  return clear;
}

}  // namespace advol
