#pragma once
// Rescaling by a power of two. Multiplying a double by 2^k only changes its exponent, so it is exact
// unless the result overflows or falls into the subnormal range, and every exact sign (orientation,
// intersection) of the scaled points equals that of the originals. A surface far from unit size can
// therefore be meshed at unit size and the mesh scaled back without losing its exact validity.
#include <vector>

#include "core/geometry/vec3.h"

namespace advol {

// The k such that 2^k * diagonal lies in [1, 2); 0 for a diagonal that is 0 or not finite.
int unit_scale_exponent(double diagonal);

// Multiplies every coordinate by 2^exponent. Returns false and leaves `points` unchanged if some
// coordinate would not come back bit for bit when scaled by 2^-exponent (overflow or a subnormal).
bool scale_exactly(std::vector<Vec3>& points, int exponent);

}  // namespace advol
