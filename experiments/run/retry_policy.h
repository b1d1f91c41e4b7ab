#pragma once
// When a meshing run tries again (MeshConfig::retry_on_stall) and which attempt it keeps.
#include "core/advance/advancing_volumes.h"

namespace advol {

// Stalled: the loop ran out of active fronts but left boundary vertices or faces away from T. A run
// stopped by a limit (iterations, time, tets) or by the user is not retried: a retry would only
// hit the same limit.
inline bool is_stalled(const AdvanceResult& r) {
  return !r.converged && (r.left_away_from_target > 0 || r.faces_away_from_target > 0);
}

// A converged attempt beats a stalled one; between stalled ones, fewer vertices and faces away from
// T win; on a tie the earlier attempt stays.
inline bool better_attempt(const AdvanceResult& candidate, const AdvanceResult& kept) {
  if (candidate.converged != kept.converged) return candidate.converged;
  if (candidate.converged) return false;
  return candidate.left_away_from_target + candidate.faces_away_from_target <
         kept.left_away_from_target + kept.faces_away_from_target;
}

}  // namespace advol
