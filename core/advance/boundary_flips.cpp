#include "core/advance/boundary_flips.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>
#include <vector>

#include "core/advance/lazy_index_rebuild.h"
#include "core/ops/flips.h"
#include "core/ops/local_topology.h"
#include "core/ops/ring_triangulation.h"
#include "core/quality/tet_quality.h"

namespace advol {
namespace {

// Edge removal programmes grow with the cube of the ring; larger rings at a boundary edge are rare.
constexpr int kMaxRingTets = 6;

struct Candidate {
  double angle_sum_deg;  // of the two angles opposite the edge
  int a, b;              // a < b
  bool operator<(const Candidate& o) const {
    return std::tie(o.angle_sum_deg, a, b) < std::tie(angle_sum_deg, o.a, o.b);  // largest sum first
  }
};

// Boundary edge ab as the index holds it now: its two faces and their third vertices.
struct EdgeFaces {
  bool found = false;
  int f = -1, g = -1;  // face ids
  int c = -1, d = -1;  // third vertices of f and g
};

int third_vertex(const Tri& t, int a, int b) {
  for (int u : t) if (u != a && u != b) return u;
  return -1;
}

EdgeFaces faces_of_edge(const BoundaryIndex& boundary, int a, int b) {
  EdgeFaces e;
  for (const int* f = boundary.umbrella_begin(a); f != boundary.umbrella_end(a); ++f) {
    const Tri& t = boundary.face(*f);
    if (std::find(t.begin(), t.end(), b) == t.end()) continue;
    if (e.f < 0) { e.f = *f; e.c = third_vertex(t, a, b); }
    else if (e.g < 0) { e.g = *f; e.d = third_vertex(t, a, b); }
    else return {};  // more than two: not a manifold edge
  }
  e.found = e.g >= 0;
  return e;
}

Vec3 unit_normal(const std::vector<Vec3>& p, const Tri& t) {
  return (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]).normalized();
}

// The sum of the angles opposite ab if it is a candidate under the options, else a negative value.
double candidate_angle_sum(const TetMesh& mesh, const BoundaryIndex& boundary, int a, int b, const EdgeFaces& e,
                           const BoundaryFlipOptions& o) {
  const std::vector<Vec3>& p = mesh.positions;
  const double sum = angle_at_deg(p[e.c], p[a], p[b]) + angle_at_deg(p[e.d], p[a], p[b]);
  if (!(sum > o.min_angle_sum_deg)) return -1;
  const double cosine = unit_normal(p, boundary.face(e.f)).dot(unit_normal(p, boundary.face(e.g)));
  if (!(cosine >= std::cos(o.max_normal_angle_deg * M_PI / 180.0))) return -1;  // NaN: degenerate, no
  return sum;
}

std::vector<Candidate> find_candidates(const TetMesh& mesh, const BoundaryIndex& boundary, const BoundaryFlipOptions& o) {
  std::vector<Candidate> out;
  for (int f = 0; f < boundary.num_faces(); ++f) {
    const Tri& t = boundary.face(f);
    for (int k = 0; k < 3; ++k) {
      const int a = std::min(t[k], t[(k + 1) % 3]), b = std::max(t[k], t[(k + 1) % 3]);
      const EdgeFaces e = faces_of_edge(boundary, a, b);
      if (!e.found || std::min(e.f, e.g) != f) continue;  // each edge once, from its first face
      const double sum = candidate_angle_sum(mesh, boundary, a, b, e, o);
      if (sum >= 0) out.push_back({sum, a, b});
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

Box3 box_of(const TetMesh& mesh, std::initializer_list<int> vertices) {
  Box3 box;
  for (int v : vertices) box.extend(mesh.positions[v]);
  return box;
}

}  // namespace

BoundaryFlipStats flip_boundary_edges(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& target,
                                      const BoundaryFlipOptions& options) {
  BoundaryFlipStats stats;
  if (!(options.max_normal_angle_deg > 0)) return stats;
  const std::vector<Candidate> candidates = find_candidates(mesh, guard.boundary(), options);
  stats.candidates = static_cast<long long>(candidates.size());
  LazyIndexRebuild index(guard);  // a flip's faces all lie in the box of a, b, c and d
  const BoundaryIndex& boundary = guard.boundary();
  auto centroid_distance = [&](const Tri& t) { return target.closest(centroid(mesh.positions, t)).distance; };
  for (const Candidate& k : candidates) {
    const int a = k.a, b = k.b;
    index.refresh_if_meets(box_of(mesh, {a, b}));  // a's umbrella as it is now
    if (!boundary.is_boundary_vertex(a)) continue;
    EdgeFaces e = faces_of_edge(boundary, a, b);
    if (!e.found) continue;  // an earlier flip removed the edge
    const Box3 footprint = box_of(mesh, {a, b, e.c, e.d});
    index.refresh_if_meets(footprint);  // the faces near the new ones as they are now
    e = faces_of_edge(boundary, a, b);
    // An earlier flip nearby may have changed the faces: judged again as they are.
    if (!e.found || candidate_angle_sum(mesh, boundary, a, b, e, options) < 0) continue;

    const EdgeRing ring = edge_ring(mesh, a, b);
    if (!ring.ok || ring.closed || static_cast<int>(ring.tets.size()) < 2 ||
        static_cast<int>(ring.tets.size()) > kMaxRingTets || std::minmax(ring.ring.front(), ring.ring.back()) != std::minmax(e.c, e.d) ||
        edge_exists(mesh, e.c, e.d)) {
      ++stats.refused_topology;
      continue;
    }
    double before = 1;
    for (int t : ring.tets) {
      const Tet& v = mesh.tets[t];
      before = std::min(before, tet_mean_ratio(mesh.positions[v[0]], mesh.positions[v[1]], mesh.positions[v[2]], mesh.positions[v[3]]));
    }
    const RingTriangulation best = best_ring_triangulation(mesh, a, b, ring.ring);
    const bool gains = best.worst > before + options.min_gain;
    const bool good_enough = options.accept_mean_ratio > 0 && best.worst >= options.accept_mean_ratio;
    if (!gains && !good_enough) { ++stats.refused_quality; continue; }

    // The ring runs from one boundary face's third vertex to the other's: the new faces hold both.
    const int r0 = ring.ring.front(), rn = ring.ring.back();
    const std::vector<int> removed = {e.f, e.g};
    const std::vector<Tri> added = {Tri{a, r0, rn}, Tri{b, rn, r0}};
    // Where the front stopped short of T the old faces are farther already: no farther than they were.
    const double allowed = std::max({options.max_face_distance, centroid_distance(boundary.face(e.f)),
                                     centroid_distance(boundary.face(e.g))});
    if (centroid_distance(added[0]) > allowed || centroid_distance(added[1]) > allowed) { ++stats.refused_distance; continue; }
    if (!guard.replacement_keeps_boundary_embedded(removed, added) ||
        (options.avoid_target && !guard.triangles_avoid_target(added))) {
      ++stats.refused_intersection;
      continue;
    }
    if (!flip_edge_removal(mesh, a, b, best.triangles)) { ++stats.refused_topology; continue; }
    ++stats.applied;
    index.record_change(footprint);
  }
  index.finish();
  return stats;
}

}  // namespace advol
