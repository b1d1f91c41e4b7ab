// Local topological operators (core/ops): edge split, flips 2-3/3-2/4-4/2-2, red refinement and
// longest-edge bisection, on small meshes built by hand (tests/mesh_builders.h).
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

#include "core/geometry/predicates.h"
#include "core/mesh/tet_mesh.h"
#include "core/ops/edge_split.h"
#include "core/ops/flips.h"
#include "core/ops/local_topology.h"
#include "core/ops/longest_edge_bisection.h"
#include "core/ops/red_refinement.h"
#include "core/quality/tet_quality.h"
#include "tests/mesh_builders.h"
#include "tests/mesh_checks.h"

using namespace advol;
using namespace advol::test;

namespace {

std::set<std::array<int, 2>> edge_set(const TetMesh& m) {
  std::set<std::array<int, 2>> edges;
  for (int t = 0; t < m.tet_slots(); ++t)
    if (m.alive(t))
      for (const auto& e : kTetEdge)
        edges.insert({std::min(m.tets[t][e[0]], m.tets[t][e[1]]), std::max(m.tets[t][e[0]], m.tets[t][e[1]])});
  return edges;
}

double max_edge_length(const TetMesh& m) {
  double longest = 0;
  for (const auto& e : edge_set(m)) longest = std::max(longest, (m.positions[e[0]] - m.positions[e[1]]).norm());
  return longest;
}

double min_scaled_jacobian(const TetMesh& m) {
  double worst = 1e300;
  for (int t = 0; t < m.tet_slots(); ++t) {
    if (!m.alive(t)) continue;
    const Tet& v = m.tets[t];
    worst = std::min(worst, tet_scaled_jacobian(m.positions[v[0]], m.positions[v[1]], m.positions[v[2]], m.positions[v[3]]));
  }
  return worst;
}

// Everything a refused operator must leave as it was.
struct Snapshot {
  std::vector<Vec3> positions;
  std::vector<Tet> tets, neighbours;
  std::vector<char> alive;
  std::vector<int> vertex_tet;
  explicit Snapshot(const TetMesh& m)
      : positions(m.positions), tets(m.tets), neighbours(m.neighbours), alive(m.tet_alive), vertex_tet(m.vertex_tet) {}
  bool same_as(const TetMesh& m) const {
    return positions == m.positions && tets == m.tets && neighbours == m.neighbours && alive == m.tet_alive &&
           vertex_tet == m.vertex_tet;
  }
};

bool identical(const TetMesh& a, const TetMesh& b) { return Snapshot(a).same_as(b); }

// True if p lies strictly inside tet t of m.
bool strictly_inside(const TetMesh& m, const Tet& t, const Vec3& p) {
  for (int i = 0; i < 4; ++i) {
    std::array<Vec3, 4> q = {m.positions[t[0]], m.positions[t[1]], m.positions[t[2]], m.positions[t[3]]};
    q[i] = p;
    if (orient3d(q[0], q[1], q[2], q[3]) <= 0) return false;
  }
  return true;
}

Vec3 centroid(const TetMesh& m, int t) {
  Vec3 c = Vec3::Zero();
  for (int v : m.tets[t]) c += 0.25 * m.positions[v];
  return c;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Edge split

TEST_CASE("split_edge on an interior edge of the cube: 6 tets become 12, attributes follow", "[ops]") {
  TetMesh m = cube_six_tets();
  const TetMesh original = m;
  auto& region = m.tet_attributes.get_or_add("region");
  for (int t = 0; t < m.tet_slots(); ++t) region[t] = t;
  auto& dist = m.vertex_attributes.get_or_add("dist");
  for (int v = 0; v < m.num_vertices(); ++v) dist[v] = 1.5 * v;

  const OpResult r = split_edge(m, 0, 6);  // the cube's space diagonal: interior, 6 tets around it
  REQUIRE(r.applied);
  CHECK(r.new_vertex == 8);
  CHECK(r.new_tets.size() == 12);
  CHECK(m.num_live_tets() == 12);
  CHECK(m.positions[8] == Vec3(0.5, 0.5, 0.5));
  CHECK_FALSE(m.is_boundary_vertex(8));
  CHECK_FALSE(edge_exists(m, 0, 6));
  CHECK(m.edge_shell(0, 8).size() == 6);
  CHECK(m.edge_shell(8, 6).size() == 6);
  CHECK(m.vertex_attributes.find("dist")->at(8) == Approx(0.5 * (0 + 1.5 * 6)));
  // Every new tet lies inside the tet it was cut from and carries that tet's attribute.
  const auto& region_after = *m.tet_attributes.find("region");
  for (int t : r.new_tets) {
    const int parent = static_cast<int>(region_after[t]);
    REQUIRE(parent >= 0);
    REQUIRE(parent < 6);
    CHECK(strictly_inside(original, original.tets[parent], centroid(m, t)));
  }
  require_valid(m, 1.0);
}

TEST_CASE("split_edge on boundary edges of the cube keeps the new vertex on the boundary", "[ops]") {
  TetMesh m = cube_six_tets();
  const size_t boundary_before = m.boundary_faces().size();
  // 0-1 is a cube edge (two boundary faces), 0-2 a face diagonal (two boundary faces in z = 0).
  for (auto e : {std::array<int, 2>{0, 1}, std::array<int, 2>{0, 2}}) {
    const EdgeRing before = edge_ring(m, e[0], e[1]);
    REQUIRE(before.ok);
    REQUIRE_FALSE(before.closed);
    const OpResult r = split_edge(m, e[0], e[1]);
    REQUIRE(r.applied);
    CHECK(r.new_tets.size() == 2 * before.tets.size());
    CHECK(m.is_boundary_vertex(r.new_vertex));
    CHECK(m.positions[r.new_vertex] == 0.5 * (m.positions[e[0]] + m.positions[e[1]]));
    require_valid(m, 1.0);
  }
  // Each split cuts its two boundary triangles in two.
  CHECK(m.boundary_faces().size() == boundary_before + 4);
}

TEST_CASE("split_edge refuses bad ids, missing edges and positions that invert a tet", "[ops]") {
  TetMesh m = cube_six_tets();
  const Snapshot before(m);
  CHECK(split_edge(m, 0, 0).refusal == OpRefusal::kBadInput);
  CHECK(split_edge(m, 0, 99).refusal == OpRefusal::kBadInput);
  CHECK(split_edge(m, 1, 7).refusal == OpRefusal::kNoSuchElement);  // not an edge of this mesh
  const OpResult far = split_edge(m, 0, 6, Vec3(5, 5, 5));
  CHECK_FALSE(far.applied);
  CHECK(far.refusal == OpRefusal::kWouldInvert);
  // Off the segment but inside every tet's reach is fine for an interior edge.
  CHECK(before.same_as(m));
  CHECK(m.num_vertices() == 8);
  const OpResult near = split_edge(m, 0, 6, Vec3(0.5, 0.5, 0.5) + Vec3(0.01, -0.005, 0.002));
  CHECK(near.applied);
  require_valid(m, 1.0);
}

// ---------------------------------------------------------------------------------------------
// Flips

TEST_CASE("flip_23 then flip_32 restores the original tets", "[ops]") {
  TetMesh m = two_tets_sharing_face();
  const auto original = tet_set(m);
  const double volume = m.total_volume();
  auto& region = m.tet_attributes.get_or_add("region");
  region[0] = region[1] = 7;
  const int face = m.local_index(0, 3);  // tet 0 is {0,1,2,3}: the face opposite 3 is the shared one
  REQUIRE(face >= 0);
  const OpResult r23 = flip_23(m, 0, face);
  REQUIRE(r23.applied);
  CHECK(r23.new_tets.size() == 3);
  CHECK(m.num_live_tets() == 3);
  const EdgeRing around = edge_ring(m, 3, 4);
  REQUIRE(around.ok);
  CHECK(around.closed);
  CHECK(around.tets.size() == 3);
  for (int t : r23.new_tets) CHECK(m.tet_attributes.find("region")->at(t) == 7);
  require_valid(m, volume);

  const OpResult r32 = flip_32(m, 3, 4);
  REQUIRE(r32.applied);
  CHECK(r32.new_tets.size() == 2);
  CHECK(tet_set(m) == original);
  require_valid(m, volume);
}

TEST_CASE("flip_23 and flip_32 refuse boundary faces, degenerate and non-convex configurations", "[ops]") {
  SECTION("boundary face") {
    TetMesh m = two_tets_sharing_face();
    const int li = m.local_index(0, m.tets[0][0]);  // face opposite vertex 0 of tet 0: a boundary face
    CHECK(flip_23(m, 0, li).refusal == OpRefusal::kWrongConfiguration);
    CHECK(flip_23(m, 0, 4).refusal == OpRefusal::kBadInput);
  }
  SECTION("segment between the apexes misses the shared triangle: a new tet would invert") {
    TetMesh m = two_tets_sharing_face(Vec3(3, 3, -1), Vec3(0.3, 0.3, 1));
    require_valid(m, m.total_volume());
    const Snapshot before(m);
    const int face = m.local_index(0, 3);
    const OpResult r = flip_23(m, 0, face);
    CHECK(r.refusal == OpRefusal::kWouldInvert);
    CHECK(before.same_as(m));
  }
  SECTION("cube tets whose apex segment touches the shared face on its edge: coplanar new tet") {
    TetMesh m = cube_six_tets();
    // Tets {0,1,2,6} and {0,2,3,6} share face 0,2,6; the segment 1-3 meets it on edge 0-2.
    int t = -1;
    for (int s = 0; s < m.tet_slots(); ++s) if (m.local_index(s, 1) >= 0 && m.local_index(s, 2) >= 0) t = s;
    REQUIRE(t >= 0);
    const int face = m.local_index(t, 1);
    REQUIRE(m.neighbours[t][face] != kNoTet);
    const Snapshot before(m);
    CHECK(flip_23(m, t, face).refusal == OpRefusal::kWouldInvert);
    CHECK(before.same_as(m));
  }
  SECTION("three tets around an edge whose link triangle lies beyond b") {
    TetMesh m;
    m.add_vertex(Vec3(0, 0, -1));
    m.add_vertex(Vec3(0, 0, 1));
    for (int k = 0; k < 3; ++k) {
      const double angle = 2.0 * M_PI * k / 3.0;
      m.add_vertex(Vec3(std::cos(angle), std::sin(angle), 5.0));
    }
    for (int k = 0; k < 3; ++k) add_positive_tet(m, {0, 1, 2 + k, 2 + (k + 1) % 3});
    m.rebuild_adjacency();
    require_valid(m, m.total_volume());
    const Snapshot before(m);
    CHECK(flip_32(m, 0, 1).refusal == OpRefusal::kWouldInvert);
    CHECK(before.same_as(m));
  }
  SECTION("3-2 on an edge that does not have three tets") {
    TetMesh m = cube_six_tets();
    CHECK(flip_32(m, 0, 6).refusal == OpRefusal::kWrongConfiguration);
    CHECK(flip_32(m, 1, 7).refusal == OpRefusal::kNoSuchElement);
  }
}

TEST_CASE("flip_44 on an octahedron of four tets, both diagonals", "[ops]") {
  for (auto diagonal : {std::array<int, 2>{2, 4}, std::array<int, 2>{5, 3}}) {
    TetMesh m = octahedron_four_tets();
    const double volume = m.total_volume();
    REQUIRE(volume == Approx(4.0 / 3.0));
    const OpResult r = flip_44(m, 0, 1, diagonal[0], diagonal[1]);
    REQUIRE(r.applied);
    CHECK(r.new_tets.size() == 4);
    CHECK_FALSE(edge_exists(m, 0, 1));
    const EdgeRing around = edge_ring(m, diagonal[0], diagonal[1]);
    REQUIRE(around.ok);
    // The square of the ring is inside the octahedron: the new edge is interior, with 4 tets.
    CHECK(around.closed);
    CHECK(around.tets.size() == 4);
    require_valid(m, volume);
    // Flipping back restores the first configuration.
    REQUIRE(flip_44(m, diagonal[0], diagonal[1], 0, 1).applied);
    CHECK(tet_set(m) == tet_set(octahedron_four_tets()));
  }
}

TEST_CASE("flip_44 refuses adjacent link vertices, wrong tet counts and inverting diagonals", "[ops]") {
  TetMesh m = octahedron_four_tets();
  const Snapshot before(m);
  CHECK(flip_44(m, 0, 1, 2, 3).refusal == OpRefusal::kWrongConfiguration);  // 2 and 3 are neighbours
  CHECK(flip_44(m, 0, 1, 2, 2).refusal == OpRefusal::kBadInput);
  CHECK(before.same_as(m));
  TetMesh cube = cube_six_tets();
  CHECK(flip_44(cube, 0, 6, 1, 3).refusal == OpRefusal::kWrongConfiguration);  // 6 tets around 0-6

  // Raise ring vertices 2 and 4 far above b: the segment 2-4 no longer crosses the axis 0-1.
  const double raised[4] = {5, 0, 5, 0};
  TetMesh high = octahedron_four_tets(raised);
  require_valid(high, high.total_volume());
  const double volume = high.total_volume();
  const Snapshot high_before(high);
  CHECK(flip_44(high, 0, 1, 2, 4).refusal == OpRefusal::kWouldInvert);
  CHECK(high_before.same_as(high));
  // The other diagonal 3-5 still crosses the axis at the origin, between 0 and 1.
  CHECK(flip_44(high, 0, 1, 3, 5).applied);
  require_valid(high, volume);
}

TEST_CASE("flip_22 on coplanar boundary faces, refused when not coplanar or not convex", "[ops]") {
  SECTION("coplanar pair") {
    TetMesh m = flat_boundary_pair();
    const double volume = m.total_volume();
    const OpResult r = flip_22(m, 0, 1, 3, 2);  // c, d in either order
    REQUIRE(r.applied);
    CHECK(r.new_tets.size() == 2);
    CHECK_FALSE(edge_exists(m, 0, 1));
    const EdgeRing around = edge_ring(m, 2, 3);
    REQUIRE(around.ok);
    CHECK_FALSE(around.closed);
    CHECK(around.tets.size() == 2);
    require_valid(m, volume);
    CHECK(flip_22(m, 2, 3, 0, 1).applied);  // and back
    CHECK(tet_set(m) == tet_set(flat_boundary_pair()));
  }
  SECTION("not coplanar: the boundary would change shape") {
    TetMesh m = flat_boundary_pair(Vec3(0, 1, 0.1));
    require_valid(m, m.total_volume());
    const Snapshot before(m);
    CHECK(flip_22(m, 0, 1, 2, 3).refusal == OpRefusal::kNotCoplanar);
    CHECK(flip_22(m, 0, 1, 2, 3, 1e-9).refusal == OpRefusal::kNotCoplanar);
    CHECK(before.same_as(m));
  }
  SECTION("coplanar up to rounding: exact test refuses, a tolerance accepts") {
    TetMesh m = flat_boundary_pair(Vec3(0, 1, 1e-12));
    const double volume = m.total_volume();
    CHECK(flip_22(m, 0, 1, 2, 3).refusal == OpRefusal::kNotCoplanar);
    CHECK(flip_22(m, 0, 1, 2, 3, 1e-9).applied);
    require_valid(m, volume);
  }
  SECTION("coplanar but not convex: a new tet would invert") {
    TetMesh m = flat_boundary_pair(Vec3(2, 3, 0));
    require_valid(m, m.total_volume());
    const Snapshot before(m);
    CHECK(flip_22(m, 0, 1, 2, 3).refusal == OpRefusal::kWouldInvert);
    CHECK(before.same_as(m));
  }
  SECTION("wrong configurations") {
    TetMesh m = flat_boundary_pair();
    CHECK(flip_22(m, 0, 1, 2, 4).refusal == OpRefusal::kWrongConfiguration);  // 4 is the middle of the ring
    TetMesh o = octahedron_four_tets();
    CHECK(flip_22(o, 0, 1, 2, 4).refusal == OpRefusal::kWrongConfiguration);  // interior edge
  }
}

// ---------------------------------------------------------------------------------------------
// Red refinement

TEST_CASE("red refinement of a single tet gives the 1-to-8 red pattern for every vertex labelling", "[ops]") {
  // Generic (non-dyadic) corners: the pieces of a face are coplanar only up to rounding.
  const Vec3 corner[4] = {Vec3(0.1, 0.2, 0.3), Vec3(1.3, 0.1, 0.2), Vec3(0.4, 1.1, 0.1), Vec3(0.3, 0.5, 1.2)};
  std::array<int, 4> order = {0, 1, 2, 3};
  int labellings = 0;
  do {
    ++labellings;
    TetMesh m = single_tet(corner[order[0]], corner[order[1]], corner[order[2]], corner[order[3]]);
    const double volume = m.total_volume();
    double shortest = 1e300;
    for (const auto& e : edge_set(m)) shortest = std::min(shortest, (m.positions[e[0]] - m.positions[e[1]]).norm());
    const RedRefineStats s = red_refine_long_edges(m, 0.99 * shortest);
    INFO("labelling " << order[0] << order[1] << order[2] << order[3]);
    CHECK(s.long_edges == 6);
    CHECK(s.refined_tets == 1);
    CHECK(s.splits == 6);
    CHECK(s.new_vertices == 6);
    CHECK(s.flips_22 == 4);  // one bad edge per face, all on the boundary
    CHECK(s.flips_44 == 0);
    CHECK(s.unflippable == 0);
    CHECK(m.num_live_tets() == 8);
    require_valid(m, volume);

    // Which original edge each new vertex halves (split_edge puts it at exactly this midpoint).
    std::map<int, std::array<int, 2>> parents;
    for (int v = 4; v < m.num_vertices(); ++v)
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
          if (m.positions[v] == 0.5 * (m.positions[i] + m.positions[j])) parents[v] = {i, j};
    REQUIRE(parents.size() == 6);
    auto shares = [](std::array<int, 2> e, int v) { return e[0] == v || e[1] == v; };
    int diagonals = 0;
    const auto edges = edge_set(m);
    CHECK(edges.size() == 25);  // 24 halves/midlines on the faces + 1 octahedron diagonal
    for (const auto& e : edges) {
      const double len = (m.positions[e[0]] - m.positions[e[1]]).norm();
      REQUIRE(e[1] >= 4);  // no edge joins two original corners
      const auto pb = parents.at(e[1]);
      if (e[0] < 4) {
        // A corner may only meet the midpoints of its own edges (never across a face).
        REQUIRE(shares(pb, e[0]));
        CHECK(len == Approx(0.5 * (m.positions[pb[0]] - m.positions[pb[1]]).norm()));
        continue;
      }
      const auto pa = parents.at(e[0]);
      const int common = shares(pb, pa[0]) ? pa[0] : shares(pb, pa[1]) ? pa[1] : -1;
      if (common < 0) { ++diagonals; continue; }
      // A midline: half the edge opposite the shared corner.
      const int u = pa[0] == common ? pa[1] : pa[0], w = pb[0] == common ? pb[1] : pb[0];
      CHECK(len == Approx(0.5 * (m.positions[u] - m.positions[w]).norm()));
    }
    CHECK(diagonals == 1);
  } while (std::next_permutation(order.begin(), order.end()));
  CHECK(labellings == 24);
}

TEST_CASE("red refinement keeps the shortest octahedron diagonal", "[ops]") {
  TetMesh m = single_tet(Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0.2, 1, 0), Vec3(0.3, 0.2, 1.5));
  red_refine_long_edges(m, 0.5);
  REQUIRE(m.num_live_tets() == 8);
  // The three candidates join midpoints of opposite edges; the kept one must be the shortest.
  auto mid = [&](int i, int j) { return Vec3(0.5 * (m.positions[i] + m.positions[j])); };
  const double len[3] = {(mid(0, 1) - mid(2, 3)).norm(), (mid(0, 2) - mid(1, 3)).norm(), (mid(0, 3) - mid(1, 2)).norm()};
  double interior = -1;
  for (const auto& e : edge_set(m)) {
    const Vec3 c = 0.5 * (m.positions[e[0]] + m.positions[e[1]]);
    // The diagonal passes through the centroid of the original tet.
    if ((c - 0.25 * (m.positions[0] + m.positions[1] + m.positions[2] + m.positions[3])).norm() < 1e-12)
      interior = (m.positions[e[0]] - m.positions[e[1]]).norm();
  }
  CHECK(interior == Approx(*std::min_element(len, len + 3)));
}

// Which original edge each vertex added by splits halves, found by its exact midpoint position.
std::map<int, std::array<int, 2>> split_parents(const TetMesh& refined, const TetMesh& original) {
  std::map<int, std::array<int, 2>> parents;
  const auto edges = edge_set(original);
  for (int v = original.num_vertices(); v < refined.num_vertices(); ++v)
    for (const auto& e : edges)
      if (refined.positions[v] == 0.5 * (original.positions[e[0]] + original.positions[e[1]])) parents[v] = e;
  return parents;
}

TEST_CASE("red refinement of the whole cube: corners meet only the midpoints of their own edges", "[ops]") {
  TetMesh m = cube_six_tets();
  const TetMesh original = m;
  const RedRefineStats s = red_refine_long_edges(m, 0.9);  // every edge (1, sqrt2, sqrt3) is long
  CHECK(s.passes == 1);
  CHECK(s.long_edges == 19);
  CHECK(s.refined_tets == 6);
  CHECK(s.splits == 19);
  CHECK(s.new_vertices == 19);
  CHECK(s.unflippable == 0);
  // 12 boundary faces and 6 interior faces, one bad edge each after the splits.
  CHECK(s.flips_22 == 12);
  CHECK(s.flips_44 == 6);
  CHECK(m.num_live_tets() == 48);
  require_valid(m, 1.0);
  const auto parents = split_parents(m, original);
  REQUIRE(parents.size() == 19);
  for (int corner = 0; corner < 8; ++corner) {
    std::set<int> neighbours;
    for (int t : m.vertex_star(corner))
      for (int v : m.tets[t]) if (v != corner) neighbours.insert(v);
    for (int v : neighbours) {
      INFO("corner " << corner << " meets vertex " << v);
      REQUIRE(parents.count(v) == 1);
      const auto e = parents.at(v);
      CHECK((e[0] == corner || e[1] == corner));
    }
  }
  CHECK(max_edge_length(m) == Approx(0.5 * std::sqrt(3.0)));
}

TEST_CASE("red refinement of part of a mesh closes the pattern in the neighbours", "[ops]") {
  TetMesh m = tet_ball(1);
  const double volume = m.total_volume();
  const double longest = max_edge_length(m);
  const int tets_before = m.num_live_tets();
  SECTION("as in the thesis: only tets on a long edge are refined") {
    const RedRefineStats s = red_refine_long_edges(m, 0.95 * longest);
    CHECK(s.long_edges > 0);
    CHECK(s.refined_tets < tets_before);  // only some tets have a long edge
    CHECK(s.splits > 0);
    CHECK(s.refused_splits == 0);
    require_valid(m, volume);
    CHECK(max_edge_length(m) < longest);
  }
  SECTION("with the closure, retried postponements and shortest diagonals: nothing is left unflipped") {
    RedRefineOptions robust;
    robust.retry_while_progress = true;
    robust.closure_min_split_edges = 4;
    robust.max_passes = 50;
    const RedRefineStats s = red_refine_long_edges(m, 0.3 * longest, robust);
    CHECK(s.passes >= 2);
    CHECK(s.unflippable == 0);
    CHECK(max_edge_length(m) <= 0.3 * longest);
    require_valid(m, volume);
    CHECK(min_scaled_jacobian(m) > 0.1);
  }
}

// Interior edges longer than l with at least one boundary end, as sorted vertex pairs.
std::set<std::array<int, 2>> long_interior_edges_at_boundary(const TetMesh& m, double l) {
  std::set<std::array<int, 2>> out;
  for (const auto& e : edge_set(m)) {
    if (!(m.is_boundary_vertex(e[0]) || m.is_boundary_vertex(e[1]))) continue;
    if ((m.positions[e[0]] - m.positions[e[1]]).norm() <= l) continue;
    if (edge_ring(m, e[0], e[1]).closed) out.insert(e);
  }
  return out;
}

TEST_CASE("red refinement of the active front, as the thesis's code does it", "[ops]") {
  TetMesh m = tet_ball(1);
  const double volume = m.total_volume();
  RedRefineOptions front;
  front.scope = RedScope::kActiveFront;
  SECTION("one active vertex: only the boundary tets under its faces are refined red") {
    const int apex = [&] {
      for (int v = 0; v < m.num_vertices(); ++v) if (m.is_boundary_vertex(v)) return v;
      return -1;
    }();
    REQUIRE(apex >= 0);
    std::vector<double>& active = m.vertex_attributes.get_or_add("active", 0.0);
    active[apex] = 1.0;
    std::set<int> under_apex_faces;
    for (const BoundaryFace& f : m.boundary_faces()) {
      const auto tri = m.face_vertices(f.tet, f.local);
      if (std::find(tri.begin(), tri.end(), apex) != tri.end()) under_apex_faces.insert(f.tet);
    }
    const int boundary_faces_before = static_cast<int>(m.boundary_faces().size());
    const double l = 0.5 * max_edge_length(m);  // every boundary edge at the apex is long
    const RedRefineStats s = red_refine_long_edges(m, l, front);
    CHECK(s.refined_tets == static_cast<long long>(under_apex_faces.size()));
    CHECK(s.long_edges > 0);
    require_valid(m, volume);
    // Each face at the apex is cut in 4; the faces across their outer edges in 2; the rest untouched.
    const int boundary_faces_after = static_cast<int>(m.boundary_faces().size());
    CHECK(boundary_faces_after > boundary_faces_before);
    CHECK(boundary_faces_after < 4 * boundary_faces_before);
  }
  SECTION("no active vertex: no red refinement, every long interior edge at the boundary split once") {
    const double l = 0.6 * max_edge_length(m);
    const auto expected = long_interior_edges_at_boundary(m, l);
    REQUIRE(!expected.empty());
    const int boundary_faces_before = static_cast<int>(m.boundary_faces().size());
    const RedRefineStats s = red_refine_long_edges(m, l, front);
    CHECK(s.refined_tets == 0);
    CHECK(s.interior_splits == static_cast<long long>(expected.size()));
    CHECK(static_cast<int>(m.boundary_faces().size()) == boundary_faces_before);  // the boundary is untouched
    require_valid(m, volume);
  }
}

TEST_CASE("red refinement of the cube until every edge is at most 1/8", "[ops]") {
  TetMesh m = cube_six_tets();
  const double l = 0.125;
  auto report = [&](const char* what, const RedRefineStats& s) {
    WARN(what << ": passes " << s.passes << ", long edges " << s.long_edges << ", refined tets " << s.refined_tets
              << ", splits " << s.splits << ", 2-2 " << s.flips_22 << ", 4-4 " << s.flips_44 << ", diagonal "
              << s.diagonal_flips << ", postponed " << s.postponed << ", unflippable " << s.unflippable
              << ", tets " << m.num_live_tets() << ", max edge " << max_edge_length(m) << ", min SJ "
              << min_scaled_jacobian(m));
  };
  SECTION("robust options: every pass is a clean 1-to-8 of Kuhn simplices") {
    RedRefineOptions robust;
    robust.max_passes = 50;
    robust.retry_while_progress = true;
    robust.closure_min_split_edges = 4;
    const RedRefineStats s = red_refine_long_edges(m, l, robust);
    report("red cube to 1/8 (robust)", s);
    require_valid(m, 1.0);
    CHECK(max_edge_length(m) <= l);
    // Edges h, h*sqrt2, h*sqrt3: h must reach 1/16, four uniform passes, 6 * 8^4 tets.
    CHECK(s.passes == 4);
    CHECK(m.num_live_tets() == 6 * 4096);
    CHECK(s.unflippable == 0);
    // The diagonal tie-break picks the Freudenthal diagonal, whose 8 children are Kuhn simplices
    // again (scaled Jacobian 1/sqrt3).
    CHECK(min_scaled_jacobian(m) == Approx(1.0 / std::sqrt(3.0)));
  }
  SECTION("thesis postponement rule (defaults)") {
    RedRefineOptions until_done;
    until_done.max_passes = 50;
    const RedRefineStats s = red_refine_long_edges(m, l, until_done);
    report("red cube to 1/8 (defaults)", s);
    require_valid(m, 1.0);
    CHECK(max_edge_length(m) <= l);
    CHECK(min_scaled_jacobian(m) > 0.1);
  }
}

TEST_CASE("red refinement and longest-edge bisection are deterministic", "[ops]") {
  TetMesh a = tet_ball(1), b = tet_ball(1);
  REQUIRE(identical(a, b));
  const double l = 0.6 * max_edge_length(a);
  RedRefineOptions opts;
  opts.max_passes = 3;
  const RedRefineStats sa = red_refine_long_edges(a, l, opts), sb = red_refine_long_edges(b, l, opts);
  CHECK(sa.splits == sb.splits);
  CHECK(sa.flips_44 == sb.flips_44);
  CHECK(identical(a, b));
  TetMesh c = tet_ball(1), d = tet_ball(1);
  longest_edge_bisection(c, l);
  longest_edge_bisection(d, l);
  CHECK(identical(c, d));
}

TEST_CASE("red refinement refuses a non-positive length", "[ops]") {
  TetMesh m = single_tet();
  CHECK_THROWS_AS(red_refine_long_edges(m, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(red_refine_long_edges(m, std::nan("")), std::invalid_argument);
  CHECK_THROWS_AS(longest_edge_bisection(m, -1.0), std::invalid_argument);
}

TEST_CASE("tet_ball builder: a valid ball with its boundary on the unit sphere", "[ops]") {
  TetMesh m = tet_ball(2);
  require_valid(m, m.total_volume());
  CHECK(m.num_live_tets() == 8 * 64);
  CHECK(m.total_volume() < 4.0 / 3.0 * M_PI);
  CHECK(m.total_volume() > 0.8 * 4.0 / 3.0 * M_PI);
  int on_sphere = 0, boundary = 0;
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (!m.is_boundary_vertex(v)) continue;
    ++boundary;
    if (std::abs(m.positions[v].norm() - 1.0) < 1e-12) ++on_sphere;
  }
  CHECK(on_sphere == boundary);
}

// ---------------------------------------------------------------------------------------------
// Longest-edge bisection

TEST_CASE("longest-edge bisection of the cube until every edge is at most 1/8", "[ops]") {
  TetMesh m = cube_six_tets();
  const LongestEdgeStats s = longest_edge_bisection(m, 0.125);
  require_valid(m, 1.0);
  CHECK(max_edge_length(m) <= 0.125);
  CHECK(s.refused_splits == 0);
  CHECK(s.splits == s.new_vertices);
  CHECK(min_scaled_jacobian(m) > 0.1);
  WARN("longest-edge cube to 1/8: passes " << s.passes << ", splits " << s.splits << ", tets "
                                           << m.num_live_tets() << ", min SJ " << min_scaled_jacobian(m));
}

TEST_CASE("longest-edge bisection of part of a ball keeps it valid and never lengthens an edge", "[ops]") {
  TetMesh m = tet_ball(1);
  const double volume = m.total_volume();
  const double l = 0.5 * max_edge_length(m);
  auto& region = m.tet_attributes.get_or_add("region");
  for (int t = 0; t < m.tet_slots(); ++t) region[t] = 3;
  const LongestEdgeStats s = longest_edge_bisection(m, l);
  CHECK(s.passes > 0);
  CHECK(s.splits > 0);
  require_valid(m, volume);
  CHECK(max_edge_length(m) <= l);
  // Attributes of the parent tets reach every child.
  for (int t = 0; t < m.tet_slots(); ++t) if (m.alive(t)) REQUIRE(m.tet_attributes.find("region")->at(t) == 3);
  LongestEdgeOptions none;
  none.max_passes = 0;
  TetMesh n = tet_ball(1);
  CHECK(longest_edge_bisection(n, l, none).splits == 0);
}

TEST_CASE("walk_edge_ring finds an edge's ring by walking neighbours: edge_ring's cycle from the tet it starts at", "[ops]") {
  const TetMesh closed = test::octahedron_four_tets();  // four tets around the interior axis 0-1
  const EdgeRing canonical = edge_ring(closed, 0, 1);
  REQUIRE(canonical.ok);
  REQUIRE(canonical.closed);
  EdgeRing w;  // one buffer for every walk, as the flips reuse it: each walk starts afresh
  for (int t = 0; t < closed.tet_slots(); ++t) {
    walk_edge_ring(closed, t, 0, 1, 10, w);
    CHECK(w.closed);
    REQUIRE(w.tets.size() == 4);
    CHECK(w.tets.front() == t);
    // The same cycle in the same direction: a rotation of edge_ring's tets and ring.
    const auto at = std::find(canonical.tets.begin(), canonical.tets.end(), t) - canonical.tets.begin();
    for (size_t k = 0; k < 4; ++k) {
      CHECK(w.tets[k] == canonical.tets[(at + k) % 4]);
      CHECK(w.ring[k] == canonical.ring[(at + k) % 4]);
    }
    EdgeRing limited;
    walk_edge_ring(closed, t, 0, 1, 3, limited);
    CHECK_FALSE(limited.closed);  // more tets than the limit
  }
  const Tet& first = closed.tets[0];
  int a = -1, b = -1;  // a boundary edge of the first tet: the ring vertices it holds
  for (int u : first) if (u != 0 && u != 1) (a < 0 ? a : b) = u;
  walk_edge_ring(closed, 0, a, b, 10, w);  // after a closed ring in the same buffer
  CHECK_FALSE(w.closed);
  CHECK_FALSE(w.ok);
  CHECK(w.tets.size() < 4);
}
