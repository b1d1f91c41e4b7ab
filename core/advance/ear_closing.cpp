#include "core/advance/ear_closing.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

#include "core/geometry/predicates.h"
#include "core/quality/tet_quality.h"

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

// Adds tet xypq behind the ear's two faces and glues it to the tets there.
void add_ear_tet(TetMesh& mesh, const Ear& e) {
  const int t = mesh.add_tet({e.x, e.y, e.p, e.q});  // q above xyp: positive (checked by the caller)
  // Local face 3 (opposite q) is (x, p, y): face f1 seen from the new tet; local face 2 (opposite p)
  // is (x, y, q): face f2 seen from it.
  mesh.neighbours[t][3] = e.f1.tet;
  mesh.neighbours[e.f1.tet][e.f1.local] = t;
  mesh.neighbours[t][2] = e.f2.tet;
  mesh.neighbours[e.f2.tet][e.f2.local] = t;
}

}  // namespace

EarClosingStats close_boundary_ears(TetMesh& mesh, MoveGuard& guard, const EarClosing& o) {
  EarClosingStats stats;
  if (o.max_angle_deg <= 0) return stats;
  for (int pass = 0; pass < o.max_passes; ++pass) {
    const std::vector<Ear> ears = find_ears(mesh, guard.boundary(), o);
    stats.candidates += static_cast<long long>(ears.size());
    std::vector<Box3> changed;  // the index is not updated within a pass: later ears keep clear
    long long closed = 0;
    for (const Ear& e : ears) {
      const Vec3 &x = mesh.positions[e.x], &y = mesh.positions[e.y], &p = mesh.positions[e.p], &q = mesh.positions[e.q];
      Box3 box;
      for (const Vec3* c : {&x, &y, &p, &q}) box.extend(*c);
      if (std::any_of(changed.begin(), changed.end(), [&](const Box3& c) { return c.overlaps(box); })) continue;
      if (orient3d(x, y, p, q) <= 0 || tet_scaled_jacobian(x, y, p, q) < o.min_scaled_jacobian) {
        ++stats.refused_shape;
        continue;
      }
      if (!mesh.edge_shell(e.p, e.q).empty()) {  // pq would carry four boundary faces
        ++stats.refused_topology;
        continue;
      }
      const std::vector<Tri> exposed = {{e.x, e.q, e.p}, {e.y, e.p, e.q}};
      if (!guard.replacement_keeps_boundary_embedded({e.index1, e.index2}, exposed)) {
        ++stats.refused_boundary;
        continue;
      }
      if (!guard.triangles_avoid_target(exposed)) {
        ++stats.refused_target;
        continue;
      }
      add_ear_tet(mesh, e);
      changed.push_back(box);
      ++closed;
    }
    stats.closed += closed;
    if (closed == 0) break;
    guard.rebuild();
  }
  return stats;
}

}  // namespace advol
