// Change snapshots, and the memories that let refinement retry only what changed since its last call:
// a snapshot marks what changed and nothing else, and every operator with a memory gives the same
// mesh and the same counts as without one, call after call.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/geometry/predicates.h"
#include "core/ops/boundary_peel.h"
#include "core/mesh/change_snapshot.h"
#include "core/ops/edge_split.h"
#include "core/ops/longest_edge_bisection.h"
#include "core/ops/quality_flips.h"
#include "core/ops/short_edge_collapse.h"
#include "mesh_builders.h"

using namespace advol;

namespace {

int count(const std::vector<char>& flags) { return static_cast<int>(std::count(flags.begin(), flags.end(), 1)); }

// Vertices sharing a live tet with v (v included).
std::vector<char> star_vertices(const TetMesh& m, int v) {
  std::vector<char> in(m.num_vertices(), 0);
  for (int t : m.vertex_star(v))
    for (int u : m.tets[t]) in[u] = 1;
  return in;
}

// Moves v by d unless that would flatten or invert a tet of its star.
void nudge(TetMesh& m, int v, const Vec3& d) {
  const Vec3 old = m.positions[v];
  m.positions[v] += d;
  for (int t : m.vertex_star(v)) {
    const Tet& q = m.tets[t];
    if (orient3d(m.positions[q[0]], m.positions[q[1]], m.positions[q[2]], m.positions[q[3]]) <= 0) {
      m.positions[v] = old;
      return;
    }
  }
}

double mean_edge(const TetMesh& m) {
  double sum = 0;
  long n = 0;
  for (int t = 0; t < m.tet_slots(); ++t)
    if (m.alive(t))
      for (const auto& e : kTetEdge) {
        sum += (m.positions[m.tets[t][e[0]]] - m.positions[m.tets[t][e[1]]]).norm();
        ++n;
      }
  return sum / static_cast<double>(n);
}

}  // namespace

TEST_CASE("change snapshot: nothing changed until something does, then that vertex and its star", "[ops][snapshot]") {
  TetMesh m = test::tet_ball(1);
  ChangeSnapshot never;
  CHECK(count(never.changed_vertices(m)) == m.num_vertices());  // no snapshot: everything may have changed

  ChangeSnapshot snap;
  snap.take(m);
  CHECK(count(snap.changed_vertices(m)) == 0);
  CHECK(count(snap.stale_stars(m)) == 0);

  SECTION("a moved vertex: it changed, and every star that holds it is stale") {
    const int v = 0;  // the ball's centre
    m.positions[v] += Vec3(1e-3, 0, 0);
    const std::vector<char> changed = snap.changed_vertices(m), stale = snap.stale_stars(m);
    CHECK(count(changed) == 1);
    CHECK(changed[v] == 1);
    CHECK(stale == star_vertices(m, v));
  }
  SECTION("a watched attribute changed; an unwatched one does not count") {
    ChangeSnapshot scale_snap({"size_scale"});
    scale_snap.take(m);
    m.vertex_attributes.get_or_add("active", 0.0)[3] = 1.0;
    CHECK(count(scale_snap.changed_vertices(m)) == 0);
    m.vertex_attributes.get_or_add("size_scale", 1.0);  // a new array of ones is a change for every vertex
    CHECK(count(scale_snap.changed_vertices(m)) == m.num_vertices());
    scale_snap.take(m);
    m.vertex_attributes.get_or_add("size_scale", 1.0)[3] = 0.5;
    const std::vector<char> changed = scale_snap.changed_vertices(m);
    CHECK(count(changed) == 1);
    CHECK(changed[3] == 1);
  }
  SECTION("a split edge: the vertices of the new tets changed, the others did not") {
    const Tet first = m.tets[0];
    const OpResult r = split_edge(m, first[0], first[1]);
    REQUIRE(r);
    std::vector<char> expected(m.num_vertices(), 0);
    for (int t : r.new_tets)
      for (int u : m.tets[t]) expected[u] = 1;
    // (the tets beside them have new neighbours, but the same vertices and boundary faces)
    CHECK(snap.changed_vertices(m) == expected);
    CHECK(count(expected) < m.num_vertices());
  }
}

