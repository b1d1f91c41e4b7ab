#include "strategies/smoothing/quality_smoother.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/advance/fronts.h"
#include "core/mesh/renumber.h"
#include "core/ops/local_topology.h"
#include "core/advance/move_guard.h"
#include "core/interfaces/target_queries.h"
#include "core/quality/tet_quality.h"
#include "strategies/smoothing/surface_projector.h"

namespace advol {

QualitySmootherOptions QualitySmootherOptions::read(JsonOptions& in) {
  QualitySmootherOptions o;
  o.exponent = in.number("exponent", o.exponent, 0.5, 8.0);
  o.steps_per_vertex = in.integer("steps_per_vertex", o.steps_per_vertex, 1, 20);
  o.initial_step = in.number("initial_step", o.initial_step, 1e-3, 1.0);
  o.line_search_halvings = in.integer("line_search_halvings", o.line_search_halvings, 0, 30);
  o.smooth_boundary = in.boolean("smooth_boundary", o.smooth_boundary);
  o.front_fairing = in.number("front_fairing", o.front_fairing, 0.0, 1.0);
  o.fairing_fade_distance = in.number("fairing_fade_distance", o.fairing_fade_distance, 0.0, 100.0);
  o.skip_above = in.number("skip_above", o.skip_above, 0.0, 1.0);
  o.settle_gain = in.number("settle_gain", o.settle_gain, 0.0, 1.0);
  return o;
}

double star_energy(const TetMesh& mesh, const std::vector<int>& star, int v, const Vec3& p, double exponent) {
  double e = 0;
  for (int t : star) {
    const Tet& tet = mesh.tets[t];
    const Vec3* q[4];
    for (int i = 0; i < 4; ++i) q[i] = tet[i] == v ? &p : &mesh.positions[tet[i]];
    const double r = tet_mean_ratio(*q[0], *q[1], *q[2], *q[3]);
    if (!(r > 0)) return std::numeric_limits<double>::infinity();
    // The default exponent 2 without pow: the energy is evaluated for every trial step of every vertex.
    const double inverse = 1.0 / r;
    e += exponent == 2.0 ? inverse * inverse : std::pow(inverse, exponent);
  }
  return e;
}

Vec3 star_energy_gradient(const TetMesh& mesh, const std::vector<int>& star, int v, double exponent, double* energy) {
  // Per tet, E = r^-p with mean ratio r = 12 (9 V^2)^(1/3) / S (S: sum of squared edge lengths), so
  // dE/dx = -p E (2/3 dV/V - dS/S): one pass over the star instead of six for central differences.
  // The same pass sums star_energy's terms, from the same r, in the same order: its value to the bit.
  Vec3 g = Vec3::Zero();
  double e_sum = 0;
  if (energy) *energy = std::numeric_limits<double>::infinity();
  const Vec3& x = mesh.positions[v];
  for (int t : star) {
    const Tet& tet = mesh.tets[t];
    const Vec3* q[4];
    int iv = 0;
    for (int i = 0; i < 4; ++i) {
      q[i] = &mesh.positions[tet[i]];
      if (tet[i] == v) iv = i;
    }
    const Vec3 e1 = *q[1] - *q[0], e2 = *q[2] - *q[0], e3 = *q[3] - *q[0];
    const double v6 = e1.dot(e2.cross(e3));  // six times the signed volume
    // d(v6)/dq_i; the gradient at q0 is minus the sum of the other three.
    const Vec3 dv[4] = {-(e2.cross(e3) + e3.cross(e1) + e1.cross(e2)), e2.cross(e3), e3.cross(e1), e1.cross(e2)};
    double s = 0;
    Vec3 ds = Vec3::Zero();
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) s += (*q[a] - *q[b]).squaredNorm();
    for (int j = 0; j < 4; ++j)
      if (j != iv) ds += 2.0 * (x - *q[j]);
    const double r = tet_mean_ratio(v6 / 6.0, s);  // volume and edges as tet_mean_ratio computes them
    if (!(r > 0)) return Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
    const double inverse = 1.0 / r;
    e_sum += exponent == 2.0 ? inverse * inverse : std::pow(inverse, exponent);
    const double e = std::pow(r, -exponent);
    g += -exponent * e * ((2.0 / 3.0) * dv[iv] / v6 - ds / s);
  }
  if (energy) *energy = e_sum;
  return g;
}

