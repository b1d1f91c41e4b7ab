#include "strategies/refinement/thesis_red_refinement.h"

namespace advol {

ThesisRedOptions ThesisRedOptions::read(JsonOptions& in) {
  ThesisRedOptions o;
  // The thesis refines once per iteration; the octahedron diagonal is left to the split order there.
  o.red.max_passes = in.integer("max_passes", 1, 1, 100);
  o.red.coplanarity_tolerance = in.number("coplanarity_tolerance", o.red.coplanarity_tolerance, 0.0, 1e-3);
  o.red.shortest_octahedron_diagonal = in.boolean("shortest_octahedron_diagonal", false);
  return o;
}

RefineStats ThesisRedRefinement::refine(TetMesh& mesh, double target_edge_length) {
  const RedRefineStats s = red_refine_long_edges(mesh, target_edge_length, options_.red);
  RefineStats out;
  out.long_edges = s.long_edges;
  out.splits = s.splits;
  out.flips = s.flips_22 + s.flips_44 + s.diagonal_flips;
  out.postponed = s.postponed;
  out.unflippable = s.unflippable;
  return out;
}

}  // namespace advol
