#include "core/advance/ear_closing.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

#include "core/geometry/predicates.h"
#include "core/ops/boundary_peel.h"
#include "core/ops/edge_collapse.h"
#include "core/quality/mesh_quality.h"

namespace advol {
namespace {

struct Ear {
  double angle_deg;
  int x, y, p, q;    // faces (x, y, p) and (y, x, q), outward
  BoundaryFace f1, f2;  // the tets behind them
  int index1, index2;   // their ids in the guard's boundary index
};

// The exterior angle at edge xy between the outward faces (x, y, p) and (y, x, q), if the edge is
// concave (q on the outer side of xyp); a negative value otherwise. Floating point: it only ranks
// candidates; validity is decided by the exact tests.
double exterior_angle_deg(const Vec3& x, const Vec3& y, const Vec3& p, const Vec3& q) {
  const Vec3 n1 = (y - x).cross(p - x);
  if (n1.dot(q - x) <= 0) return -1;
  const Vec3 e = (y - x).normalized();
  const Vec3 u = (p - x) - e * e.dot(p - x), w = (q - x) - e * e.dot(q - x);
  const double nu = u.norm(), nw = w.norm();
  if (!(nu > 0 && nw > 0)) return -1;
  return std::acos(std::clamp(u.dot(w) / (nu * nw), -1.0, 1.0)) * 180.0 / M_PI;
}

std::vector<Ear> find_ears(const TetMesh& mesh, const BoundaryIndex& boundary, const EarClosing& o) {
  std::vector<Ear> ears;
  for (int f = 0; f < boundary.num_faces(); ++f) {
    const Tri& t = boundary.face(f);
    for (int k = 0; k < 3; ++k) {
      const int x = t[k], y = t[(k + 1) % 3], p = t[(k + 2) % 3];
      if (x > y) continue;  // each edge once: from the face where it runs from the smaller id
      for (const int* g = boundary.umbrella_begin(x); g != boundary.umbrella_end(x); ++g) {
        const Tri& s = boundary.face(*g);
        for (int j = 0; j < 3; ++j) {
          if (s[j] != y || s[(j + 1) % 3] != x) continue;  // the face running y -> x
          const int q = s[(j + 2) % 3];
          const double angle = exterior_angle_deg(mesh.positions[x], mesh.positions[y], mesh.positions[p], mesh.positions[q]);
          if (q == p || angle < 0 || angle >= o.max_angle_deg) continue;
          ears.push_back({angle, x, y, p, q, boundary.source(f), boundary.source(*g), f, *g});
        }
      }
    }
  }
  std::sort(ears.begin(), ears.end(), [](const Ear& a, const Ear& b) {
    return std::tie(a.angle_deg, a.x, a.y) < std::tie(b.angle_deg, b.x, b.y);
  });
  return ears;
}

void glue(TetMesh& mesh, int t, int local, const BoundaryFace& behind) {
  mesh.neighbours[t][local] = behind.tet;
  mesh.neighbours[behind.tet][behind.local] = t;
}

// Adds tet xypq behind the ear's two faces and glues it to the tets there; returns its slot.
int add_ear_tet(TetMesh& mesh, const Ear& e) {
  const int t = mesh.add_tet({e.x, e.y, e.p, e.q});  // q above xyp: positive if the caller checked
  // Local face 3 (opposite q) is (x, p, y): face f1 seen from the new tet; local face 2 (opposite p)
  // is (x, y, q): face f2 seen from it.
  glue(mesh, t, 3, e.f1);
  glue(mesh, t, 2, e.f2);
  return t;
}

// The boundary face running u -> v -> w (in any rotation), as its id in the index; -1 if none.
int find_face(const BoundaryIndex& boundary, int u, int v, int w) {
  for (const int* f = boundary.umbrella_begin(u); f != boundary.umbrella_end(u); ++f) {
    const Tri& t = boundary.face(*f);
    for (int k = 0; k < 3; ++k)
      if (t[k] == u && t[(k + 1) % 3] == v && t[(k + 2) % 3] == w) return *f;
  }
  return -1;
}

// A pit (see the header): the ear tet's new face (x, q, p) or (y, p, q) is already on M's boundary,
// turned the other way, as the third face of x's or y's umbrella; the ear tet then covers it too.
struct Pit {
  int face_x = -1, face_y = -1;  // ids in the guard's index of (x, p, q) and (y, q, p); -1: none
  bool any() const { return face_x >= 0 || face_y >= 0; }
};

Pit find_pit(const BoundaryIndex& boundary, const Ear& e) {
  return {find_face(boundary, e.x, e.p, e.q), find_face(boundary, e.y, e.q, e.p)};
}

Box3 box_of(const TetMesh& mesh, const std::vector<int>& tets) {
  Box3 box;
  for (int t : tets)
    for (int v : mesh.tets[t]) box.extend(mesh.positions[v]);
  return box;
}

enum class Merge { kMerged, kRefused, kDeferred };

// Merges the fold of a flat ear (see the header): the ear tet goes in, its edge pq is collapsed, and
// the ear tet goes with it. `changed` holds the boxes of what this pass changed already (the guard's
// boundary index is not updated within a pass); the merge's own box is added to it.
Merge merge_fold(TetMesh& mesh, MoveGuard& guard, const Ear& e, const EarClosing& o, std::vector<Box3>& changed) {
  if ((mesh.positions[e.p] - mesh.positions[e.q]).norm() > (mesh.positions[e.x] - mesh.positions[e.y]).norm())
    return Merge::kRefused;
  const int ear = add_ear_tet(mesh, e);  // topology only: it may be flat or inverted, and never stays
  auto refuse = [&](Merge m) {
    peel_boundary_tet(mesh, ear);  // two boundary faces whose opposite edge xy is interior now: always allowed
    return m;
  };
  CollapsePlan best;
  int keep = -1, remove = -1;
  double best_quality = o.merge_min_scaled_jacobian;
  for (const auto& [k, r] : {std::pair{e.p, e.q}, std::pair{e.q, e.p}}) {
    CollapsePlan plan = plan_edge_collapse(mesh, k, r);
    if (!plan.feasible()) continue;
    const double worst = worst_scaled_jacobian(mesh, plan.new_tets);
    if (worst >= best_quality) {
      best = std::move(plan);
      best_quality = worst;
      keep = k;
      remove = r;
    }
  }
  if (keep < 0) return refuse(Merge::kRefused);
  const Box3 box = box_of(mesh, best.old_tets);  // the star of `remove`: every face that changes
  if (overlaps_any(changed, box)) return refuse(Merge::kDeferred);
  // In the guard's index (as before the ear tet): the faces around `remove` go, and so does the ear
  // face of `keep`, glued to the one of `remove`; the others come back with `keep` in its place.
  const BoundaryIndex& boundary = guard.boundary();
  const int keep_face = keep == e.p ? e.index1 : e.index2, remove_face = keep == e.p ? e.index2 : e.index1;
  std::vector<int> removed(boundary.umbrella_begin(remove), boundary.umbrella_end(remove));
  removed.push_back(keep_face);
  std::vector<Tri> added;
  for (const int* f = boundary.umbrella_begin(remove); f != boundary.umbrella_end(remove); ++f) {
    if (*f == remove_face) continue;
    Tri t = boundary.face(*f);
    std::replace(t.begin(), t.end(), remove, keep);
    added.push_back(t);
  }
  if (!guard.replacement_keeps_boundary_embedded(removed, added) || !guard.triangles_avoid_target(added))
    return refuse(Merge::kRefused);
  apply_edge_collapse(mesh, best);
  changed.push_back(box);
  return Merge::kMerged;
}

}  // namespace

EarClosingStats close_boundary_ears(TetMesh& mesh, MoveGuard& guard, const EarClosing& o) {
  EarClosingStats stats;
  if (o.max_angle_deg <= 0) return stats;
  for (int pass = 0; pass < o.max_passes; ++pass) {
    const std::vector<Ear> ears = find_ears(mesh, guard.boundary(), o);
    stats.candidates += static_cast<long long>(ears.size());
    std::vector<Box3> changed;  // the index is not updated within a pass: later ears keep clear
    long long closed = 0, merged = 0;
    for (const Ear& e : ears) {
      const Vec3 &x = mesh.positions[e.x], &y = mesh.positions[e.y], &p = mesh.positions[e.p], &q = mesh.positions[e.q];
      Box3 box;
      for (const Vec3* c : {&x, &y, &p, &q}) box.extend(*c);
      if (overlaps_any(changed, box)) continue;
      const bool pq_is_edge = !mesh.edge_shell(e.p, e.q).empty();  // pq would carry four boundary faces
      if (orient3d(x, y, p, q) <= 0 || tet_scaled_jacobian(x, y, p, q) < o.min_scaled_jacobian) {
        const Merge m = o.merge_min_scaled_jacobian > 0 && !pq_is_edge ? merge_fold(mesh, guard, e, o, changed) : Merge::kRefused;
        if (m == Merge::kMerged) ++merged;
        else if (m == Merge::kRefused) ++stats.refused_shape;
        continue;
      }
      const Pit pit = pq_is_edge && o.fill_pits ? find_pit(guard.boundary(), e) : Pit{};
      if (pq_is_edge && !pit.any()) {
        ++stats.refused_topology;
        continue;
      }
      std::vector<int> covered = {e.index1, e.index2};
      std::vector<Tri> exposed;
      if (pit.face_x >= 0) covered.push_back(pit.face_x);
      else exposed.push_back({e.x, e.q, e.p});
      if (pit.face_y >= 0) covered.push_back(pit.face_y);
      else exposed.push_back({e.y, e.p, e.q});
      if (!guard.replacement_keeps_boundary_embedded(covered, exposed)) {
        ++stats.refused_boundary;
        continue;
      }
      if (!guard.triangles_avoid_target(exposed)) {
        ++stats.refused_target;
        continue;
      }
      const int t = add_ear_tet(mesh, e);
      // Local face 1 (opposite y) is (x, q, p), local face 0 (opposite x) is (y, p, q).
      if (pit.face_x >= 0) glue(mesh, t, 1, guard.boundary().source(pit.face_x));
      if (pit.face_y >= 0) glue(mesh, t, 0, guard.boundary().source(pit.face_y));
      stats.pits += pit.any();
      changed.push_back(box);
      ++closed;
    }
    stats.closed += closed;
    stats.merged += merged;
    if (closed + merged == 0) break;
    guard.rebuild();
  }
  return stats;
}

}  // namespace advol
