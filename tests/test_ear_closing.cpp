// Ear closing (core/advance/ear_closing.h): a concave crease of M's boundary is zipped shut by tets
// on its bottom edge, unless the new faces would cut T or another part of M.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/advance/ear_closing.h"
#include "core/advance/move_guard.h"
#include "core/geometry/aabb_tree.h"
#include "core/quality/tet_quality.h"
#include "mesh_builders.h"
#include "mesh_checks.h"
#include "strategies/start/icosphere_start.h"

using namespace advol;

namespace {

// Three tets around the axis x = (0,0,-1), y = (0,0,1), their outer vertices at 0, 100, 200 and 300
// degrees on the unit circle (step 100): a book whose boundary has the 60-degree crease
// (x, y, a300), (y, x, a0). With a step of 119 degrees the crease is folded to 3 degrees.
TetMesh book_with_gap(double step_deg = 100) {
  TetMesh m;
  m.add_vertex(Vec3(0, 0, -1));
  m.add_vertex(Vec3(0, 0, 1));
  for (int k = 0; k < 4; ++k) {
    const double a = k * step_deg * M_PI / 180.0;
    m.add_vertex(Vec3(std::cos(a), std::sin(a), 0));
  }
  for (int k = 0; k < 3; ++k) test::add_positive_tet(m, {0, 1, 2 + k, 3 + k});
  m.rebuild_adjacency();
  return m;
}

Vec3 on_gap_bisector(double radius, double z) {
  const double a = 330.0 * M_PI / 180.0;
  return Vec3(radius * std::cos(a), radius * std::sin(a), z);
}

TriMesh far_sphere() {
  TriMesh s = unit_icosphere(2);
  for (auto& v : s.vertices) v *= 100;
  return s;
}

}  // namespace

TEST_CASE("ear closing zips a crease of M's boundary under its angle and leaves wider ones", "[ear_closing]") {
  const TriMesh target = far_sphere();
  const AabbTree tree{face_boxes(target)};
  TetMesh m = book_with_gap();
  MoveGuard guard{m, target, tree, 0.5, GuardOptions{}};
  REQUIRE(m.boundary_faces().size() == 8);  // 6 outer faces and the crease's two
  EarClosing o;
  o.max_angle_deg = 50;  // the crease is 60 degrees
  CHECK(close_boundary_ears(m, guard, o).closed == 0);
  CHECK(m.num_live_tets() == 3);

  o.max_angle_deg = 90;
  const EarClosingStats s = close_boundary_ears(m, guard, o);
  CHECK(s.closed == 1);
  CHECK(m.num_live_tets() == 4);
  CHECK(m.edge_shell(0, 1).size() == 4);  // the crease's edge is now inside M
  CHECK(m.boundary_faces().size() == 8);   // two pyramids over the four outer vertices
  REQUIRE(m.check_invariants().ok);  // exact positive orientation, closed manifold boundary
  CHECK(guard.boundary().num_faces() == 8);  // re-indexed
}

TEST_CASE("ear closing leaves a crease whose new faces would cut T or another part of M", "[ear_closing]") {
  EarClosing o;
  o.max_angle_deg = 90;
  SECTION("T runs through the crease") {
    TriMesh target = far_sphere();
    const int base = static_cast<int>(target.vertices.size());
    target.vertices.push_back(on_gap_bisector(0.2, -0.5));
    target.vertices.push_back(on_gap_bisector(0.2, 0.5));
    target.vertices.push_back(on_gap_bisector(2.0, 0.0));
    target.faces.push_back({base, base + 1, base + 2});
    const AabbTree tree{face_boxes(target)};
    TetMesh m = book_with_gap();
    MoveGuard guard{m, target, tree, 0.5, GuardOptions{}};
    CHECK(close_boundary_ears(m, guard, o).closed == 0);
    CHECK(guard.refusals().target_crossing > 0);
    CHECK(m.num_live_tets() == 3);
  }
  SECTION("another part of M sits across the crease's mouth") {
    const TriMesh target = far_sphere();
    const AabbTree tree{face_boxes(target)};
    TetMesh m = book_with_gap();
    const Vec3 c = on_gap_bisector(0.87, 0.0);  // on the chord between the crease's outer vertices
    const int first = m.num_vertices();
    for (const Vec3& d : {Vec3(0.05, 0, 0), Vec3(-0.05, 0.05, 0), Vec3(-0.05, -0.05, 0), Vec3(0, 0, 0.05)})
      m.add_vertex(c + d);
    test::add_positive_tet(m, {first, first + 1, first + 2, first + 3});
    m.rebuild_adjacency();
    MoveGuard guard{m, target, tree, 0.5, GuardOptions{}};
    CHECK(close_boundary_ears(m, guard, o).closed == 0);
    CHECK(guard.refusals().self_intersection > 0);
    CHECK(m.num_live_tets() == 4);
  }
}

