#include "strategies/refinement/longest_edge_refinement.h"

namespace advol {

LongestEdgeRefinementOptions LongestEdgeRefinementOptions::read(JsonOptions& in) {
  LongestEdgeRefinementOptions o;
  o.bisection.max_passes = in.integer("max_passes", o.bisection.max_passes, 1, 100000);
  return o;
}

RefineStats LongestEdgeRefinement::refine(TetMesh& mesh, double target_edge_length) {
  const LongestEdgeStats s = longest_edge_bisection(mesh, target_edge_length, options_.bisection);
  RefineStats out;
  out.long_edges = s.long_edges;
  out.splits = s.splits;
  return out;
}

}  // namespace advol
