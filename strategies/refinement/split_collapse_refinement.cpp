#include "strategies/refinement/split_collapse_refinement.h"

namespace advol {

SplitCollapseOptions SplitCollapseOptions::read(JsonOptions& in) {
  SplitCollapseOptions o;
  o.split_factor = in.number("split_factor", o.split_factor, 1.0, 4.0);
  o.collapse_factor = in.number("collapse_factor", o.collapse_factor, 0.0, 1.0);
  o.collapse.min_quality = in.number("collapse_quality", o.collapse.min_quality, 0.0, 1.0);
  o.collapse.max_passes = in.integer("collapse_passes", o.collapse.max_passes, 0, 100);
  o.bisection.max_passes = in.integer("max_passes", o.bisection.max_passes, 1, 100000);
  o.quality_flips = in.boolean("quality_flips", o.quality_flips);
  o.flips.threshold = in.number("flip_threshold", o.flips.threshold, 0.0, 1.0);
  o.flips.max_passes = in.integer("flip_passes", o.flips.max_passes, 1, 100);
  o.flips.edge_removal = in.boolean("edge_removal", o.flips.edge_removal);
  o.peel_below_sj = in.number("peel_below_sj", o.peel_below_sj, 0.0, 1.0);
  return o;
}

nlohmann::json SplitCollapseOptions::to_json() const {
  return {{"split_factor", split_factor},       {"collapse_factor", collapse_factor},
          {"collapse_quality", collapse.min_quality}, {"collapse_passes", collapse.max_passes},
          {"max_passes", bisection.max_passes}, {"quality_flips", quality_flips},
          {"flip_threshold", flips.threshold},  {"flip_passes", flips.max_passes},
          {"edge_removal", flips.edge_removal},
          {"peel_below_sj", peel_below_sj}};
}

RefineStats SplitCollapseRefinement::refine(TetMesh& mesh, double l) {
  RefineStats out;
  // Local sizes ("size_scale", set by the loop where the front was blocked) shrink both bounds alike.
  const LongestEdgeStats split = longest_edge_bisection(mesh, EdgeSizing(options_.split_factor * l, mesh), options_.bisection,
                                                     &split_memory_);
  out.long_edges = split.long_edges;
  out.splits = split.splits;
  if (options_.collapse.max_passes > 0 && options_.collapse_factor > 0)
    out.collapses = collapse_short_edges(mesh, EdgeSizing(options_.collapse_factor * l, mesh),
                                         EdgeSizing(options_.split_factor * l, mesh), options_.collapse, &collapse_memory_).collapses;
  if (options_.peel_below_sj > 0) out.peeled = peel_flat_boundary_tets(mesh, options_.peel_below_sj).peeled;
  if (options_.quality_flips) out.flips = improve_by_flips(mesh, options_.flips, &flip_memory_).total();
  return out;
}

}  // namespace advol
