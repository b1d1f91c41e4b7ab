#pragma once
// Exact closest points and first ray hits on T, accelerated by one Embree 3 BVH over T in float and
// decided in double precision on T's original vertices. Embree types stay behind a pimpl so that only
// strategies/ needs Embree's headers.
#include <memory>

#include "core/interfaces/target_queries.h"
#include "core/mesh/tri_mesh.h"

namespace advol {

class EmbreeTarget : public ClosestPointQuery, public RayCaster {
 public:
  // Copies T. Throws InputError for an empty surface, a non-finite vertex or a bad vertex index.
  explicit EmbreeTarget(const TriMesh& target);
  ~EmbreeTarget() override;
  EmbreeTarget(EmbreeTarget&&) noexcept;
  EmbreeTarget& operator=(EmbreeTarget&&) noexcept;

  // Exact (double) nearest point of T; among faces at exactly the same distance, the smallest face id.
  // A non-finite p gives face -1 and an infinite distance. All queries are safe from many threads.
  ClosestPoint closest(const Vec3& p) const override;
  ClosestPoint closest_within(const Vec3& p, double max_distance) const override;

  // First hit at distance t in [0, max_distance] along the normalized direction. Embree proposes a
  // face in float; the hit is then decided in double on that face and on every face sharing a vertex
  // with it (exact predicate on the borderline), so rays through shared edges and vertices are not
  // lost to float rounding. A zero or non-finite direction, or a non-finite origin, is a miss.
  RayHit first_hit(const Vec3& origin, const Vec3& direction, double max_distance) const override;

  const TriMesh& mesh() const;
  double build_seconds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace advol
