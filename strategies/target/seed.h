#pragma once
// The seed of the start shape: an interior point as far from T as can be found, with its exact
// distance. The sampled field finds the deepest region; exact closest-point distances pin it down.
#include "core/interfaces/target_queries.h"
#include "core/mesh/tri_mesh.h"

namespace advol {

struct SeedPoint {
  Vec3 point = Vec3::Zero();
  double distance = 0;  // exact (double) distance from point to T
};

// Starts at field.deepest_point() and climbs the exact distance with a shrinking 26-neighbour
// compass search. Every trial point is closer to the current point than its distance to T, so it
// stays inside T (the open ball of that radius meets no surface). Throws InputError if the field's
// deepest point is not inside T. Deterministic: fixed trial order, first best wins.
SeedPoint find_seed(const DistanceField& field, const ClosestPointQuery& closest, const TriMesh& target);

}  // namespace advol
