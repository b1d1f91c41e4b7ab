#include "core/ops/quality_flips.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "core/ops/flips.h"
#include "core/ops/local_topology.h"
#include "core/ops/ring_triangulation.h"
#include "core/ops/tet_scan.h"
#include "core/ops/touch_clock.h"
#include "core/quality/tet_quality.h"

namespace advol {
namespace {

// Edge removal looks at rings of up to this many tets: larger rings are rare in a graded mesh, and
// the programme's cost grows with the cube of the ring.
constexpr int kMaxRemovalRing = 7;

// Mean ratio without its sign: candidates are scored before the flip checks orientation exactly.
double shape(const TetMesh& m, int a, int b, int c, int d) {
  return std::abs(tet_mean_ratio(m.positions[a], m.positions[b], m.positions[c], m.positions[d]));
}

double tet_shape(const TetMesh& m, int t) {
  const Tet& v = m.tets[t];
  return tet_mean_ratio(m.positions[v[0]], m.positions[v[1]], m.positions[v[2]], m.positions[v[3]]);
}

bool shape_below(const TetMesh& m, int t, double threshold) {
  const Tet& v = m.tets[t];
  return tet_mean_ratio_below(m.positions[v[0]], m.positions[v[1]], m.positions[v[2]], m.positions[v[3]], threshold);
}

double min_shape(const TetMesh& m, const std::vector<int>& tets) {
  double q = 1;
  for (int t : tets) q = std::min(q, tet_shape(m, t));
  return q;
}

// The tets a flip makes, as vertex quadruples (either orientation): scored by worst_shape before the
// flip, checked against the floors (keep_floors), then made by the flip itself.
using Quad = std::array<int, 4>;

// The 3-2 flip of edge ab (its link ring x of 3 vertices, in ring order).
std::array<Quad, 2> tets_32(int a, int b, const std::vector<int>& x) {
  return {{{x[0], x[1], x[2], a}, {x[0], x[1], x[2], b}}};
}

// The 4-4 flip of edge ab onto the diagonal x[k] x[k + 2] of its link ring x.
std::array<Quad, 4> tets_44(int a, int b, const std::vector<int>& x, int k) {
  const int c = x[k], d = x[k + 2], p = x[k + 1], q = x[(k + 3) % 4];
  return {{{c, d, a, p}, {c, d, p, b}, {c, d, b, q}, {c, d, q, a}}};
}

// The 2-3 flip of face f, between apexes p and q.
std::array<Quad, 3> tets_23(const std::array<int, 3>& f, int p, int q) {
  return {{{f[0], f[1], p, q}, {f[1], f[2], p, q}, {f[2], f[0], p, q}}};
}

// The removal of edge ab by a triangulation of its link ring x (ring indices, best_ring_triangulation's).
std::vector<Quad> tets_of_removal(int a, int b, const std::vector<int>& x, const std::vector<std::array<int, 3>>& triangles) {
  std::vector<Quad> tets;
  for (const auto& tri : triangles) {
    tets.push_back({a, x[tri[0]], x[tri[1]], x[tri[2]]});
    tets.push_back({b, x[tri[0]], x[tri[2]], x[tri[1]]});
  }
  return tets;
}

template <class Quads>
double worst_shape(const TetMesh& m, const Quads& tets) {
  double q = std::numeric_limits<double>::infinity();
  for (const Quad& t : tets) q = std::min(q, shape(m, t[0], t[1], t[2], t[3]));
  return q;
}

// The worst shape the 3-2 flip of edge ab leaves.
double after_32(const TetMesh& m, int a, int b, const std::vector<int>& x) { return worst_shape(m, tets_32(a, b, x)); }

// The worst shape the 4-4 flip of edge ab onto the diagonal x[k] x[k + 2] leaves.
double after_44(const TetMesh& m, int a, int b, const std::vector<int>& x, int k) {
  return worst_shape(m, tets_44(a, b, x, k));
}

// Whether a flip of edge ab could gain, judged on the ring found by walking from the tet: the same
// cycle as edge_ring's, started elsewhere, so the same tets up to the order of their vertices, hence
// a margin far above rounding. Most edges tried gain nothing; this spares them the star search
// edge_ring makes (which fixes where the ring starts, and so which 4-4 diagonal is tried first).
bool flip_may_gain(const TetMesh& m, int a, int b, const EdgeRing& w, const QualityFlipOptions& o) {
  const double bar = min_shape(m, w.tets) + o.min_gain - 1e-9;
  const std::vector<int>& x = w.ring;
  if (x.size() == 3) return after_32(m, a, b, x) > bar;
  if (x.size() == 4) return after_44(m, a, b, x, 0) > bar || after_44(m, a, b, x, 1) > bar;
  return o.edge_removal && best_ring_triangulation(m, a, b, x).worst > bar;
}

// Whether every tet of `tets` reaches the options' floors.
template <class Quads>
bool keep_floors(const TetMesh& m, const Quads& tets, const QualityFlipOptions& o) {
  if (!(o.min_scaled_jacobian > 0) && !(o.min_dihedral_deg > 0)) return true;
  for (const Quad& q : tets) {
    const Vec3 &a = m.positions[q[0]], &b = m.positions[q[1]];
    const Vec3* c = &m.positions[q[2]];
    const Vec3* d = &m.positions[q[3]];
    if ((b - a).cross(*c - a).dot(*d - a) < 0) std::swap(c, d);  // the scaled Jacobian wants it positive
    if (o.min_scaled_jacobian > 0 && tet_scaled_jacobian(a, b, *c, *d) < o.min_scaled_jacobian) return false;
    if (o.min_dihedral_deg > 0 && tet_min_dihedral_deg(a, b, *c, *d) < o.min_dihedral_deg) return false;
  }
  return true;
}

struct FlipTry {
  OpResult applied;        // the flip made, if any
  bool refused = false;    // a flip with enough gain was refused: its duplicate checks look beyond t's stars
};

// Tries the flips around tet t; returns the first one applied.
FlipTry improve_around(TetMesh& m, int t, const QualityFlipOptions& o, QualityFlipStats& s, EdgeRing& walked) {
  FlipTry out;
  // Keeps a flip's result: true when it was applied (the caller stops there).
  auto took = [&out](OpResult r) {
    if (!r) { out.refused = true; return false; }
    out.applied = std::move(r);
    return true;
  };
  const Tet v = m.tets[t];
  for (const auto& e : kTetEdge) {
    const int a = v[e[0]], b = v[e[1]];
    const int largest = o.edge_removal ? kMaxRemovalRing : 4;  // only closed rings of 3 to `largest` tets flip here
    walk_edge_ring(m, t, a, b, largest, walked);
    if (!walked.closed || walked.tets.size() < 3) continue;
    if (!flip_may_gain(m, a, b, walked, o)) continue;
    const EdgeRing r = edge_ring(m, a, b);
    if (!r.ok || !r.closed) continue;
    const double before = min_shape(m, r.tets);
    const std::vector<int>& x = r.ring;
    if (r.tets.size() == 3) {
      const auto made = tets_32(a, b, x);
      if (worst_shape(m, made) > before + o.min_gain && keep_floors(m, made, o) && took(flip_32(m, a, b))) {
        ++s.flips_32;
        return out;
      }
    } else if (r.tets.size() == 4) {
      for (int k = 0; k < 2; ++k) {
        const auto made = tets_44(a, b, x, k);
        if (worst_shape(m, made) > before + o.min_gain && keep_floors(m, made, o) && took(flip_44(m, a, b, x[k], x[k + 2]))) {
          ++s.flips_44;
          return out;
        }
      }
    } else if (o.edge_removal) {
      const RingTriangulation best = best_ring_triangulation(m, a, b, x);
      if (best.worst > before + o.min_gain && keep_floors(m, tets_of_removal(a, b, x, best.triangles), o) &&
          took(flip_edge_removal(m, a, b, best.triangles))) {
        ++s.edge_removals;
        return out;
      }
    }
  }
  for (int i = 0; i < 4; ++i) {
    const int n = m.neighbours[t][i];
    if (n == kNoTet) continue;
    const auto f = m.face_vertices(t, i);
    const int p = v[i];
    int q = -1;
    for (int u : m.tets[n]) if (u != f[0] && u != f[1] && u != f[2]) q = u;
    if (q < 0) continue;
    const double before = std::min(tet_shape(m, t), tet_shape(m, n));
    const auto made = tets_23(f, p, q);
    if (!(worst_shape(m, made) > before + o.min_gain)) continue;
    if (!keep_floors(m, made, o)) continue;
    // An edge p-q elsewhere would be duplicated: a walk of p's star, so only for a flip worth making.
    if (edge_exists(m, p, q)) continue;
    if (took(flip_23(m, t, i))) { ++s.flips_23; return out; }
  }
  return out;
}

}  // namespace

QualityFlipStats improve_by_flips(TetMesh& mesh, const QualityFlipOptions& o, QualityFlipMemory* memory) {
  QualityFlipStats s;
  // A tet whose try found no flip is tried again only once a flip touched one of its vertices.
  TouchClock clock(mesh.num_vertices());
  std::vector<std::uint64_t> failed_at(mesh.tets.size(), TouchClock::kNever);
  if (memory && (memory->threshold != o.threshold || memory->min_gain != o.min_gain || memory->edge_removal != o.edge_removal ||
                 memory->min_scaled_jacobian != o.min_scaled_jacobian || memory->min_dihedral_deg != o.min_dihedral_deg)) {
    memory->snapshot.forget();  // made with other options: nothing it remembers holds
    memory->fruitless.clear();
  }
  if (memory && memory->snapshot.taken()) {
    // Fruitless tries of the last call on stars that are as they were then stand from the start
    // (time 0: any touch in this call is later).
    const std::vector<char> stale = memory->snapshot.stale_stars(mesh);
    for (int then : memory->fruitless) {
      const int t = memory->snapshot.tet_now(mesh, then);  // compact() may have moved it
      if (t < 0 || !mesh.alive(t)) continue;
      if (!any_flagged(mesh.tets[t], stale)) {
        failed_at[t] = 0;
        ++s.remembered;
      }
    }
  }
  EdgeRing walked;  // improve_around's scratch ring, reused for every edge it tries
  for (int pass = 0; pass < o.max_passes; ++pass) {
    ++s.passes;
    const long long before = s.total();
    const std::vector<int> bad = scan_live_tets<int>(mesh, [&](int t, std::vector<int>& found) {
      if (shape_below(mesh, t, o.threshold)) found.push_back(t);
    });
    failed_at.resize(mesh.tets.size(), TouchClock::kNever);  // 2-3 flips add slots
    for (int t : bad) {
      if (!mesh.alive(t) || !shape_below(mesh, t, o.threshold)) continue;
      if (clock.untouched_since(mesh.tets[t], failed_at[t])) continue;  // nothing around it changed
      const std::uint64_t when = clock.now();
      const FlipTry f = improve_around(mesh, t, o, s, walked);
      if (f.applied) clock.touch(mesh, f.applied.new_tets);
      failed_at[t] = f.applied || f.refused ? TouchClock::kNever : when;
    }
    if (s.total() == before) break;
  }
  if (memory) {
    memory->threshold = o.threshold;
    memory->min_gain = o.min_gain;
    memory->edge_removal = o.edge_removal;
    memory->min_scaled_jacobian = o.min_scaled_jacobian;
    memory->min_dihedral_deg = o.min_dihedral_deg;
    memory->fruitless.clear();
    for (int t = 0; t < static_cast<int>(failed_at.size()) && t < mesh.tet_slots(); ++t)
      if (mesh.alive(t) && clock.untouched_since(mesh.tets[t], failed_at[t])) memory->fruitless.push_back(t);
    memory->snapshot.take(mesh);
  }
  return s;
}

}  // namespace advol
