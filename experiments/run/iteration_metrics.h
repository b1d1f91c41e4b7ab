#pragma once
// The per-iteration row of metrics.jsonl: the loop's report plus the state of M measured against T.
#include <nlohmann/json.hpp>

#include "core/advance/advancing_volumes.h"
#include "core/geometry/position_memo.h"
#include "core/interfaces/target_queries.h"
#include "core/mesh/tet_mesh.h"

namespace advol {

struct TargetFacts {
  const ClosestPointQuery& closest;
  double diagonal;
  double volume;
};

// Max and mean exact distance from M's boundary vertices to T (absolute units).
struct BoundaryDistance { double max = 0, mean = 0; };

// Measures BoundaryDistance row after row. A boundary vertex exactly where it was at the previous
// row keeps the distance measured then (the same query would give the same answer): late in a run
// most of the boundary sits still at T, and these queries were 5% of a long-tailed run (horse,
// l = 2%: 190 rows over 4k boundary vertices).
class BoundaryDistanceMeter {
 public:
  explicit BoundaryDistanceMeter(const ClosestPointQuery& closest) : closest_(closest) {}
  BoundaryDistance measure(const TetMesh& mesh);

 private:
  const ClosestPointQuery& closest_;
  PositionMemo<double> distances_;  // the last row's vertices
};

nlohmann::json iteration_metrics(const IterationReport& report, const TetMesh& mesh, const TargetFacts& target,
                                 BoundaryDistanceMeter& boundary_distance);

// {"accepted", "bisected", "undone"}: how a batch of guarded moves went.
nlohmann::json move_stats_json(const MoveStats& moves);
// Keys for the candidates and the applied edits given: "needles"/"collapsed", "candidates"/"flipped".
nlohmann::json boundary_edit_stats_json(const BoundaryEditStats& edits, const char* candidates, const char* applied);

}  // namespace advol
