// Quality-driven flips: they apply only when the minimum mean ratio improves, keep the mesh valid and
// the volume and boundary unchanged.
#include <catch2/catch.hpp>

#include "core/ops/flips.h"
#include "core/ops/local_topology.h"
#include "core/ops/quality_flips.h"
#include "core/ops/touch_clock.h"
#include "core/quality/mesh_quality.h"
#include "mesh_builders.h"
#include "mesh_checks.h"

using namespace advol;
using advol::test::min_mean_ratio;

namespace {

// Three tets around the edge a-b (a above, b below an equilateral triangle x, y, z), height h.
TetMesh three_around_edge(double h) {
  TetMesh m;
  const double s = std::sqrt(3.0) / 2;
  for (const Vec3& p : {Vec3(0, 0, h), Vec3(0, 0, -h), Vec3(1, 0, 0), Vec3(-0.5, s, 0), Vec3(-0.5, -s, 0)}) m.add_vertex(p);
  test::add_positive_tet(m, {0, 1, 2, 3});
  test::add_positive_tet(m, {0, 1, 3, 4});
  test::add_positive_tet(m, {0, 1, 4, 2});
  m.rebuild_adjacency();
  return m;
}

// Five tets around the edge a-b (a above, b below a regular pentagon of radius 1), height h.
TetMesh five_around_edge(double h) {
  TetMesh m;
  m.add_vertex(Vec3(0, 0, h));
  m.add_vertex(Vec3(0, 0, -h));
  for (int k = 0; k < 5; ++k) m.add_vertex(Vec3(std::cos(2 * M_PI * k / 5), std::sin(2 * M_PI * k / 5), 0));
  for (int k = 0; k < 5; ++k) test::add_positive_tet(m, {0, 1, 2 + k, 2 + (k + 1) % 5});
  m.rebuild_adjacency();
  return m;
}

}  // namespace

TEST_CASE("edge removal replaces the five tets around an edge by the six of a triangulation of its link", "[ops][flips]") {
  TetMesh m = five_around_edge(2.0);
  const double volume = m.total_volume();
  const size_t boundary_faces = m.boundary_faces().size();
  const std::vector<std::array<int, 3>> fan = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}};
  const OpResult r = flip_edge_removal(m, 0, 1, fan);
  REQUIRE(r.applied);
  CHECK(r.new_tets.size() == 6);
  CHECK(m.num_live_tets() == 6);
  CHECK_FALSE(edge_exists(m, 0, 1));
  REQUIRE(m.check_invariants().ok);
  CHECK(m.total_volume() == Approx(volume));
  CHECK(m.boundary_faces().size() == boundary_faces);

  SECTION("and refuses what is not a triangulation of the link, leaving the mesh alone") {
    TetMesh fresh = five_around_edge(2.0);
    const std::vector<Tet> tets = fresh.tets;
    CHECK_FALSE(flip_edge_removal(fresh, 0, 1, {{0, 1, 2}, {0, 2, 3}}));              // too few
    CHECK_FALSE(flip_edge_removal(fresh, 0, 1, {{0, 1, 2}, {0, 2, 3}, {0, 2, 4}}));   // overlapping
    CHECK_FALSE(flip_edge_removal(fresh, 0, 1, {{0, 1, 2}, {0, 2, 3}, {1, 3, 4}}));   // crossing diagonals
    CHECK_FALSE(flip_edge_removal(fresh, 0, 2, fan));  // a boundary edge: its open ring holds 3 vertices
    CHECK(fresh.tets == tets);
  }
}

