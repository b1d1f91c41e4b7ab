#include "strategies/sizing/thickness_sizing.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tbb/parallel_for.h>

#include "core/advance/move_guard.h"  // face_boxes
#include "core/geometry/aabb_tree.h"

namespace advol {

ThicknessSizingOptions ThicknessSizingOptions::read(JsonOptions& in) {
  ThicknessSizingOptions o;
  o.cells_across = in.number("cells_across", o.cells_across, 1.0, 20.0);
  // Down to 0.001: as small as a coarse-to-fine loop's floor gets (min_scale / k, k up to 8; coarsened()).
  o.min_scale = in.number("min_scale", o.min_scale, 0.001, 1.0);
  o.gradation = in.number("gradation", o.gradation, 0.05, 10.0);
  o.max_chord_deviation = in.number("max_chord_deviation", o.max_chord_deviation, 0.0, 1.0);
  return o;
}

namespace {

// Area-weighted outward normals of T's vertices (T is oriented outward).
std::vector<Vec3> vertex_normals(const TriMesh& t) {
  std::vector<Vec3> n(t.vertices.size(), Vec3::Zero());
  for (const Tri& f : t.faces) {
    const Vec3 a = (t.vertices[f[1]] - t.vertices[f[0]]).cross(t.vertices[f[2]] - t.vertices[f[0]]);
    for (int v : f) n[v] += a;
  }
  for (Vec3& x : n) {
    const double len = x.norm();
    if (len > 0) x /= len;
  }
  return n;
}

}  // namespace

std::vector<double> vertex_thickness(const TriMesh& target, const RayCaster& rays) {
  const std::vector<Vec3> normals = vertex_normals(target);
  const double diagonal = target.bbox_diagonal();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> thickness(target.vertices.size(), inf);
  tbb::parallel_for(size_t(0), target.vertices.size(), [&](size_t v) {
    const Vec3 in = -normals[v];
    if (!(in.squaredNorm() > 0)) return;
    // Two directions orthogonal to the inward normal span the cone.
    const Vec3 helper = std::abs(in.x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    const Vec3 u = in.cross(helper).normalized(), w = in.cross(u);
    // Start a hair inside, so the ray does not hit the faces around the vertex itself.
    const Vec3 origin = target.vertices[v] + 1e-6 * diagonal * in;
    const double tilt = std::tan(30.0 * M_PI / 180.0);
    double hits[7];
    int n = 0;
    for (int k = 0; k < 7; ++k) {
      Vec3 dir = in;
      if (k > 0) {
        const double a = (k - 1) * M_PI / 3.0;
        dir = in + tilt * (std::cos(a) * u + std::sin(a) * w);
      }
      const RayHit h = rays.first_hit(origin, dir.normalized(), 2 * diagonal);
      hits[n++] = h.hit ? h.distance : inf;
    }
    std::nth_element(hits, hits + n / 2, hits + n);
    thickness[v] = hits[n / 2];
  });
  return thickness;
}

std::vector<double> vertex_flatness_deviation(const TriMesh& target, double radius) {
  const std::vector<Vec3> normals = vertex_normals(target);
  const AabbTree tree(face_boxes(target));
  std::vector<double> deviation(target.vertices.size(), 0.0);
  const double r2 = radius * radius;
  tbb::parallel_for(size_t(0), target.vertices.size(), [&](size_t v) {
    const Vec3& p = target.vertices[v];
    const Vec3& n = normals[v];
    Box3 query;
    query.extend(p);
    double h = 0;
    // T is flat on each face, so the farthest point of a face within the ball is one of its corners
    // in the ball or, near enough (T's faces may be larger than the ball), where an edge leaves it.
    tree.for_each_overlap(query.inflated(radius), [&](int f) {
      const Tri& tri = target.faces[f];
      for (int k = 0; k < 3; ++k) {
        const Vec3 a = target.vertices[tri[k]] - p, b = target.vertices[tri[(k + 1) % 3]] - p;
        const bool a_in = a.squaredNorm() <= r2;
        if (a_in) h = std::max(h, std::abs(a.dot(n)));
        if (a_in == (b.squaredNorm() <= r2)) continue;
        // |a + t (b - a)| = radius for the t in [0, 1] where the edge crosses the sphere.
        const Vec3 d = b - a;
        const double qa = d.squaredNorm(), qb = 2 * a.dot(d), qc = a.squaredNorm() - r2;
        const double root = std::sqrt(std::max(0.0, qb * qb - 4 * qa * qc));
        const double t = a_in ? (-qb + root) / (2 * qa) : (-qb - root) / (2 * qa);
        h = std::max(h, std::abs((a + std::clamp(t, 0.0, 1.0) * d).dot(n)));
      }
      return true;
    });
    deviation[v] = h;
  });
  return deviation;
}

ThicknessSizing::ThicknessSizing(const TriMesh& target, const TargetThickness& target_thickness, double l, ThicknessSizingOptions o) {
  // Cells of l/2 (no finer than 1/160 of the largest extent: the sizes are smooth by construction).
  const Box3 box = target.bounding_box();
  const double extent = (box.hi - box.lo).maxCoeff();
  cell_ = std::max(0.5 * l, extent / 160.0);
  origin_ = box.lo - Vec3::Constant(cell_);
  for (int a = 0; a < 3; ++a) dims_[a] = static_cast<int>(std::ceil((box.hi[a] - box.lo[a]) / cell_)) + 3;
  scale_.assign(static_cast<size_t>(dims_[0]) * dims_[1] * dims_[2], 1.0);

  // Splat each thin vertex's scale over the ball of its thickness: that covers the cross-section of
  // the thin part it sits on.
  const std::vector<double>& thickness = target_thickness.at_vertices();
  for (size_t v = 0; v < target.vertices.size(); ++v) {
    const double s = std::max(o.min_scale, thickness[v] / (o.cells_across * l));
    if (!(s < 1)) continue;
    const Vec3& p = target.vertices[v];
    const double r = std::max(thickness[v], cell_);
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::max(0, static_cast<int>(std::floor((p[a] - r - origin_[a]) / cell_)));
      hi[a] = std::min(dims_[a] - 1, static_cast<int>(std::ceil((p[a] + r - origin_[a]) / cell_)));
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i) {
          const Vec3 q = origin_ + cell_ * Vec3(i, j, k);
          if ((q - p).norm() <= r + cell_) node(i, j, k) = std::min(node(i, j, k), static_cast<float>(s));
        }
  }
  if (o.max_chord_deviation > 0) splat_curvature(target, l, o);
  grade(o.gradation * cell_ / l);
}

void ThicknessSizing::splat_curvature(const TriMesh& target, double l, const ThicknessSizingOptions& o) {
  // Each curved vertex's scale goes to the grid nodes of its cell's neighbourhood (a curvature
  // radius is a property of the surface near the vertex, not of a cross-section).
  const std::vector<double> h = vertex_flatness_deviation(target, 0.5 * l);
  for (size_t v = 0; v < target.vertices.size(); ++v) {
    if (!(h[v] > o.max_chord_deviation * l)) continue;
    const float s = static_cast<float>(std::max(o.min_scale, std::sqrt(o.max_chord_deviation * l / h[v])));
    const Vec3& p = target.vertices[v];
    int lo[3];
    for (int a = 0; a < 3; ++a) lo[a] = std::clamp(static_cast<int>(std::floor((p[a] - origin_[a]) / cell_)), 0, dims_[a] - 2);
    for (int c = 0; c < 8; ++c) {
      float& n = node(lo[0] + (c & 1), lo[1] + ((c >> 1) & 1), lo[2] + ((c >> 2) & 1));
      n = std::min(n, s);
    }
  }
}

void ThicknessSizing::grade(double per_cell) {
  // Chamfer sweeps, forward then backward over the 26-neighbourhood: scale(x) <= scale(y) + g |x - y|.
  const int n = 13;
  int off[n][3];
  int m = 0;
  for (int dk = -1; dk <= 0; ++dk)
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di)
        if (dk < 0 || dj < 0 || (dj == 0 && di < 0)) { off[m][0] = di; off[m][1] = dj; off[m][2] = dk; ++m; }
  double step[n];
  for (int q = 0; q < n; ++q) step[q] = per_cell * std::sqrt(double(off[q][0] * off[q][0] + off[q][1] * off[q][1] + off[q][2] * off[q][2]));
  for (int sweep = 0; sweep < 2; ++sweep) {
    const int sign = sweep == 0 ? 1 : -1;
    for (int kk = 0; kk < dims_[2]; ++kk)
      for (int jj = 0; jj < dims_[1]; ++jj)
        for (int ii = 0; ii < dims_[0]; ++ii) {
          const int i = sweep == 0 ? ii : dims_[0] - 1 - ii, j = sweep == 0 ? jj : dims_[1] - 1 - jj,
                    k = sweep == 0 ? kk : dims_[2] - 1 - kk;
          float& here = node(i, j, k);
          for (int q = 0; q < n; ++q) {
            const int a = i + sign * off[q][0], b = j + sign * off[q][1], c = k + sign * off[q][2];
            if (a < 0 || b < 0 || c < 0 || a >= dims_[0] || b >= dims_[1] || c >= dims_[2]) continue;
            here = std::min(here, static_cast<float>(node(a, b, c) + step[q]));
          }
        }
  }
}

double ThicknessSizing::scale_at(const Vec3& p) const {
  double f[3];
  int i0[3];
  for (int a = 0; a < 3; ++a) {
    const double x = std::clamp((p[a] - origin_[a]) / cell_, 0.0, dims_[a] - 1.000001);
    i0[a] = static_cast<int>(std::floor(x));
    f[a] = x - i0[a];
  }
  double s = 0;
  for (int c = 0; c < 8; ++c) {
    const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    const double w = (di ? f[0] : 1 - f[0]) * (dj ? f[1] : 1 - f[1]) * (dk ? f[2] : 1 - f[2]);
    s += w * node(std::min(i0[0] + di, dims_[0] - 1), std::min(i0[1] + dj, dims_[1] - 1), std::min(i0[2] + dk, dims_[2] - 1));
  }
  // Where every corner is 1 the weights' rounding must not make the scale 0.9999999999999997: an
  // edge would then count as locally sized, and the run would differ from a uniform one.
  return s > 1 - 1e-9 ? 1.0 : s;
}

double ThicknessSizing::refined_fraction() const {
  size_t below = 0;
  for (float s : scale_) below += s < 1;
  return scale_.empty() ? 0.0 : static_cast<double>(below) / scale_.size();
}

}  // namespace advol
