#pragma once
// Closest point on a triangle, in double precision (Ericson, Real-Time Collision Detection, 5.1.5).
#include "core/geometry/vec3.h"

namespace advol {

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

inline double point_triangle_distance_squared(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  return (closest_point_on_triangle(p, a, b, c) - p).squaredNorm();
}

}  // namespace advol