TEST_CASE("change snapshot: a peeled tet changes the tets it leaves with new boundary faces", "[ops][snapshot]") {
  TetMesh m = test::cube_six_tets();  // every tet has two faces on the cube's boundary
  const int peel = 0;
  // The tets across its other faces get those faces on the boundary: their vertices changed.
  std::vector<char> expected(m.num_vertices(), 0);
  for (int n : m.neighbours[peel])
    if (n != kNoTet)
      for (int u : m.tets[n]) expected[u] = 1;
  ChangeSnapshot snap;
  snap.take(m);
  REQUIRE(peel_boundary_tet(m, peel));
  CHECK(snap.changed_vertices(m) == expected);
  for (int u : m.tets[peel]) CHECK((expected[u] == 1 || m.vertex_tet[u] == kNoTet));  // the peeled tet's too

  SECTION("across compact(), which renumbers, the same vertices under their new ids") {
    const std::vector<int> map = m.compact();
    std::vector<char> renumbered(m.num_vertices(), 0);
    for (size_t old = 0; old < map.size(); ++old)
      if (map[old] >= 0) renumbered[map[old]] = expected[old];
    CHECK(snap.changed_vertices(m) == renumbered);
    CHECK(snap.vertex_now(m, static_cast<int>(map.size()) - 1) == map.back());
    m.compact();  // a second one: the snapshot cannot follow two
    CHECK(count(snap.changed_vertices(m)) == m.num_vertices());
    CHECK(snap.vertex_now(m, 0) == -1);
  }
}

TEST_CASE("refinement memories: the same meshes and counts as without them, call after call", "[ops][snapshot]") {
  TetMesh m = test::tet_ball(3);
  for (int v = 0; v < m.num_vertices(); ++v)
    if (!m.is_boundary_vertex(v)) nudge(m, v, 0.06 * Vec3(std::sin(3.1 * v), std::cos(1.7 * v), std::sin(0.9 * v + 1)));
  const double h = mean_edge(m);
  TetMesh twin = m;  // refined without memories
  LongestEdgeMemory split_memory;
  ShortEdgeCollapseMemory collapse_memory;
  QualityFlipMemory flip_memory;
  const QualityFlipOptions flips{0.9, 3, 1e-3, true};
  long long remembered_refusals = 0, remembered_tries = 0, scanned_with = 0, scanned_without = 0;
  for (int round = 0; round < 8; ++round) {
    // Between calls, the rest of the loop moves a few vertices and lowers one local length.
    for (TetMesh* mesh : {&m, &twin}) {
      for (int k = 0; k < 3; ++k) {
        const int v = (37 * round + 11 * k) % mesh->num_vertices();
        if (mesh->vertex_tet[v] != kNoTet) nudge(*mesh, v, 0.1 * h * Vec3(std::cos(round + k), std::sin(2.0 * k), 0.5));
      }
      std::vector<double>& scale = mesh->vertex_attributes.get_or_add(kSizeScaleAttribute, 1.0);
      scale[(53 * round) % mesh->num_vertices()] = 0.7;
      if (round % 2 == 1) mesh->compact();  // as the loop does after refining: the memories follow it
    }
    const LongestEdgeStats split_a = longest_edge_bisection(m, EdgeSizing(1.3 * h, m), {}, &split_memory);
    const LongestEdgeStats split_b = longest_edge_bisection(twin, EdgeSizing(1.3 * h, twin));
    CHECK(split_a.splits == split_b.splits);
    CHECK(split_a.long_edges == split_b.long_edges);
    scanned_with += split_a.scanned_tets;
    scanned_without += split_b.scanned_tets;
    const ShortEdgeCollapseStats collapse_a =
        collapse_short_edges(m, EdgeSizing(0.8 * h, m), EdgeSizing(1.3 * h, m), {}, &collapse_memory);
    const ShortEdgeCollapseStats collapse_b = collapse_short_edges(twin, EdgeSizing(0.8 * h, twin), EdgeSizing(1.3 * h, twin));
    CHECK(collapse_a.collapses == collapse_b.collapses);
    CHECK(collapse_a.short_edges == collapse_b.short_edges);
    CHECK(collapse_a.refused_quality == collapse_b.refused_quality);
    CHECK(collapse_a.refused_length == collapse_b.refused_length);
    CHECK(collapse_a.refused_topology == collapse_b.refused_topology);
    CHECK(collapse_a.refused_inversion == collapse_b.refused_inversion);
    remembered_refusals += collapse_a.remembered;
    const QualityFlipStats flips_a = improve_by_flips(m, flips, &flip_memory);
    const QualityFlipStats flips_b = improve_by_flips(twin, flips);
    CHECK(flips_a.total() == flips_b.total());
    CHECK(flips_a.passes == flips_b.passes);
    remembered_tries += flips_a.remembered;
    REQUIRE(m.tets == twin.tets);
    REQUIRE(m.positions == twin.positions);
    REQUIRE(m.check_invariants().ok);
  }
  // The memories did work: refusals and fruitless tries carried over, and scans looked at fewer tets.
  CHECK(remembered_refusals > 0);
  CHECK(remembered_tries > 0);
  CHECK(scanned_with < scanned_without);
}