TEST_CASE("a crease folded nearly shut is merged instead of getting a flat ear tet", "[ear_closing]") {
  const TriMesh target = far_sphere();
  const AabbTree tree{face_boxes(target)};
  TetMesh m = book_with_gap(119);  // the ear tet over the 3-degree crease would be a sliver
  MoveGuard guard{m, target, tree, 0.5, GuardOptions{}};
  EarClosing o;
  o.max_angle_deg = 90;
  SECTION("merges off: the ear is refused for its shape") {
    const EarClosingStats s = close_boundary_ears(m, guard, o);
    CHECK(s.closed + s.merged == 0);
    CHECK(s.refused_shape == 1);
    CHECK(m.num_live_tets() == 3);
  }
  SECTION("new tets under the merge's bound: refused, and the trial ear tet is gone again") {
    o.merge_min_scaled_jacobian = 0.99;
    const EarClosingStats s = close_boundary_ears(m, guard, o);
    CHECK(s.merged == 0);
    CHECK(s.refused_shape == 1);
    CHECK(m.num_live_tets() == 3);
    CHECK(m.boundary_faces().size() == 8);
    CHECK(m.check_invariants().ok);
  }
  SECTION("merged: the crease's two outer vertices become one, a closed wheel of three tets") {
    o.merge_min_scaled_jacobian = 0.2;
    const EarClosingStats s = close_boundary_ears(m, guard, o);
    CHECK(s.merged == 1);
    CHECK(s.closed == 0);
    m.compact();
    CHECK(m.num_live_tets() == 3);
    CHECK(m.num_vertices() == 5);
    CHECK(m.edge_shell(0, 1).size() == 3);  // the crease's edge is now inside M
    CHECK(m.boundary_faces().size() == 6);
    REQUIRE(m.check_invariants().ok);  // exact positive orientation, closed manifold boundary
    for (int t = 0; t < m.tet_slots(); ++t) {
      const Tet& q = m.tets[t];
      CHECK(tet_scaled_jacobian(m.positions[q[0]], m.positions[q[1]], m.positions[q[2]], m.positions[q[3]]) >= 0.2);
    }
  }
}

namespace {

// A regular tet (y, p, q, z) cut into the four tets around an inner point x, less the one on face
// ypq: x sits at the bottom of a three-sided dent, a pit whose umbrella is its three faces. With x
// half way from the centroid to z, the dent's faces meet at 82 degrees at each of x's edges.
const Vec3 kPitY(1, 1, 1), kPitP(1, -1, -1), kPitQ(-1, 1, -1), kPitZ(-1, -1, 1);

TetMesh tet_with_pit() {
  TetMesh m;
  for (const Vec3& v : {kPitY, kPitP, kPitQ, kPitZ, Vec3(0.5 * kPitZ)}) m.add_vertex(v);
  const int x = 4;
  test::add_positive_tet(m, {x, 1, 2, 3});
  test::add_positive_tet(m, {0, x, 2, 3});
  test::add_positive_tet(m, {0, 1, x, 3});
  m.rebuild_adjacency();
  return m;
}

}  // namespace

TEST_CASE("a pit of M's boundary is filled by the ear tet over its three faces, only where asked", "[ear_closing]") {
  const TriMesh target = far_sphere();
  const AabbTree tree{face_boxes(target)};
  TetMesh m = tet_with_pit();
  MoveGuard guard{m, target, tree, 0.5, GuardOptions{}};
  REQUIRE(m.boundary_faces().size() == 6);  // three faces of the big tet and the pit's three
  REQUIRE(m.is_boundary_vertex(4));
  EarClosing o;
  o.max_angle_deg = 120;
  SECTION("off: pq is an edge of M, so every edge of the pit is refused") {
    const EarClosingStats s = close_boundary_ears(m, guard, o);
    CHECK(s.closed == 0);
    CHECK(s.refused_topology == 3);
    CHECK(m.num_live_tets() == 3);
  }
  SECTION("on: one tet covers the three faces, the pit's bottom goes inside M") {
    o.fill_pits = true;
    const EarClosingStats s = close_boundary_ears(m, guard, o);
    CHECK(s.closed == 1);
    CHECK(s.pits == 1);
    CHECK(m.num_live_tets() == 4);
    CHECK(m.boundary_faces().size() == 4);  // the big tet's
    CHECK_FALSE(m.is_boundary_vertex(4));
    REQUIRE(m.check_invariants().ok);  // exact positive orientation, closed manifold boundary
    CHECK(guard.boundary().num_faces() == 4);
  }
  SECTION("on, but T runs through the face the tet would expose: refused") {
    TriMesh crossing = far_sphere();
    const int base = static_cast<int>(crossing.vertices.size());
    // a small triangle standing across the big tet's face ypq at its middle
    const Vec3 mid = (kPitY + kPitP + kPitQ) / 3;
    const Vec3 n = (kPitP - kPitY).cross(kPitQ - kPitY).normalized();
    const Vec3 u = (kPitP - kPitY).normalized();
    crossing.vertices.push_back(mid + 0.2 * n);
    crossing.vertices.push_back(mid - 0.2 * n + 0.2 * u);
    crossing.vertices.push_back(mid - 0.2 * n - 0.2 * u);
    crossing.faces.push_back({base, base + 1, base + 2});
    const AabbTree crossing_tree{face_boxes(crossing)};
    MoveGuard crossing_guard{m, crossing, crossing_tree, 0.5, GuardOptions{}};
    o.fill_pits = true;
    const EarClosingStats s = close_boundary_ears(m, crossing_guard, o);
    CHECK(s.closed == 0);
    CHECK(s.refused_target == 3);
    CHECK(m.num_live_tets() == 3);
  }
}