namespace {

bool star_is_good(const TetMesh& mesh, const std::vector<int>& star, double threshold) {
  for (int t : star) {
    const Tet& q = mesh.tets[t];
    if (tet_mean_ratio_below(mesh.positions[q[0]], mesh.positions[q[1]], mesh.positions[q[2]], mesh.positions[q[3]], threshold))
      return false;
  }
  return true;
}

}  // namespace

void QualitySmoother::follow_renumbering(const TetMesh& mesh) {
  const TetMesh::Renumbering& r = mesh.last_renumbering();
  if (r.count == compactions_seen_) return;
  const size_t n = mesh.num_vertices();
  if (r.count == compactions_seen_ + 1) {  // one compact() since the last pass: the times move with the ids
    settled_at_ = renumbered(settled_at_, r.vertices, n, kNeverSettled);
    touched_at_ = renumbered(touched_at_, r.vertices, n, std::uint64_t{0});
  } else {  // after more than one (another mesh): nothing is known
    settled_at_.assign(n, kNeverSettled);
    touched_at_.assign(n, 0);
  }
  compactions_seen_ = r.count;
}

MoveStats QualitySmoother::smooth(TetMesh& mesh, MoveGuard& guard) {
  MoveStats stats;
  const BoundaryIndex& boundary = guard.boundary();
  // Boundary vertices go back onto the pre-pass boundary only when there is no T to keep them at
  // their distance from (below): build that snapshot only then.
  std::optional<SurfaceProjector> before;
  if (!target_) before.emplace(mesh, boundary);
  // What changed since the last pass ended (refinement, the advance, projections) touches the stars
  // it changed, all at one new time.
  follow_renumbering(mesh);
  settled_at_.resize(mesh.num_vertices(), kNeverSettled);
  touched_at_.resize(mesh.num_vertices(), 0);
  ++clock_;
  const std::vector<char> stale = last_pass_end_.stale_stars(mesh);  // all stale before the first pass
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (stale[v]) touched_at_[v] = clock_;
  const double p_exp = options_.exponent;
  const std::vector<double>* active = mesh.vertex_attributes.find("active");
  const std::vector<double>* distance = mesh.vertex_attributes.find("distance_to_target");
  std::vector<int> star;  // one buffer for every vertex's star: no allocation per vertex
  star.reserve(64);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (mesh.vertex_tet[v] == kNoTet) continue;
    const bool on_boundary = boundary.is_boundary_vertex(v);
    if (on_boundary && !options_.smooth_boundary) continue;
    const bool on_front = on_boundary && active && (*active)[v] > 0;
    // Off the front, a vertex whose line search found no lower energy when last visited, in a star
    // untouched since (no vertex of it moved, no tet of it changed), would find none again: skip it
    // (the same outcome, without the work; it passed the edge-length check below then, so it would now).
    if (!on_front && settled_at_[v] != kNeverSettled && touched_at_[v] <= settled_at_[v]) {
      ++skipped_settled_;
      continue;
    }
    settled_at_[v] = kNeverSettled;
    mesh.vertex_star(v, star);
    if (!on_front && options_.skip_above < 1 && star_is_good(mesh, star, options_.skip_above)) continue;
    const double h_edge = mean_star_edge_length(mesh, star, v);
    if (!(h_edge > 0)) continue;
    const Vec3 visited_at = mesh.positions[v];
    // Set once a trial step lowers the energy: from then on the guard decides, and its verdict
    // depends on the rest of the mesh, which the touch times do not cover.
    bool lowered_energy = false;
    if (on_front && options_.front_fairing > 0) {
      const std::vector<int> ring = boundary.boundary_neighbours(v);
      Vec3 mean = Vec3::Zero();
      for (int u : ring) mean += mesh.positions[u];
      mean /= static_cast<double>(ring.size());
      const double to_target = distance ? (*distance)[v] : 0.0;
      const double fade = options_.fairing_fade_distance > 0
                              ? std::clamp(to_target / (options_.fairing_fade_distance * h_edge), 0.0, 1.0) : 1.0;
      Vec3 pull = mean - mesh.positions[v];
      // Never backwards: the inward part of the pull is curvature flow, which shrinks a small front
      // faster than short advance steps can grow it. Valleys still come forward, peaks slide sideways.
      const Vec3 n = boundary_vertex_normal(mesh, boundary, v);
      if (pull.dot(n) < 0) pull -= pull.dot(n) * n;
      if (fade > 0)
        guard.move(v, mesh.positions[v] + fade * options_.front_fairing * pull, TargetCheck::kNoCrossing, stats);
    }
    const Vec3 normal = on_boundary ? boundary_vertex_normal(mesh, boundary, v) : Vec3::Zero();
    // Inactive boundary vertices keep their distance to T: back onto the offset of T through them.
    const bool keep_offset = on_boundary && !on_front && target_;
    const double offset = keep_offset ? target_->closest(mesh.positions[v]).distance : 0.0;
    auto constrain = [&](const Vec3& cand) -> Vec3 {
      if (!on_boundary || on_front) return cand;
      if (!keep_offset) return before->project(cand);
      const ClosestPoint c = target_->closest(cand);
      return c.distance > 0 ? Vec3(c.point + (offset / c.distance) * (cand - c.point)) : cand;
    };
    for (int step = 0; step < options_.steps_per_vertex; ++step) {
      const Vec3 x = mesh.positions[v];
      double e0;
      const Vec3 g = star_energy_gradient(mesh, star, v, p_exp, &e0);  // e0: star_energy at x
      if (!std::isfinite(e0) || !g.allFinite()) break;
      Vec3 dir = -g;
      if (on_boundary) dir -= dir.dot(normal) * normal;  // stay in the tangent plane
      const double len = dir.norm();
      if (!(len > 0)) break;
      dir /= len;
      double alpha = options_.initial_step * h_edge;
      if (!on_front && len * alpha < options_.settle_gain * e0) break;  // settled: see settle_gain
      bool moved = false;
      for (int k = 0; k <= options_.line_search_halvings && !moved; ++k, alpha *= 0.5) {
        const Vec3 cand = constrain(x + alpha * dir);
        if (star_energy(mesh, star, v, cand, p_exp) >= e0) continue;
        lowered_energy = true;
        if (keep_offset) {
          // The guard's own bisection would cut straight from x toward cand, off the offset surface
          // (toward T wherever T is concave); here a refused step is halved along the surface instead.
          if (cand == x) break;
          if (!guard.place(v, cand, TargetCheck::kNoCrossing)) continue;
          ++stats.accepted;
          moved = true;
          break;
        }
        const MoveOutcome o = guard.move(v, cand, on_boundary ? TargetCheck::kNoCrossing : TargetCheck::kNone, stats);
        moved = o != MoveOutcome::kUndone;
        if (!moved) break;  // refused for a reason the energy cannot see (intersection): give up here
      }
      if (!moved) break;
    }
    if (mesh.positions[v] != visited_at) {
      // v moved: every star holding v changed, now.
      ++clock_;
      for (int t : star)
        for (int u : mesh.tets[t]) touched_at_[u] = clock_;
    }
    if (!on_front && !lowered_energy) settled_at_[v] = clock_;
  }
  last_pass_end_.take(mesh);
  return stats;
}

}  // namespace advol
