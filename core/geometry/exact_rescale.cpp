#include "core/geometry/exact_rescale.h"

#include <cmath>

namespace advol {

int unit_scale_exponent(double diagonal) {
  if (!(diagonal > 0) || !std::isfinite(diagonal)) return 0;
  int e = 0;
  std::frexp(diagonal, &e);  // diagonal = m * 2^e with m in [0.5, 1)
  return 1 - e;              // 2^(1-e) * diagonal = 2m in [1, 2)
}

bool scale_exactly(std::vector<Vec3>& points, int exponent) {
  if (exponent == 0) return true;
  std::vector<Vec3> scaled(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    for (int a = 0; a < 3; ++a) {
      const double x = points[i][a];
      const double y = std::ldexp(x, exponent);
      // The round trip fails exactly when a bit was lost (subnormal result) or the result overflowed.
      if (!std::isfinite(y) || std::ldexp(y, -exponent) != x) return false;
      scaled[i][a] = y;
    }
  points = std::move(scaled);
  return true;
}

}  // namespace advol