TEST_CASE("short-edge collapse: passes that look only around what the last one changed collapse as full scans do", "[ops][snapshot]") {
  // One call of several passes (each after the first finds short edges only around the vertices the
  // last one touched) against calls of one pass each (each scans every tet).
  TetMesh m = test::tet_ball(3);
  for (int v = 0; v < m.num_vertices(); ++v)
    if (!m.is_boundary_vertex(v)) nudge(m, v, 0.08 * Vec3(std::sin(3.1 * v), std::cos(1.7 * v), std::sin(0.9 * v + 1)));
  const double h = mean_edge(m);
  TetMesh twin = m;
  ShortEdgeCollapseOptions several, one;
  several.max_passes = 4;
  one.max_passes = 1;
  const ShortEdgeCollapseStats together = collapse_short_edges(m, EdgeSizing(0.9 * h, m), EdgeSizing(1.5 * h, m), several);
  REQUIRE(together.passes >= 2);  // so the passes after the first are exercised
  long long collapses = 0;
  for (long long pass = 0; pass < together.passes; ++pass)
    collapses += collapse_short_edges(twin, EdgeSizing(0.9 * h, twin), EdgeSizing(1.5 * h, twin), one).collapses;
  CHECK(collapses == together.collapses);
  CHECK(m.tets == twin.tets);
  CHECK(m.check_invariants().ok);
}

TEST_CASE("refinement memories forget what was made with other bounds", "[ops][snapshot]") {
  TetMesh m = test::tet_ball(2);
  const double h = mean_edge(m);
  ShortEdgeCollapseMemory memory;
  collapse_short_edges(m, EdgeSizing(0.8 * h, m), EdgeSizing(1.3 * h, m), {}, &memory);
  TetMesh twin = m;
  // Other bounds: the refusals of the first call are not carried over.
  const ShortEdgeCollapseStats with = collapse_short_edges(m, EdgeSizing(0.9 * h, m), EdgeSizing(1.3 * h, m), {}, &memory);
  const ShortEdgeCollapseStats without = collapse_short_edges(twin, EdgeSizing(0.9 * h, twin), EdgeSizing(1.3 * h, twin));
  CHECK(with.remembered == 0);
  CHECK(with.collapses == without.collapses);
  CHECK(m.tets == twin.tets);
}
