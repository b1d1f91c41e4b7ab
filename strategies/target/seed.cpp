#include "strategies/target/seed.h"

#include <array>
#include <cmath>
#include <vector>

#include "core/io/input_error.h"

namespace advol {

namespace {

// The 26 directions of a 3x3x3 stencil, turned by a fixed rotation per pass. The distance to T is
// not smooth (it has ridges along the medial axis), so a compass search stalls where no stencil
// direction climbs the ridge; another orientation usually does.
std::vector<Vec3> stencil(int pass) {
  const Eigen::Matrix3d turn = (Eigen::AngleAxisd(0.61 * pass, Vec3(1, 2, 3).normalized())).toRotationMatrix();
  std::vector<Vec3> out;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz)
        if (dx != 0 || dy != 0 || dz != 0) out.push_back(turn * Vec3(dx, dy, dz));
  return out;
}

}  // namespace

SeedPoint find_seed(const DistanceField& field, const ClosestPointQuery& closest, const TriMesh& target) {
  SeedPoint best;
  best.point = field.deepest_point();
  if (!(field.signed_distance(best.point) > 0))
    throw InputError("seed: the distance field's deepest point is not inside the target surface");
  best.distance = closest.closest(best.point).distance;
  if (!(best.distance > 0)) return best;  // on T itself: nothing to climb

  // The field is off by up to a voxel or so, and the exact distance can have several local maxima
  // there: scan a 9x9x9 grid spanning +-distance/4 (inside T, as below) before climbing.
  {
    const double h = best.distance / 16;
    const Vec3 start = best.point;
    for (int i = -4; i <= 4; ++i)
      for (int j = -4; j <= 4; ++j)
        for (int k = -4; k <= 4; ++k) {
          const Vec3 q = start + h * Vec3(i, j, k);
          const double d = closest.closest(q).distance;
          if (d > best.distance) best = {q, d};
        }
  }

  const double stop = 1e-9 * target.bbox_diagonal();
  constexpr int kPasses = 6;
  for (int pass = 0; pass < kPasses; ++pass) {
    const std::vector<Vec3> directions = stencil(pass);
    const double pass_start = best.distance;
    // Offsets of at most sqrt(3) * distance / 4 < distance: every trial point stays inside T.
    double step = best.distance / 4;
    for (int iteration = 0; iteration < 2000 && step > stop; ++iteration) {
      SeedPoint trial_best = best;
      for (const Vec3& u : directions) {
        const Vec3 q = best.point + step * u;
        const double d = closest.closest(q).distance;
        if (d > trial_best.distance) trial_best = {q, d};
      }
      if (trial_best.distance > best.distance) {
        best = trial_best;
        step = std::min(step, best.distance / 4);
      } else {
        step /= 2;
      }
    }
    if (pass > 0 && best.distance <= pass_start * (1 + 1e-12)) break;  // a fresh orientation gained nothing
  }
  return best;
}

}  // namespace advol
