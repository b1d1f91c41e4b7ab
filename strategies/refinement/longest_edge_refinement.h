#pragma once
// Refinement policy "longest_edge": split the longest edge of every tet longer than l, until none is
// (core/ops/longest_edge_bisection.h), then, unless switched off, quality-driven 2-3 / 3-2 / 4-4 flips
// (and, with edge_removal, removals of edges with 5-7 tets) around tets of low mean ratio
// (core/ops/quality_flips.h).
#include <nlohmann/json.hpp>

#include "core/interfaces/mesh_strategies.h"
#include "core/io/json_options.h"
#include "core/ops/longest_edge_bisection.h"
#include "core/ops/quality_flips.h"

namespace advol {

struct LongestEdgeRefinementOptions {
  LongestEdgeOptions bisection;
  bool quality_flips = true;
  QualityFlipOptions flips;
  static LongestEdgeRefinementOptions read(JsonOptions& in);
  nlohmann::json to_json() const {
    return {{"max_passes", bisection.max_passes}, {"quality_flips", quality_flips},
            {"flip_threshold", flips.threshold}, {"flip_passes", flips.max_passes},
            {"edge_removal", flips.edge_removal}};
  }
};

class LongestEdgeRefinement : public RefinementPolicy {
 public:
  explicit LongestEdgeRefinement(LongestEdgeRefinementOptions o) : options_(o) {}
  RefineStats refine(TetMesh& mesh, double target_edge_length) override;

 private:
  LongestEdgeRefinementOptions options_;
};

}  // namespace advol
