#pragma once
// The per-iteration row of metrics.jsonl: the loop's report plus the state of M measured against T.
#include <nlohmann/json.hpp>

#include "core/advance/advancing_volumes.h"
#include "core/interfaces/target_queries.h"
#include "core/mesh/tet_mesh.h"

namespace advol {

struct TargetFacts {
  const ClosestPointQuery& closest;
  double diagonal;
  double volume;
};

nlohmann::json iteration_metrics(const IterationReport& report, const TetMesh& mesh, const TargetFacts& target);

// {"accepted", "bisected", "undone"}: how a batch of guarded moves went.
nlohmann::json move_stats_json(const MoveStats& moves);

// Max and mean exact distance from M's boundary vertices to T (absolute units).
struct BoundaryDistance { double max = 0, mean = 0; };
BoundaryDistance boundary_vertex_distance(const TetMesh& mesh, const ClosestPointQuery& closest);

}  // namespace advol
