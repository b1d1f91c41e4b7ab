// Edge collapse (core/ops/edge_collapse.h) and the coarsening pass built on it
// (core/ops/short_edge_collapse.h), on small hand-built meshes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <vector>

#include "core/geometry/predicates.h"
#include "core/mesh/tet_mesh.h"
#include "core/ops/edge_collapse.h"
#include "core/ops/edge_split.h"
#include "core/ops/short_edge_collapse.h"
#include "tests/mesh_builders.h"
#include "tests/mesh_checks.h"

using namespace advol;
using namespace advol::test;

namespace {

std::vector<std::array<int, 3>> sorted_boundary(const TetMesh& m) {
  std::vector<std::array<int, 3>> out;
  for (const BoundaryFace& f : m.boundary_faces()) {
    std::array<int, 3> v = m.face_vertices(f.tet, f.local);
    std::sort(v.begin(), v.end());
    out.push_back(v);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The unit cube as 12 tets joining an interior vertex (id 8, at `centre`) to the cube's boundary
// triangles (those of cube_six_tets).
TetMesh cube_with_centre(const Vec3& centre) {
  const TetMesh six = cube_six_tets();
  TetMesh m;
  for (const Vec3& p : six.positions) m.add_vertex(p);
  const int c = m.add_vertex(centre);
  for (const BoundaryFace& f : six.boundary_faces()) {
    const auto v = six.face_vertices(f.tet, f.local);
    add_positive_tet(m, {v[0], v[1], v[2], c});
  }
  m.rebuild_adjacency();
  return m;
}

}  // namespace

TEST_CASE("collapsing the vertex a split made restores the mesh before the split", "[collapse]") {
  TetMesh m = cube_six_tets();
  const std::vector<Tet> before = tet_set(m);
  const OpResult split = split_edge(m, 0, 6);  // the interior diagonal
  REQUIRE(split);
  REQUIRE(!m.is_boundary_vertex(split.new_vertex));
  const OpResult r = collapse_edge(m, 0, split.new_vertex);
  REQUIRE(r);
  REQUIRE(r.new_tets.size() == 6);
  REQUIRE(m.vertex_tet[split.new_vertex] == kNoTet);
  require_valid(m, 1.0);
  REQUIRE(tet_set(m) == before);
}

TEST_CASE("collapse of an interior vertex into a boundary one keeps the region", "[collapse]") {
  TetMesh m = octahedron_ball();  // centre 0 interior, 1 = (1,0,0) on the boundary
  const std::vector<std::array<int, 3>> boundary = sorted_boundary(m);
  REQUIRE(collapse_keeps_manifold(m, 1, 0));
  const OpResult r = collapse_edge(m, 1, 0);
  REQUIRE(r);
  REQUIRE(r.new_tets.size() == 4);  // the four tets not touching vertex 1, now around the x axis
  require_valid(m, 4.0 / 3.0);
  REQUIRE(sorted_boundary(m) == boundary);
}

TEST_CASE("collapse refuses to drag a boundary vertex into the interior", "[collapse]") {
  TetMesh m = octahedron_ball();
  const std::vector<Tet> before = tet_set(m);
  const CollapsePlan plan = plan_edge_collapse(m, 0, 1);
  REQUIRE(plan.refusal == OpRefusal::kWrongConfiguration);
  REQUIRE(!collapse_edge(m, 0, 1));
  REQUIRE(tet_set(m) == before);
}

TEST_CASE("the link condition refuses collapses that pinch or empty the mesh", "[collapse]") {
  SECTION("two boundary vertices joined through the interior") {
    TetMesh m = cube_six_tets();  // diagonal 0-6 is interior, both ends on the boundary
    REQUIRE(!collapse_keeps_manifold(m, 0, 6));
    REQUIRE(plan_edge_collapse(m, 0, 6).refusal == OpRefusal::kWrongConfiguration);
  }
  SECTION("a boundary edge of a lone tet") {
    TetMesh m = single_tet();
    REQUIRE(!collapse_keeps_manifold(m, 0, 1));
    REQUIRE(!collapse_edge(m, 0, 1));
    require_valid(m, 1.0 / 6.0);
  }
  SECTION("no such edge") {
    TetMesh m = cube_six_tets();
    REQUIRE(plan_edge_collapse(m, 1, 7).refusal == OpRefusal::kNoSuchElement);  // opposite corners of a side
    REQUIRE(plan_edge_collapse(m, 1, 1).refusal == OpRefusal::kBadInput);
  }
}

TEST_CASE("collapse refuses a kept vertex that cannot see every face around the removed one", "[collapse]") {
  TetMesh m = cube_with_centre(Vec3(0.5, 0.5, 0.5));
  REQUIRE(m.check_invariants().ok);
  // Corner 0 lies on the cube diagonals of its three sides, so every face it does not touch is seen
  // from it with positive volume; corner 1 lies in the plane of side face (0, 4, 5).
  REQUIRE(plan_edge_collapse(m, 1, 8).refusal == OpRefusal::kWouldInvert);
  const OpResult r = collapse_edge(m, 0, 8);
  REQUIRE(r);
  require_valid(m, 1.0);
}

TEST_CASE("collapse_short_edges removes short interior edges and leaves the boundary alone", "[collapse]") {
  TetMesh m = tet_ball(2);
  const double volume = m.total_volume();
  // Make short interior edges: split every interior edge of the first tets close to one end.
  int made = 0;
  for (int t = 0; t < m.tet_slots() && made < 40; ++t) {
    if (!m.alive(t)) continue;
    const Tet v = m.tets[t];
    for (const auto& e : kTetEdge) {
      const int a = v[e[0]], b = v[e[1]];
      if (m.is_boundary_vertex(a) || m.is_boundary_vertex(b)) continue;
      if (split_edge(m, a, b, m.positions[a] + 0.05 * (m.positions[b] - m.positions[a]))) ++made;
      break;
    }
  }
  REQUIRE(made > 5);
  REQUIRE(m.check_invariants().ok);
  const std::vector<std::array<int, 3>> boundary = sorted_boundary(m);
  double longest = 0;
  auto scan = [&](const TetMesh& mesh, double min_len, int& short_interior, double& longest_edge) {
    short_interior = 0;
    longest_edge = 0;
    for (int t = 0; t < mesh.tet_slots(); ++t) {
      if (!mesh.alive(t)) continue;
      for (const auto& e : kTetEdge) {
        const int a = mesh.tets[t][e[0]], b = mesh.tets[t][e[1]];
        const double len = (mesh.positions[a] - mesh.positions[b]).norm();
        longest_edge = std::max(longest_edge, len);
        if (len < min_len && !(mesh.is_boundary_vertex(a) && mesh.is_boundary_vertex(b))) ++short_interior;
      }
    }
  };
  int short_before = 0;
  scan(m, 0.1, short_before, longest);
  REQUIRE(short_before > 0);
  const ShortEdgeCollapseStats s = collapse_short_edges(m, 0.1, 2.0 * longest);
  REQUIRE(s.collapses > 0);
  int short_after = 0;
  double longest_after = 0;
  scan(m, 0.1, short_after, longest_after);
  CHECK(short_after < short_before);
  REQUIRE(longest_after <= 2.0 * longest);
  REQUIRE(sorted_boundary(m) == boundary);  // same ids: nothing compacted yet
  m.compact();
  require_valid(m, volume);
}

TEST_CASE("collapse_short_edges rejects nonsensical bounds", "[collapse]") {
  TetMesh m = cube_six_tets();
  REQUIRE_THROWS_AS(collapse_short_edges(m, 0.0, 1.0), std::invalid_argument);
  REQUIRE_THROWS_AS(collapse_short_edges(m, 1.0, 0.5), std::invalid_argument);
}
