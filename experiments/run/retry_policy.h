#pragma once
// When a meshing run tries again (MeshConfig::retry_on_stall, MeshConfig::retry_under_floors) and
// which attempt it keeps.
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

// The worst tet a converged attempt should keep above (MeshConfig::retry_under_floors: the end
// stages' own floors, advance.frozen_pull_min_sj and frozen_pull_min_dihedral). 0: no floor.
struct QualityFloors {
  double scaled_jacobian = 0;
  double dihedral_deg = 0;
};
// An attempt's worst scaled Jacobian and smallest dihedral angle.
struct WorstTet {
  double scaled_jacobian = 0;
  double dihedral_deg = 0;
};

// How far the worst tet falls under the floors, each shortfall relative to its floor; 0 where it
// keeps both.
inline double floor_shortfall(const WorstTet& worst, const QualityFloors& floors) {
  auto under = [](double value, double floor) { return floor > 0 && value < floor ? (floor - value) / floor : 0.0; };
  return under(worst.scaled_jacobian, floors.scaled_jacobian) + under(worst.dihedral_deg, floors.dihedral_deg);
}

// Run again: a stalled attempt, and a converged one whose worst tet falls under the floors.
inline bool needs_retry(const AdvanceResult& r, const WorstTet& worst, const QualityFloors& floors) {
  return is_stalled(r) || (r.converged && floor_shortfall(worst, floors) > 0);
}

// As better_attempt, and between converged attempts the one less under the floors wins (on a tie,
// the earlier stays).
inline bool better_attempt(const AdvanceResult& candidate, const WorstTet& candidate_worst, const AdvanceResult& kept,
                           const WorstTet& kept_worst, const QualityFloors& floors) {
  if (candidate.converged && kept.converged) return floor_shortfall(candidate_worst, floors) < floor_shortfall(kept_worst, floors);
  return better_attempt(candidate, kept);
}

}  // namespace advol
