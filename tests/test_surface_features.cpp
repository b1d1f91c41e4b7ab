// Sharp features of T (core/mesh/surface_features.h): which edges are creases, which vertices corners,
// and the nearest crease point.
#include <algorithm>

#include <catch2/catch.hpp>

#include "core/advance/fronts.h"
#include "core/io/surface_reader.h"
#include "core/mesh/surface_features.h"
#include "test_support.h"

using namespace advol;

namespace {

// The unit cube, two outward triangles per side.
TriMesh unit_cube() {
  TriMesh t;
  for (int i = 0; i < 8; ++i) t.vertices.push_back(Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    t.faces.push_back({q[0], q[1], q[2]});
    t.faces.push_back({q[0], q[2], q[3]});
  }
  return t;
}

// The prism of unit height over a counter-clockwise outline in z = 0, its caps triangulated by
// `cap` (counter-clockwise triangles of outline indices), outward.
TriMesh prism(const std::vector<std::array<double, 2>>& outline, const std::vector<Tri>& cap) {
  const int n = static_cast<int>(outline.size());
  TriMesh t;
  for (int z = 0; z < 2; ++z)
    for (const auto& q : outline) t.vertices.push_back(Vec3(q[0], q[1], z));
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    t.faces.push_back({i, j, j + n});
    t.faces.push_back({i, j + n, i + n});
  }
  for (const Tri& c : cap) {
    t.faces.push_back({c[0], c[2], c[1]});              // bottom, facing -z
    t.faces.push_back({c[0] + n, c[1] + n, c[2] + n});  // top, facing +z
  }
  return t;
}

// The L-shaped prism [0,1]x[0,0.5]x[0,1] + [0,0.5]x[0,1]x[0,1]: one reflex crease, the vertical
// edge at (0.5, 0.5) (vertices 3 and 9), where T folds into its inside.
TriMesh l_prism() {
  return prism({{0, 0}, {1, 0}, {1, 0.5}, {0.5, 0.5}, {0.5, 1}, {0, 1}}, {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}});
}

// The unit square prism with a V-shaped notch cut from its top side down to (0.5, 0.3), 0.1 wide at
// the top: the notch's bottom (vertices 4 and 11) is a reflex crease whose empty wedge is 8 degrees.
TriMesh notched_prism() {
  return prism({{0, 0}, {1, 0}, {1, 1}, {0.55, 1}, {0.5, 0.3}, {0.45, 1}, {0, 1}},
               {{0, 1, 4}, {1, 2, 3}, {1, 3, 4}, {0, 4, 5}, {0, 5, 6}});
}

}  // namespace

TEST_CASE("the cube's twelve edges are creases and its eight vertices corners, its face diagonals are not", "[features]") {
  const TriMesh cube = unit_cube();
  REQUIRE(cube.signed_volume() == Approx(1.0));  // outward
  const SurfaceFeatures sharp = find_surface_features(cube, 60);
  CHECK(sharp.creases.size() == 12);
  CHECK(sharp.corners == std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7});
  for (const auto& e : sharp.creases) {  // a cube edge changes one coordinate
    const Vec3 d = cube.vertices[e[1]] - cube.vertices[e[0]];
    CHECK(d.cwiseAbs().sum() == 1.0);
  }
  // Its normals turn by 90 degrees at an edge: above that angle nothing is sharp.
  CHECK(find_surface_features(cube, 100).empty());
  CHECK(find_surface_features(cube, 100).corners.empty());
}

TEST_CASE("a finely triangulated sphere has no crease at 60 degrees", "[features]") {
  const TriMesh sphere = read_surface(test::mesh_path("sphere.obj"));
  const SurfaceFeatures sharp = find_surface_features(sphere, 60);
  CHECK(sharp.creases.empty());
  CHECK(sharp.corners.empty());
}

TEST_CASE("the crease query answers the nearest point of the nearest crease within a distance", "[features]") {
  const TriMesh cube = unit_cube();
  const SurfaceFeatures sharp = find_surface_features(cube, 60);
  const CreaseQuery creases(cube, sharp);
  Vec3 q;
  // 0.1 below and 0.1 in front of the edge y = z = 0: sqrt(0.02) = 0.141 from it.
  REQUIRE(creases.nearest(Vec3(0.3, -0.1, -0.1), 0.2, &q));
  CHECK((q - Vec3(0.3, 0, 0)).norm() < 1e-12);
  CHECK_FALSE(creases.nearest(Vec3(0.3, -0.1, -0.1), 0.1, &q));
  // Past the end of an edge, its end (a corner) is nearest.
  REQUIRE(creases.nearest(Vec3(-0.1, -0.1, -0.1), 1.0, &q));
  CHECK((q - Vec3(0, 0, 0)).norm() < 1e-12);
  // The middle of a face is half a side from its four edges.
  REQUIRE(creases.nearest(Vec3(0.5, 0.5, 0), 0.6, &q));
  CHECK((q - Vec3(0.5, 0.5, 0)).norm() == Approx(0.5));
  const CreaseQuery none(cube, find_surface_features(cube, 100));
  CHECK(none.empty());
  CHECK_FALSE(none.nearest(Vec3(0, 0, 0), 10, &q));
}

