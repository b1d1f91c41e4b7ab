#include "strategies/sizing/thin_fraction.h"

namespace advol {

double thin_volume_fraction(const TriMesh& target, const DistanceField& field, const SizingField* sizing,
                            int samples_per_axis) {
  if (!sizing || target.vertices.empty()) return 0.0;
  Vec3 lo = target.vertices.front(), hi = lo;
  for (const Vec3& v : target.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Vec3 cell = (hi - lo) / static_cast<double>(samples_per_axis);
  long long inside = 0, thin = 0;
  for (int i = 0; i < samples_per_axis; ++i)
    for (int j = 0; j < samples_per_axis; ++j)
      for (int k = 0; k < samples_per_axis; ++k) {
        const Vec3 p = lo + Vec3((i + 0.5) * cell.x(), (j + 0.5) * cell.y(), (k + 0.5) * cell.z());
        if (!(field.signed_distance(p) > 0)) continue;
        ++inside;
        thin += sizing->scale_at(p) < 0.999;  // below l by more than the trilinear lookup's rounding
      }
  return inside > 0 ? static_cast<double>(thin) / static_cast<double>(inside) : 0.0;
}

}  // namespace advol
