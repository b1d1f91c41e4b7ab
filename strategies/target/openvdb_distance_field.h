#pragma once
// DistanceField backed by an OpenVDB signed distance grid of T (interior filled, thin exterior band).
// OpenVDB types stay behind a pimpl so that only strategies/ needs OpenVDB's headers.
#include <cstddef>
#include <memory>

#include "core/interfaces/target_queries.h"
#include "core/mesh/tri_mesh.h"

namespace advol {

struct OpenVdbFieldOptions {
  double voxel_size_rel = 0.005;      // voxel edge, relative to T's bounding-box diagonal
  double exterior_band_voxels = 3.0;  // how far outside T the field is sampled, in voxels
  bool refine_deepest = true;         // sub-voxel fit of deepest_point() (kept only if still inside)

  // Throws InputError naming the bad option. (Reading these from JSON is the registry's job.)
  void validate() const;
};

class OpenVdbDistanceField : public DistanceField {
 public:
  // Builds the grid at once. Throws InputError for an empty or non-finite surface, bad options, or a
  // surface with no voxel inside it at this resolution (open, or thinner than a voxel).
  explicit OpenVdbDistanceField(const TriMesh& target, const OpenVdbFieldOptions& options = {});
  ~OpenVdbDistanceField() override;
  OpenVdbDistanceField(OpenVdbDistanceField&&) noexcept;
  OpenVdbDistanceField& operator=(OpenVdbDistanceField&&) noexcept;

  // Trilinear interpolation of the grid, positive inside T. Beyond the exterior narrow band (and for
  // non-finite points) it returns outside_value() = -exterior_band_voxels * voxel_size(): a point
  // reported there is at least that far outside T. Safe to call from many threads at once.
  double signed_distance(const Vec3& p) const override;
  // Centre of the active voxel of largest interior distance (ties: smallest voxel coordinate), moved by
  // a per-axis parabolic fit when refine_deepest is set and the moved point is still inside.
  Vec3 deepest_point() const override;

  double deepest_distance() const;  // the field value at deepest_point()
  double voxel_size() const;
  double outside_value() const;
  // For metrics: wall time of the grid build plus the deepest-voxel search, and the grid's memory.
  double build_seconds() const;
  std::size_t memory_bytes() const;
  std::size_t active_voxels() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace advol
