#pragma once
// Refinement policy "thesis_red" (thesis 3.4): red refinement around edges longer than l, repaired with
// 2-2 / 4-4 flips, postponing flips that are not yet possible (core/ops/red_refinement.h). Option
// "scope" picks which tets: the active front's boundary tets, as the thesis's code does (default), or
// every tet around any long edge, as its text reads.
#include <nlohmann/json.hpp>

#include "core/interfaces/mesh_strategies.h"
#include "core/io/json_options.h"
#include "core/ops/red_refinement.h"

namespace advol {

struct ThesisRedOptions {
  RedRefineOptions red;
  static ThesisRedOptions read(JsonOptions& in);
  nlohmann::json to_json() const {
    return {{"scope", red.scope == RedScope::kActiveFront ? "active_front" : "all_long_edges"},
            {"max_passes", red.max_passes}, {"coplanarity_tolerance", red.coplanarity_tolerance},
            {"shortest_octahedron_diagonal", red.shortest_octahedron_diagonal}};
  }
};

class ThesisRedRefinement : public RefinementPolicy {
 public:
  explicit ThesisRedRefinement(ThesisRedOptions o) : options_(o) {}
  RefineStats refine(TetMesh& mesh, double target_edge_length) override;

 private:
  ThesisRedOptions options_;
};

}  // namespace advol
