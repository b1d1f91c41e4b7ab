#include "core/validate/self_intersections.h"

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/geometry/aabb_tree.h"
#include "core/geometry/predicates.h"

namespace advol {
namespace {

// True if p and q (and r) are strictly on the same side of the plane through t0, t1, t2 (false if
// that triangle is flat).
bool strictly_one_side(const Vec3& t0, const Vec3& t1, const Vec3& t2, const Vec3& p, const Vec3& q) {
  const int sp = orient3d(t0, t1, t2, p);
  return sp != 0 && sp == orient3d(t0, t1, t2, q);
}
bool strictly_one_side(const Vec3& t0, const Vec3& t1, const Vec3& t2, const Vec3& p, const Vec3& q, const Vec3& r) {
  return strictly_one_side(t0, t1, t2, p, q) && orient3d(t0, t1, t2, r) == orient3d(t0, t1, t2, p);
}

bool faces_intersect(const std::vector<Vec3>& v, const Tri& a, const Tri& b) {
  int in_a[3], in_b[3], shared = 0;  // local positions of the shared vertex indices
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a[i] == b[j]) { in_a[shared] = i; in_b[shared] = j; ++shared; }
  switch (shared) {
    case 0:
      // Same exact shortcut: a triangle strictly on one side of the other's plane misses it.
      if (strictly_one_side(v[a[0]], v[a[1]], v[a[2]], v[b[0]], v[b[1]], v[b[2]]) ||
          strictly_one_side(v[b[0]], v[b[1]], v[b[2]], v[a[0]], v[a[1]], v[a[2]]))
        return false;
      return triangles_intersect(v[a[0]], v[a[1]], v[a[2]], v[b[0]], v[b[1]], v[b[2]]);
    case 1: {
      const int i = in_a[0], j = in_b[0];
      const Vec3 &s = v[a[i]], &a1 = v[a[(i + 1) % 3]], &a2 = v[a[(i + 2) % 3]];
      const Vec3 &b1 = v[b[(j + 1) % 3]], &b2 = v[b[(j + 2) % 3]];
      // Exact shortcut for the common case (neighbours in a fan): if b1 and b2 lie strictly on one
      // side of A's plane, every point of B but s is off that plane, so A and B meet only at s.
      if (strictly_one_side(s, a1, a2, b1, b2) || strictly_one_side(s, b1, b2, a1, a2)) return false;
      return triangles_sharing_vertex_intersect(s, a1, a2, b1, b2);
    }
    case 2: {
      const int opposite_a = 3 - in_a[0] - in_a[1], opposite_b = 3 - in_b[0] - in_b[1];
      return triangles_sharing_edge_overlap(v[a[in_a[0]]], v[a[in_a[1]]], v[a[opposite_a]], v[b[opposite_b]]);
    }
    default:
      return true;  // the same three vertices: the faces coincide
  }
}

}  // namespace

SelfIntersections find_self_intersections(const std::vector<Vec3>& vertices, const std::vector<Tri>& faces,
                                          const std::vector<char>& usable, int sample_size) {
  std::vector<int> ids;  // the faces taking part, in increasing order
  ids.reserve(faces.size());
  for (size_t f = 0; f < faces.size(); ++f) {
    const Tri& t = faces[f];
    if (usable[f] && t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) ids.push_back(static_cast<int>(f));
  }
  std::vector<Box3> boxes(ids.size());
  for (size_t k = 0; k < ids.size(); ++k)
    for (int v : faces[ids[k]]) boxes[k].extend(vertices[v]);
  const AabbTree tree(boxes);

  // Each pair is tested once, by its lower member; per-face counts keep the total deterministic.
  auto partners = [&](int k, std::vector<int>* out) {
    int n = 0;
    tree.for_each_overlap(boxes[k], [&](int m) {
      if (m > k && faces_intersect(vertices, faces[ids[k]], faces[ids[m]])) {
        ++n;
        if (out) out->push_back(m);
      }
      return true;
    });
    return n;
  };
  std::vector<int> count(ids.size(), 0);
  tbb::parallel_for(tbb::blocked_range<int>(0, static_cast<int>(ids.size()), 256), [&](const tbb::blocked_range<int>& r) {
    for (int k = r.begin(); k != r.end(); ++k) count[k] = partners(k, nullptr);
  });

  SelfIntersections result;
  for (int c : count) result.pairs += c;
  std::vector<int> found;
  for (int k = 0; k < static_cast<int>(ids.size()) && static_cast<int>(result.sample.size()) < sample_size; ++k) {
    if (!count[k]) continue;
    found.clear();
    partners(k, &found);
    std::sort(found.begin(), found.end());
    for (int m : found) {
      if (static_cast<int>(result.sample.size()) >= sample_size) break;
      result.sample.push_back({ids[k], ids[m]});
    }
  }
  return result;
}

}  // namespace advol
