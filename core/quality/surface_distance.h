#pragma once
// Fidelity: how far the boundary of a mesh M is from the target surface T, both triangle meshes.
// Both surfaces are sampled densely and deterministically (used vertices, edge midpoints and an
// area-proportional lattice of points inside every face); each sample's exact distance to the
// other surface comes from an AABB-tree nearest-triangle query. Parallel over samples; the
// results do not depend on the thread count.
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace advol {

struct SurfaceSampling {
  // > 0: one face sample per spacing^2 of area (rounded up per face).
  // 0: automatic, so that the coarser surface (fewer faces) gets samples_per_face face samples
  // per face on average; the same density is used on both surfaces.
  double spacing = 0;
  int samples_per_face = 20;
};

struct OneSidedDistance {
  double max = 0;
  double mean = 0;   // over the samples (about an area-weighted mean)
  long samples = 0;
  Vec3 farthest_sample = Vec3::Zero();
};

struct SurfaceDistance {
  OneSidedDistance mesh_to_target, target_to_mesh;
  double hausdorff = 0;        // max of the two one-sided maxima
  double target_diagonal = 0;  // bounding-box diagonal of T, the unit of the percentages
  double area_per_sample = 0;  // the resolved sampling density
  double percent(double d) const { return target_diagonal > 0 ? 100.0 * d / target_diagonal : 0.0; }
};

// Samples of one surface: every vertex used by a face, every edge midpoint once, and
// ceil(area / area_per_sample) points inside every face of positive area, in face order.
std::vector<Vec3> sample_surface(const TriMesh& surface, double area_per_sample);

// The sampling density SurfaceSampling resolves to for this pair of surfaces.
double resolve_area_per_sample(const TriMesh& mesh_boundary, const TriMesh& target, const SurfaceSampling& options);

// Distance from every sample to the nearest triangle of `to` (which must have faces).
std::vector<double> distances_to_surface(const std::vector<Vec3>& samples, const TriMesh& to);

// Throws InputError if either surface has no faces or the sampling would be absurdly large.
SurfaceDistance surface_distance(const TriMesh& mesh_boundary, const TriMesh& target,
                                 const SurfaceSampling& options = {});

}  // namespace advol
