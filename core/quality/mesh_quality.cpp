#include "core/quality/mesh_quality.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/geometry/predicates.h"

namespace advol {

std::vector<TetQuality> per_tet_quality(const TetMesh& mesh) {
  std::vector<TetQuality> q(mesh.tet_slots());
  tbb::parallel_for(tbb::blocked_range<int>(0, mesh.tet_slots()), [&](const tbb::blocked_range<int>& r) {
    for (int t = r.begin(); t != r.end(); ++t) {
      if (!mesh.alive(t)) continue;
      const Tet& v = mesh.tets[t];
      q[t] = tet_quality(mesh.positions[v[0]], mesh.positions[v[1]], mesh.positions[v[2]], mesh.positions[v[3]]);
    }
  });
  return q;
}

namespace {

long vertices_used(const TetMesh& mesh, const std::vector<int>& live) {
  std::vector<char> used(mesh.num_vertices(), 0);
  for (int t : live) for (int v : mesh.tets[t]) used[v] = 1;
  long count = 0;
  for (char u : used) count += u;
  return count;
}

// Calls measure(k, a, b, c, d) with the corners of the k-th live tet, in parallel.
template <class Measure>
void measure_live_tets(const TetMesh& mesh, const std::vector<int>& live, Measure measure) {
  tbb::parallel_for(tbb::blocked_range<size_t>(0, live.size()), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t k = r.begin(); k != r.end(); ++k) {
      const Tet& v = mesh.tets[live[k]];
      measure(k, mesh.positions[v[0]], mesh.positions[v[1]], mesh.positions[v[2]], mesh.positions[v[3]]);
    }
  });
}

// Minimum and mean of the finite values, as summarize() computes them.
std::pair<double, double> finite_min_and_mean(const std::vector<double>& values) {
  std::vector<double> finite;
  finite.reserve(values.size());
  for (double v : values) if (std::isfinite(v)) finite.push_back(v);
  if (finite.empty()) return {0.0, 0.0};
  const double mean = deterministic_sum(finite) / static_cast<double>(finite.size());
  return {*std::min_element(finite.begin(), finite.end()), mean};
}

}  // namespace

MeshQuality mesh_quality(const TetMesh& mesh) {
  MeshQuality out;
  const std::vector<int> live = mesh.live_tets();
  const size_t n = live.size();
  out.tets = static_cast<long>(n);

  std::vector<double> sj(n), min_dihedral(n), max_dihedral(n), radius(n), volume(n);
  std::vector<signed char> orientation(n);
  measure_live_tets(mesh, live, [&](size_t k, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    const TetQuality q = tet_quality(a, b, c, d);
    sj[k] = q.scaled_jacobian;
    min_dihedral[k] = q.min_dihedral_deg;
    max_dihedral[k] = q.max_dihedral_deg;
    radius[k] = q.radius_ratio;
    volume[k] = q.volume;
    orientation[k] = static_cast<signed char>(orient3d(a, b, c, d));
  });

  out.vertices = vertices_used(mesh, live);

  for (size_t k = 0; k < n; ++k) {
    if (orientation[k] < 0) ++out.inverted;
    else if (orientation[k] == 0) ++out.degenerate;
    else if (sj[k] < kNearDegenerateJacobian) ++out.near_degenerate;
  }
  out.total_volume = deterministic_sum(volume);
  out.scaled_jacobian = summarize(sj, kScaledJacobianRange[0], kScaledJacobianRange[1]);
  out.min_dihedral_deg = summarize(min_dihedral, kMinDihedralRange[0], kMinDihedralRange[1]);
  out.max_dihedral_deg = summarize(max_dihedral, kMaxDihedralRange[0], kMaxDihedralRange[1]);
  out.radius_ratio = summarize(radius, kRadiusRatioRange[0], kRadiusRatioRange[1]);
  return out;
}

