#include "strategies/refinement/longest_edge_refinement.h"

namespace advol {

LongestEdgeRefinementOptions LongestEdgeRefinementOptions::read(JsonOptions& in) {
  LongestEdgeRefinementOptions o;
  o.bisection.max_passes = in.integer("max_passes", o.bisection.max_passes, 1, 100000);
  o.quality_flips = in.boolean("quality_flips", o.quality_flips);
  o.flips.threshold = in.number("flip_threshold", o.flips.threshold, 0.0, 1.0);
  o.flips.max_passes = in.integer("flip_passes", o.flips.max_passes, 1, 100);
  o.flips.edge_removal = in.boolean("edge_removal", o.flips.edge_removal);
  return o;
}

RefineStats LongestEdgeRefinement::refine(TetMesh& mesh, double target_edge_length) {
  const LongestEdgeStats s = longest_edge_bisection(mesh, target_edge_length, options_.bisection);
  RefineStats out;
  out.long_edges = s.long_edges;
  out.splits = s.splits;
  if (options_.quality_flips) out.flips = improve_by_flips(mesh, options_.flips).total();
  return out;
}

}  // namespace advol
