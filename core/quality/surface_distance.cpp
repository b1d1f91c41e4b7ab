#include "core/quality/surface_distance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/geometry/aabb_tree.h"
#include "core/geometry/triangle_distance.h"
#include "core/io/input_error.h"
#include "core/quality/stats.h"

namespace advol {
namespace {

// More samples than this on one surface means a spacing far below anything meaningful.
constexpr double kMaxSamples = 2e8;

double face_area(const TriMesh& s, const Tri& f) {
  return 0.5 * (s.vertices[f[1]] - s.vertices[f[0]]).cross(s.vertices[f[2]] - s.vertices[f[0]]).norm();
}

double total_area(const TriMesh& s) {
  std::vector<double> areas(s.faces.size());
  for (size_t i = 0; i < s.faces.size(); ++i) areas[i] = face_area(s, s.faces[i]);
  return deterministic_sum(areas);
}

long face_sample_count(double area, double area_per_sample) {
  return area > 0 ? static_cast<long>(std::ceil(area / area_per_sample)) : 0;
}

OneSidedDistance summarize_distances(const std::vector<Vec3>& samples, const std::vector<double>& d) {
  OneSidedDistance s;
  s.samples = static_cast<long>(d.size());
  if (d.empty()) return s;
  const size_t worst = static_cast<size_t>(std::max_element(d.begin(), d.end()) - d.begin());
  s.max = d[worst];
  s.farthest_sample = samples[worst];
  s.mean = deterministic_sum(d) / static_cast<double>(d.size());
  return s;
}

}  // namespace

std::vector<Vec3> sample_surface(const TriMesh& surface, double area_per_sample) {
  // Used vertices, in id order.
  std::vector<char> used(surface.vertices.size(), 0);
  for (const auto& f : surface.faces) for (int v : f) used[v] = 1;
  // Each undirected edge once, in sorted order.
  std::vector<std::array<int, 2>> edges;
  edges.reserve(3 * surface.faces.size());
  for (const auto& f : surface.faces)
    for (int k = 0; k < 3; ++k) edges.push_back({std::min(f[k], f[(k + 1) % 3]), std::max(f[k], f[(k + 1) % 3])});
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  // The exact count first: grown by doubling, the samples of the run's final evaluation were its
  // largest allocation (camile_hand: 12.6 MB of a 34.7 MB heap peak).
  std::vector<long> per_face(surface.faces.size());
  size_t count = static_cast<size_t>(std::count(used.begin(), used.end(), 1)) + edges.size();
  for (size_t i = 0; i < surface.faces.size(); ++i)
    count += static_cast<size_t>(per_face[i] = face_sample_count(face_area(surface, surface.faces[i]), area_per_sample));
  std::vector<Vec3> out;
  out.reserve(count);
  for (size_t v = 0; v < used.size(); ++v) if (used[v]) out.push_back(surface.vertices[v]);
  for (const auto& e : edges) out.push_back(0.5 * (surface.vertices[e[0]] + surface.vertices[e[1]]));
  // Inside each face: a golden-ratio lattice on the unit square, mapped to the triangle by the
  // area-preserving square-root warp. Deterministic and evenly spread for any count.
  const double golden = 0.6180339887498949;
  for (size_t fi = 0; fi < surface.faces.size(); ++fi) {
    const Tri& f = surface.faces[fi];
    const Vec3 &a = surface.vertices[f[0]], &b = surface.vertices[f[1]], &c = surface.vertices[f[2]];
    const long n = per_face[fi];
    for (long i = 0; i < n; ++i) {
      const double u = (static_cast<double>(i) + 0.5) / static_cast<double>(n);
      const double w = std::fmod((static_cast<double>(i) + 0.5) * golden, 1.0);
      const double s = std::sqrt(u);
      out.push_back((1.0 - s) * a + (s * (1.0 - w)) * b + (s * w) * c);
    }
  }
  return out;
}

double resolve_area_per_sample(const TriMesh& mesh_boundary, const TriMesh& target, const SurfaceSampling& options) {
  if (options.spacing > 0) return options.spacing * options.spacing;
  // The coarser surface (larger mean face area) sets the spacing. Coarser by face count instead made a
  // mesh shrunk to a speck (a smoother collapsing a one-tet start) ask for billions of samples on T.
  auto mean_face_area = [](const TriMesh& m) { return total_area(m) / static_cast<double>(m.faces.size()); };
  const double per_face = std::max(1, options.samples_per_face);
  const double area = std::max(mean_face_area(mesh_boundary), mean_face_area(target));
  return area > 0 ? area / per_face : 1.0;
}

std::vector<double> distances_to_surface(const std::vector<Vec3>& samples, const TriMesh& to) {
  std::vector<Box3> boxes(to.faces.size());
  for (size_t i = 0; i < to.faces.size(); ++i)
    for (int v : to.faces[i]) boxes[i].extend(to.vertices[v]);
  const AabbTree tree(boxes);
  std::vector<double> d(samples.size(), 0.0);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, samples.size(), 256), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i != r.end(); ++i) {
      const Vec3& p = samples[i];
      double best2 = 0;
      tree.nearest(p, [&](int f) {
        const Tri& t = to.faces[f];
        return point_triangle_distance_squared(p, to.vertices[t[0]], to.vertices[t[1]], to.vertices[t[2]]);
      }, &best2);
      d[i] = std::sqrt(best2);
    }
  });
  return d;
}

SurfaceDistance surface_distance(const TriMesh& mesh_boundary, const TriMesh& target, const SurfaceSampling& options) {
  if (mesh_boundary.faces.empty()) throw InputError("surface distance: the mesh boundary has no faces");
  if (target.faces.empty()) throw InputError("surface distance: the target surface has no faces");
  SurfaceDistance out;
  out.target_diagonal = target.bbox_diagonal();
  out.area_per_sample = resolve_area_per_sample(mesh_boundary, target, options);
  for (const TriMesh* s : {&mesh_boundary, &target}) {
    const double expected = total_area(*s) / out.area_per_sample;
    if (!(expected < kMaxSamples))
      throw InputError("surface distance: sample spacing " + std::to_string(std::sqrt(out.area_per_sample)) +
                       " is too small for a surface of area " + std::to_string(total_area(*s)));
  }
  // One side at a time, so that only one side's samples and distances are held at once.
  auto one_side = [&](const TriMesh& from, const TriMesh& to) {
    const std::vector<Vec3> samples = sample_surface(from, out.area_per_sample);
    return summarize_distances(samples, distances_to_surface(samples, to));
  };
  out.mesh_to_target = one_side(mesh_boundary, target);
  out.target_to_mesh = one_side(target, mesh_boundary);
  out.hausdorff = std::max(out.mesh_to_target.max, out.target_to_mesh.max);
  return out;
}

}  // namespace advol