namespace {

// The smallest finite min dihedral angle of the live tets, measuring only the tets that can hold it.
// At a corner a of edge ab, 6V = |ab| |ac| |ad| sin(bac) sin(bad) sin(phi_ab), so a tet's scaled
// Jacobian (the least corner's, times sqrt 2) bounds each of its dihedral angles: sin(phi) >= sj /
// sqrt 2. Tets with sj >= kBoundSj thus have no dihedral angle below asin(kBoundSj / sqrt 2) = 25.1
// degrees; when a worse tet is found among the others, the rest are not measured (measuring every
// tet cost the per-iteration metrics 4% of a run on duck). The same value as measuring every tet.
double min_dihedral_of_live(const TetMesh& mesh, const std::vector<int>& live, const std::vector<double>& sj) {
  constexpr double kBoundSj = 0.6;
  constexpr double kDegreesPerRadian = 57.29577951308232;
  const double bound_deg = std::asin(kBoundSj / std::sqrt(2.0)) * kDegreesPerRadian - 1e-3;  // margin for rounding
  // NaN until measured; the second pass, if any, fills the slots the first left.
  std::vector<double> min_dihedral(live.size(), std::numeric_limits<double>::quiet_NaN());
  auto measure = [&](bool low_sj) {
    measure_live_tets(mesh, live, [&](size_t k, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
      const bool low = !(sj[k] >= kBoundSj);  // NaN counts as low: measured first
      if (low == low_sj) min_dihedral[k] = tet_min_dihedral_deg(a, b, c, d);
    });
    double least = std::numeric_limits<double>::infinity();
    for (double v : min_dihedral)
      if (std::isfinite(v)) least = std::min(least, v);
    return least;
  };
  if (const double low = measure(true); low <= bound_deg) return low;
  const double least = measure(false);  // every tet measured now
  return std::isfinite(least) ? least : 0.0;  // 0 if none is finite, as finite_min_and_mean
}

}  // namespace

MeshQualityBrief mesh_quality_brief(const TetMesh& mesh) {
  MeshQualityBrief out;
  const std::vector<int> live = mesh.live_tets();
  const size_t n = live.size();
  out.tets = static_cast<long>(n);
  std::vector<double> sj(n), volume(n);
  std::vector<signed char> orientation(n);
  measure_live_tets(mesh, live, [&](size_t k, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    // The values tet_quality() gives for these measures (its min dihedral, below, bit for bit).
    sj[k] = tet_scaled_jacobian(a, b, c, d);
    volume[k] = tet_signed_volume(a, b, c, d);
    orientation[k] = static_cast<signed char>(orient3d(a, b, c, d));
  });
  out.vertices = vertices_used(mesh, live);
  for (signed char o : orientation) {
    if (o < 0) ++out.inverted;
    else if (o == 0) ++out.degenerate;
  }
  out.total_volume = deterministic_sum(volume);
  std::tie(out.min_sj, out.mean_sj) = finite_min_and_mean(sj);
  out.min_dihedral_deg = min_dihedral_of_live(mesh, live, sj);
  return out;
}

VolumeComparison compare_volume(const MeshQuality& quality, const TriMesh& surface) {
  VolumeComparison c;
  c.mesh_volume = quality.total_volume;
  c.surface_volume = surface.signed_volume();
  c.ratio = c.surface_volume != 0 ? c.mesh_volume / c.surface_volume : 0.0;
  return c;
}

namespace {

double scaled_jacobian(const TetMesh& mesh, const Tet& t) {
  return tet_scaled_jacobian(mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]], mesh.positions[t[3]]);
}

}  // namespace

double worst_scaled_jacobian(const TetMesh& mesh, const std::vector<Tet>& tets) {
  double worst = 1;
  for (const Tet& t : tets) worst = std::min(worst, scaled_jacobian(mesh, t));
  return worst;
}

double worst_scaled_jacobian(const TetMesh& mesh, const std::vector<int>& tets) {
  double worst = 1;
  for (int t : tets) worst = std::min(worst, scaled_jacobian(mesh, mesh.tets[t]));
  return worst;
}

}  // namespace advol
