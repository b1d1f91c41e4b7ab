#include "strategies/refinement/thesis_red_refinement.h"

namespace advol {

ThesisRedOptions ThesisRedOptions::read(JsonOptions& in) {
  ThesisRedOptions o;
  // "active_front" (default) is what the thesis's public code does and what converges; "all_long_edges"
  // is the thesis's text read literally (M grows about 4x per iteration, see configs/thesis.json).
  const std::string scope = in.string("scope", "active_front");
  if (scope == "active_front") o.red.scope = RedScope::kActiveFront;
  else if (scope == "all_long_edges") o.red.scope = RedScope::kAllLongEdges;
  else throw InputError(in.path() + ".scope: expected \"active_front\" or \"all_long_edges\", got \"" + scope + "\"");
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
  out.splits = s.splits;  // includes the plain interior splits of the active_front scope
  out.flips = s.flips_22 + s.flips_44 + s.diagonal_flips;
  out.postponed = s.postponed;
  out.unflippable = s.unflippable;
  return out;
}

}  // namespace advol
