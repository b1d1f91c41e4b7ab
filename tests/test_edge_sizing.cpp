// Local edge lengths (core/ops/edge_sizing.h) in the split and collapse passes.
#include <catch2/catch.hpp>

#include "core/mesh/tet_mesh.h"
#include "core/ops/edge_sizing.h"
#include "core/ops/longest_edge_bisection.h"
#include "core/ops/short_edge_collapse.h"
#include "tests/mesh_builders.h"
#include "tests/mesh_checks.h"

using namespace advol;
using namespace advol::test;

namespace {

// The largest ratio of an edge's length to its own bound.
double worst_excess(const TetMesh& m, const EdgeSizing& sizing) {
  double worst = 0;
  for (int t = 0; t < m.tet_slots(); ++t) {
    if (!m.alive(t)) continue;
    for (const auto& e : kTetEdge) {
      const int a = m.tets[t][e[0]], b = m.tets[t][e[1]];
      worst = std::max(worst, (m.positions[a] - m.positions[b]).norm() / sizing.at(a, b));
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("EdgeSizing takes the smaller scale of an edge's ends and ignores values not in 0 to 1", "[sizing]") {
  const std::vector<double> scale = {1.0, 0.5, 0.0, 7.0};
  const EdgeSizing s(2.0, &scale);
  CHECK(s.at_vertex(0) == 2.0);
  CHECK(s.at_vertex(1) == 1.0);
  CHECK(s.at_vertex(2) == 2.0);  // unset
  CHECK(s.at_vertex(3) == 2.0);  // out of range
  CHECK(s.at_vertex(9) == 2.0);  // beyond the array
  CHECK(s.at(0, 1) == 1.0);
  CHECK(EdgeSizing(2.0).at(0, 1) == 2.0);
}

TEST_CASE("bisection with a local size refines only where the size asks for it", "[sizing]") {
  TetMesh uniform = cube_six_tets(), local = cube_six_tets();
  longest_edge_bisection(uniform, EdgeSizing(0.6));
  std::vector<double>& scale = local.vertex_attributes.get_or_add(kSizeScaleAttribute, 1.0);
  scale[0] = 0.25;  // corner 0 wants edges of 0.15
  const LongestEdgeStats s = longest_edge_bisection(local, EdgeSizing(0.6, local));
  REQUIRE(s.refused_splits == 0);
  require_valid(local, 1.0);
  // Every edge within its own bound (splits interpolate the scale, so the fine region is graded).
  CHECK(worst_excess(local, EdgeSizing(0.6, local)) <= 1.0);
  CHECK(local.num_live_tets() > uniform.num_live_tets());
  // Far from corner 0 the edges stay as long as the uniform bound allows: some edge is longer than
  // the fine bound.
  double longest = 0;
  for (int t = 0; t < local.tet_slots(); ++t)
    if (local.alive(t))
      for (const auto& e : kTetEdge)
        longest = std::max(longest, (local.positions[local.tets[t][e[0]]] - local.positions[local.tets[t][e[1]]]).norm());
  CHECK(longest > 0.15);
}

TEST_CASE("collapse with a local size keeps edges that are short only by the global bound", "[sizing]") {
  // Refine uniformly, then ask for coarsening to 0.3 everywhere except near corner 0 (scale 0.25).
  TetMesh a = cube_six_tets(), b;
  longest_edge_bisection(a, EdgeSizing(0.2));
  b = a;
  std::vector<double>& scale = b.vertex_attributes.get_or_add(kSizeScaleAttribute, 1.0);
  for (int v = 0; v < b.num_vertices(); ++v)
    if (b.positions[v].norm() < 0.35) scale[v] = 0.25;
  const long long uniform = collapse_short_edges(a, EdgeSizing(0.3), EdgeSizing(0.8)).collapses;
  const long long local = collapse_short_edges(b, EdgeSizing(0.3, b), EdgeSizing(0.8, b)).collapses;
  CHECK(local < uniform);
  a.compact();
  b.compact();
  require_valid(a, 1.0);
  require_valid(b, 1.0);
}
