#pragma once
// Refinement policy "longest_edge": split the longest edge of every tet longer than l, until none is
// (core/ops/longest_edge_bisection.h). No flips, so no pattern to repair.
#include <nlohmann/json.hpp>

#include "core/interfaces/mesh_strategies.h"
#include "core/io/json_options.h"
#include "core/ops/longest_edge_bisection.h"

namespace advol {

struct LongestEdgeRefinementOptions {
  LongestEdgeOptions bisection;
  static LongestEdgeRefinementOptions read(JsonOptions& in);
  nlohmann::json to_json() const { return {{"max_passes", bisection.max_passes}}; }
};

class LongestEdgeRefinement : public RefinementPolicy {
 public:
  explicit LongestEdgeRefinement(LongestEdgeRefinementOptions o) : options_(o) {}
  RefineStats refine(TetMesh& mesh, double target_edge_length) override;

 private:
  LongestEdgeRefinementOptions options_;
};

}  // namespace advol