TEST_CASE("edge removal of a boundary edge closes its open ring by the new boundary edge between the ring's ends", "[ops][flips]") {
  TetMesh m = five_around_edge(2.0);
  // Boundary edge 0-2 (apex to a pentagon corner): two tets, open ring from one pentagon neighbour of
  // 2 through the bottom apex 1 to the other.
  const EdgeRing ring = edge_ring(m, 0, 2);
  REQUIRE(ring.ok);
  REQUIRE_FALSE(ring.closed);
  REQUIRE(ring.ring.size() == 3);
  const int c = ring.ring.front(), d = ring.ring.back();
  const double volume = m.total_volume();
  const size_t boundary_faces = m.boundary_faces().size();
  const double removed = std::abs((m.positions[2] - m.positions[0]).dot((m.positions[c] - m.positions[0]).cross(m.positions[d] - m.positions[0]))) / 6;
  const OpResult r = flip_edge_removal(m, 0, 2, {{0, 1, 2}});
  REQUIRE(r.applied);
  CHECK(r.new_tets.size() == 2);
  CHECK_FALSE(edge_exists(m, 0, 2));
  CHECK(edge_exists(m, c, d));
  REQUIRE(m.check_invariants().ok);
  CHECK(m.boundary_faces().size() == boundary_faces);  // two faces out, two in
  // The convex ball loses the tet (0, 2, c, d) under the old faces: a dent along the new edge cd.
  CHECK(m.total_volume() == Approx(volume - removed));

  SECTION("and the removal of the new edge cd restores 0-2 and the volume") {
    const EdgeRing back = edge_ring(m, c, d);  // a boundary edge whose ring runs from 0 to 2
    REQUIRE(back.ok);
    REQUIRE_FALSE(back.closed);
    CHECK(std::minmax(back.ring.front(), back.ring.back()) == std::minmax(0, 2));
    REQUIRE(flip_edge_removal(m, c, d, {{0, 1, 2}}).applied);
    CHECK(edge_exists(m, 0, 2));
    REQUIRE(m.check_invariants().ok);
    CHECK(m.total_volume() == Approx(volume));
  }
}

TEST_CASE("quality flips remove an edge with five tets where the new tets are better, and only there", "[ops][flips]") {
  QualityFlipOptions o;
  o.threshold = 1.0;
  o.edge_removal = true;
  // Long axis: the five tets are needles (min mean ratio about 0.5), the six of a fan are better.
  TetMesh m = five_around_edge(2.0);
  const double before = min_mean_ratio(m), volume = m.total_volume();
  const QualityFlipStats s = improve_by_flips(m, o);
  CHECK(s.edge_removals == 1);
  CHECK(min_mean_ratio(m) > before);
  REQUIRE(m.check_invariants().ok);
  CHECK(m.total_volume() == Approx(volume));

  // Short axis: the five tets are near regular and any triangulation of the link is flatter.
  TetMesh good = five_around_edge(0.5);
  const double good_before = min_mean_ratio(good);
  CHECK(improve_by_flips(good, o).edge_removals == 0);
  CHECK(min_mean_ratio(good) == good_before);
  // Without edge_removal the long-axis ring stays as it is (no 3-2 or 4-4 applies to it).
  TetMesh off = five_around_edge(2.0);
  o.edge_removal = false;
  CHECK(improve_by_flips(off, o).total() == 0);
}

TEST_CASE("quality flips replace three needles around a long edge by two good tets", "[ops][flips]") {
  TetMesh m = three_around_edge(1.0);
  const double before = min_mean_ratio(m), volume = m.total_volume();
  const TriMesh boundary_before = m.boundary_surface();
  QualityFlipOptions o;
  o.threshold = 1.0;
  const QualityFlipStats s = improve_by_flips(m, o);
  // The three tets share only interior faces around ab; the 3-2 flip is the only one possible.
  CHECK(s.flips_32 == 1);
  CHECK(m.num_live_tets() == 2);
  CHECK(min_mean_ratio(m) > before);
  CHECK(m.check_invariants().ok);
  CHECK(m.total_volume() == Approx(volume));
  CHECK(m.boundary_faces().size() == boundary_before.faces.size());
}

TEST_CASE("quality flips leave a mesh alone when no flip would improve it", "[ops][flips]") {
  // With a, b close to the triangle the two tets of the 3-2 result would be flatter than the three.
  TetMesh m = three_around_edge(0.05);
  QualityFlipOptions o;
  o.threshold = 1.0;
  const double before = min_mean_ratio(m);
  const QualityFlipStats s = improve_by_flips(m, o);
  CHECK(s.total() == 0);
  CHECK(min_mean_ratio(m) == before);
  CHECK(m.num_live_tets() == 3);
}