TEST_CASE("of an L-shaped prism's eighteen creases only the inner vertical edge is reflex, with its inward offset", "[features]") {
  const TriMesh l = l_prism();
  REQUIRE(l.signed_volume() == Approx(0.75));  // outward
  const SurfaceFeatures sharp = find_surface_features(l, 60);
  REQUIRE(sharp.creases.size() == 18);  // 6 vertical edges, 12 around the caps; the fan's diagonals are flat
  REQUIRE(sharp.reflex.size() == 18);
  REQUIRE(sharp.inward.size() == 18);
  int reflex = 0;
  for (size_t i = 0; i < sharp.creases.size(); ++i) {
    if (!sharp.reflex[i]) continue;
    ++reflex;
    CHECK(sharp.creases[i] == std::array<int, 2>{3, 9});
    // The faces' outward normals are +x and +y: depth h below both is h (-1, -1, 0).
    CHECK((sharp.inward[i] - Vec3(-1, -1, 0)).norm() < 1e-12);
  }
  CHECK(reflex == 1);
  // A cube has no reflex crease.
  const SurfaceFeatures cube = find_surface_features(unit_cube(), 60);
  CHECK(std::count(cube.reflex.begin(), cube.reflex.end(), 1) == 0);
}

TEST_CASE("a front vertex near a reflex crease goes to the crease's inward offset, near a convex one nowhere", "[features]") {
  const TriMesh l = l_prism();
  const SurfaceFeatures sharp = find_surface_features(l, 60);
  const std::vector<char> reflex_lines = long_reflex_lines(l, sharp, 1.0);  // the edge is 1 long
  CHECK(std::count(reflex_lines.begin(), reflex_lines.end(), 1) == 1);
  const std::vector<char> longer = long_reflex_lines(l, sharp, 1.01);
  CHECK(std::count(longer.begin(), longer.end(), 1) == 0);
  const CreaseQuery reflex(l, sharp, &reflex_lines);
  const CreaseQuery all(l, sharp);
  // 0.11 from the reflex edge: its nearest point (0.5, 0.5, 0.5), then 0.05 below both faces.
  const std::optional<Vec3> to = reflex_crease_destination(Vec3(0.45, 0.6, 0.5), sharp, reflex, 0.2, 0.05);
  REQUIRE(to);
  CHECK((*to - Vec3(0.45, 0.45, 0.5)).norm() < 1e-12);
  CHECK_FALSE(reflex_crease_destination(Vec3(0.45, 0.6, 0.5), sharp, reflex, 0.1, 0.05));  // out of reach
  // 0.07 from a convex edge (x = 1, y = 0) and 0.64 from the reflex one: no destination, though the
  // query over every crease finds the convex one.
  Vec3 q;
  CHECK(all.nearest(Vec3(0.95, 0.05, 0.5), 0.2, &q));
  CHECK_FALSE(reflex_crease_destination(Vec3(0.95, 0.05, 0.5), sharp, reflex, 0.2, 0.05));
}

TEST_CASE("no snap onto a reflex crease whose empty wedge is too narrow for M to turn at", "[features]") {
  const TriMesh notched = notched_prism();
  REQUIRE(notched.signed_volume() == Approx(1.0 - 0.5 * 0.1 * 0.7));  // outward
  const SurfaceFeatures sharp = find_surface_features(notched, 60);
  const std::vector<char> reflex_lines = long_reflex_lines(notched, sharp, 0.5);
  int narrow = -1;
  for (size_t i = 0; i < sharp.creases.size(); ++i)
    if (reflex_lines[i]) narrow = static_cast<int>(i);
  REQUIRE(narrow >= 0);
  CHECK(sharp.creases[narrow] == std::array<int, 2>{4, 11});
  CHECK(sharp.inward[narrow].norm() > 4);  // 1 / sin(4.1 degrees) = 14
  const CreaseQuery reflex(notched, sharp, &reflex_lines);
  Vec3 q;
  REQUIRE(reflex.nearest(Vec3(0.5, 0.25, 0.5), 0.1, &q));  // within reach...
  CHECK_FALSE(reflex_crease_destination(Vec3(0.5, 0.25, 0.5), sharp, reflex, 0.1, 0.05));  // ...but no snap
}
