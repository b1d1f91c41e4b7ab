#pragma once
// How core asks questions about the target surface T. Implementations live in strategies/
// (OpenVDB level set, Embree raycasts and closest points); core never sees those libraries.
#include <string>

#include "core/geometry/vec3.h"

namespace advol {

// Distance to T, positive inside T and negative outside. May be approximate (a sampled field).
class DistanceField {
 public:
  virtual ~DistanceField() = default;
  virtual double signed_distance(const Vec3& p) const = 0;
  // The interior point of (approximately) maximum distance: the seed of the start shape.
  virtual Vec3 deepest_point() const = 0;
};

struct ClosestPoint {
  Vec3 point = Vec3::Zero();
  double distance = 0;  // unsigned, exact in double precision
  int face = -1;
};

// Exact closest point on T (double precision point-to-triangle distance).
class ClosestPointQuery {
 public:
  virtual ~ClosestPointQuery() = default;
  virtual ClosestPoint closest(const Vec3& p) const = 0;
  // Closest point within max_distance, or face == -1 if none is that near.
  virtual ClosestPoint closest_within(const Vec3& p, double max_distance) const = 0;
};

struct RayHit {
  bool hit = false;
  double distance = 0;  // along the unit direction
  int face = -1;
  Vec3 point = Vec3::Zero();
};

// First intersection of a ray with T.
class RayCaster {
 public:
  virtual ~RayCaster() = default;
  // `direction` need not be unit length; the returned distance is in length units.
  virtual RayHit first_hit(const Vec3& origin, const Vec3& direction, double max_distance) const = 0;
};

}  // namespace advol