TEST_CASE("quality flips on a jittered ball never lower the minimum, move no vertex and keep the boundary", "[ops][flips]") {
  TetMesh m = test::tet_ball(2);
  // Jitter interior vertices deterministically to make bad tets.
  for (int v = 0; v < m.num_vertices(); ++v)
    if (!m.is_boundary_vertex(v)) m.positions[v] += 0.08 * Vec3(std::sin(3.1 * v), std::cos(1.7 * v), std::sin(0.9 * v + 1));
  REQUIRE(m.check_invariants().ok);
  const double before = min_mean_ratio(m), volume = m.total_volume();
  const TriMesh boundary_before = m.boundary_surface();
  const std::vector<Vec3> positions = m.positions;
  QualityFlipOptions o{0.9, 5, 1e-3};
  SECTION("with 2-3, 3-2 and 4-4 flips") {}
  SECTION("and with edge removal too") { o.edge_removal = true; }
  const QualityFlipStats s = improve_by_flips(m, o);
  CHECK(s.total() > 0);  // the jitter leaves tets under 0.9 that a flip improves
  if (o.edge_removal) CHECK(s.edge_removals > 0);
  CHECK(m.check_invariants().ok);
  CHECK(min_mean_ratio(m) >= before);
  CHECK(m.total_volume() == Approx(volume));
  // Flips move no vertex and leave M's boundary as it was, face for face.
  CHECK(m.positions == positions);
  std::vector<Tri> faces_before = boundary_before.faces, faces_after = m.boundary_surface().faces;
  for (auto* faces : {&faces_before, &faces_after}) {
    for (Tri& t : *faces) std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    std::sort(faces->begin(), faces->end());
  }
  CHECK(faces_after == faces_before);
}

TEST_CASE("touch clock: a failed try stands until an operator touches one of its vertices", "[flips]") {
  TetMesh m = test::two_tets_sharing_face();
  TouchClock clock(m.num_vertices());
  const std::uint64_t tried = clock.now();
  CHECK(clock.untouched_since(m.tets[0], tried));
  CHECK_FALSE(clock.untouched_since(m.tets[0], TouchClock::kNever));  // nothing remembered: try
  clock.touch(m, {1});  // tet 1 shares three vertices with tet 0
  CHECK_FALSE(clock.untouched_since(m.tets[0], tried));
  CHECK(clock.untouched_since(m.tets[0], clock.now()));  // a try after the touch stands
  const Tet& upper = m.tets[1];
  int apex = -1;  // tet 1's vertex that tet 0 lacks
  for (int u : upper) if (m.local_index(0, u) < 0) apex = u;
  CHECK_FALSE(clock.untouched_since({apex}, tried));
  CHECK_FALSE(clock.untouched_since({m.num_vertices()}, clock.now()));  // a vertex it never saw: try
}

TEST_CASE("quality flips with floors leave no new tet under them", "[ops][flips]") {
  TetMesh m = test::tet_ball(2);
  for (int v = 0; v < m.num_vertices(); ++v)
    if (!m.is_boundary_vertex(v)) m.positions[v] += 0.08 * Vec3(std::sin(3.1 * v), std::cos(1.7 * v), std::sin(0.9 * v + 1));
  QualityFlipOptions o{0.9, 5, 1e-3};
  o.edge_removal = true;
  TetMesh unfloored = m;
  const QualityFlipStats free_flips = improve_by_flips(unfloored, o);
  const MeshQualityBrief before = mesh_quality_brief(m);
  SECTION("floors at the mesh's worst: the worst scaled Jacobian and dihedral angle cannot fall") {
    o.min_scaled_jacobian = before.min_sj;
    o.min_dihedral_deg = before.min_dihedral_deg;
    const QualityFlipStats s = improve_by_flips(m, o);
    CHECK(s.total() > 0);
    CHECK(s.total() <= free_flips.total());
    const MeshQualityBrief after = mesh_quality_brief(m);
    CHECK(after.min_sj >= before.min_sj);
    CHECK(after.min_dihedral_deg >= before.min_dihedral_deg);
    CHECK(m.check_invariants().ok);
  }
  SECTION("floors no tet reaches: no flip, where without them some are made") {
    REQUIRE(free_flips.total() > 0);
    o.min_scaled_jacobian = 0.999;
    CHECK(improve_by_flips(m, o).total() == 0);
    o.min_scaled_jacobian = 0;
    o.min_dihedral_deg = 70.6;  // the regular tet's 70.53 degrees is the most any tet has
    CHECK(improve_by_flips(m, o).total() == 0);
  }
}
