// Sharp features of T (core/mesh/surface_features.h): which edges are creases, which vertices corners,
// and the nearest crease point.
#include <catch2/catch.hpp>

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
