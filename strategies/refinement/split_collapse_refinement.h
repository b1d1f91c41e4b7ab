#pragma once
// Refinement policy "split_collapse": keeps every edge near the target length l in both directions.
// Edges longer than split_factor * l are bisected (longest edge of each tet first,
// core/ops/longest_edge_bisection.h), edges shorter than collapse_factor * l lose an interior end
// (core/ops/short_edge_collapse.h), flat tets with two or three boundary faces are peeled off
// (core/ops/boundary_peel.h), then quality-driven 2-3 / 3-2 / 4-4 flips
// (and, with edge_removal, removals of edges with 5-7 tets). Splitting alone
// (policy "longest_edge") can only make edges shorter, so every over-split region stays over-split
// for the rest of the run; the collapse is what keeps the tet count near volume / (l^3 / 8.5).
// The factors 4/3 and 4/5 are the usual isotropic-remeshing pair (Botsch & Kobbelt 2004). The two
// cannot undo each other: a collapse that would make an edge longer than the split bound is refused.
#include <nlohmann/json.hpp>

#include "core/interfaces/mesh_strategies.h"
#include "core/io/json_options.h"
#include "core/ops/boundary_peel.h"
#include "core/ops/longest_edge_bisection.h"
#include "core/ops/quality_flips.h"
#include "core/ops/short_edge_collapse.h"

namespace advol {

struct SplitCollapseOptions {
  double split_factor = 4.0 / 3.0;
  double collapse_factor = 0.8;
  LongestEdgeOptions bisection;
  ShortEdgeCollapseOptions collapse;
  bool quality_flips = true;
  QualityFlipOptions flips;
  double peel_below_sj = 0.1;  // tets with 2-3 boundary faces and a lower scaled Jacobian are peeled (0: off)
  static SplitCollapseOptions read(JsonOptions& in);
  nlohmann::json to_json() const;
};

class SplitCollapseRefinement : public RefinementPolicy {
 public:
  explicit SplitCollapseRefinement(SplitCollapseOptions o) : options_(o) {}
  RefineStats refine(TetMesh& mesh, double target_edge_length) override;

 private:
  SplitCollapseOptions options_;
  // Each operator's memory of its last call: refine runs after every advance, mostly on a mesh that
  // changed only near the front, so the next call retries only there (same outcome; see each memory).
  LongestEdgeMemory split_memory_;
  ShortEdgeCollapseMemory collapse_memory_;
  QualityFlipMemory flip_memory_;
};

}  // namespace advol
