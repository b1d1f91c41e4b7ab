#pragma once
// The one point/vector type of advol. Eigen gives the arithmetic; doubles everywhere.
#include <algorithm>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <limits>
#include <array>
#include <vector>

namespace advol {

using Vec3 = Eigen::Vector3d;

struct Box3 {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());
  void extend(const Vec3& p) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  void extend(const Box3& b) { lo = lo.cwiseMin(b.lo); hi = hi.cwiseMax(b.hi); }
  bool empty() const { return lo.x() > hi.x(); }
  bool overlaps(const Box3& b) const {
    return (lo.array() <= b.hi.array()).all() && (b.lo.array() <= hi.array()).all();
  }
  Vec3 centre() const { return 0.5 * (lo + hi); }
  double diagonal() const { return empty() ? 0.0 : (hi - lo).norm(); }
  Box3 inflated(double r) const { Box3 b; b.lo = lo.array() - r; b.hi = hi.array() + r; return b; }
};

// The angle at `at` between the directions to p and q, in degrees (floating point: for ranking and
// thresholds, never for validity).
inline double angle_at_deg(const Vec3& at, const Vec3& p, const Vec3& q) {
  const Vec3 u = p - at, w = q - at;
  const double c = u.dot(w) / std::max(u.norm() * w.norm(), 1e-300);
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI;
}

// Whether `box` overlaps any of `boxes` (the regions a pass of local changes has touched so far).
inline bool overlaps_any(const std::vector<Box3>& boxes, const Box3& box) {
  for (const Box3& b : boxes)
    if (b.overlaps(box)) return true;
  return false;
}

}  // namespace advol
