// The split of interior edges of tets the relaxation cannot lift (core/advance/worst_tet_splits.h).
#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>
#include <utility>

#include "core/advance/move_guard.h"
#include "core/advance/worst_tet_relaxation.h"
#include "core/advance/worst_tet_splits.h"
#include "core/geometry/aabb_tree.h"
#include "core/quality/mesh_quality.h"
#include "mesh_builders.h"
#include "mesh_checks.h"
#include "strategies/start/icosphere_start.h"

using namespace advol;

namespace {

// T as a set of points: every closest point is one of them, so a boundary vertex standing on one
// cannot slide along T at all (the relaxation puts its candidates back onto T).
struct PointSetTarget : ClosestPointQuery {
  std::vector<Vec3> points;
  ClosestPoint closest(const Vec3& p) const override {
    ClosestPoint c;
    c.distance = std::numeric_limits<double>::infinity();
    for (const Vec3& q : points)
      if ((q - p).norm() < c.distance) {
        c.distance = (q - p).norm();
        c.point = q;
      }
    c.face = 0;
    return c;
  }
  ClosestPoint closest_within(const Vec3& p, double) const override { return closest(p); }
};

// Four tets around the axis 0-1 (the only edge off the boundary). Ring vertex 5 sits almost on the
// plane of the axis and ring vertices 2 and 4, so its two tets are flat: scaled Jacobian 0.1.
TetMesh octahedron_with_flat_side() {
  TetMesh m;
  for (const Vec3& p : {Vec3(0, 0, -1), Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(0, -0.1, 0)})
    m.add_vertex(p);
  for (int k = 0; k < 4; ++k) test::add_positive_tet(m, {0, 1, 2 + k, 2 + (k + 1) % 4});
  m.rebuild_adjacency();
  return m;
}

// A mesh whose own boundary is T for the guard, with every boundary vertex pinned (PointSetTarget).
struct PinnedMesh {
  TetMesh mesh;
  TriMesh target;
  AabbTree tree;
  MoveGuard guard;
  PointSetTarget pinned;
  explicit PinnedMesh(TetMesh m)
      : mesh(std::move(m)), target(mesh.boundary_surface()), tree(face_boxes(target)),
        guard(mesh, target, tree, 1.0, GuardOptions{8}) {
    for (int v = 0; v < mesh.num_vertices(); ++v)
      if (guard.boundary().is_boundary_vertex(v)) pinned.points.push_back(mesh.positions[v]);
  }
};

WorstTetRelaxation floors(double min_sj, double min_dihedral) {
  WorstTetRelaxation r;
  r.floors.min_scaled_jacobian = min_sj;
  r.floors.min_dihedral_deg = min_dihedral;
  r.max_face_distance = 10;  // the point set is not a surface: face middles are far from it
  return r;
}

}  // namespace

TEST_CASE("a flat tet whose vertices are all pinned to T is lifted by splitting its interior edge", "[advance]") {
  PinnedMesh octahedron(octahedron_with_flat_side());
  TetMesh& m = octahedron.mesh;
  MoveGuard& guard = octahedron.guard;
  const PointSetTarget& pinned = octahedron.pinned;
  const WorstTetRelaxation relaxation = floors(0.2, 15);
  const double before = mesh_quality(m).scaled_jacobian.min;
  REQUIRE(before < 0.2);
  // Moving vertices cannot help: every one is on the boundary and pinned.
  REQUIRE(relax_worst_tets(m, guard, pinned, relaxation).moves == 0);

  const TriMesh boundary_before = m.boundary_surface();
  const double volume = m.total_volume();
  const WorstTetSplitStats s = split_worst_tets(m, guard, pinned, relaxation);
  CHECK(s.tets_under_floors_before == 2);
  CHECK(s.splits == 1);
  CHECK(s.tets_under_floors_after < s.tets_under_floors_before);
  CHECK(m.num_vertices() == 7);
  CHECK(mesh_quality(m).scaled_jacobian.min > before + 0.1);
  test::require_valid(m, volume);
  // M's boundary is the same: the same faces on the same six vertices, which did not move.
  const TriMesh boundary_after = m.boundary_surface();
  CHECK(std::equal(boundary_before.vertices.begin(), boundary_before.vertices.end(), boundary_after.vertices.begin()));
  auto sorted_faces = [](TriMesh s) {
    for (auto& f : s.faces) std::sort(f.begin(), f.end());
    std::sort(s.faces.begin(), s.faces.end());
    return s.faces;
  };
  CHECK(sorted_faces(boundary_before) == sorted_faces(boundary_after));
}

TEST_CASE("the splits leave the mesh valid and its worst tet no worse, and without a tet under the floors nothing happens", "[advance]") {
  SECTION("no tet under the floors: nothing is tried") {
    PinnedMesh octahedron(octahedron_with_flat_side());
    const std::vector<Vec3> positions = octahedron.mesh.positions;
    const WorstTetSplitStats s = split_worst_tets(octahedron.mesh, octahedron.guard, octahedron.pinned, floors(0.05, 1));
    CHECK(s.tets_under_floors_before == 0);
    CHECK(s.splits + s.put_back == 0);
    CHECK(octahedron.mesh.positions == positions);
  }
  SECTION("an icosphere ball under floors no tet reaches: splits tried, kept or put back") {
    PinnedMesh ball(IcosphereStart(IcosphereOptions{}).build(Vec3::Zero(), 1.0));
    const double worst = mesh_quality(ball.mesh).scaled_jacobian.min, volume = ball.mesh.total_volume();
    const WorstTetSplitStats s = split_worst_tets(ball.mesh, ball.guard, ball.pinned, floors(0.99, 0), 1000);
    CHECK(s.tets_under_floors_before > 32);
    CHECK_FALSE(s.skipped);
    CHECK(s.splits + s.put_back > 0);
    // Kept splits only ever raise a neighbourhood's worst tet, so the mesh's cannot fall.
    CHECK(mesh_quality(ball.mesh).scaled_jacobian.min >= worst);
    test::require_valid(ball.mesh, volume);
  }
  SECTION("more tets under the floors than max_tets: none is tried") {
    PinnedMesh ball(IcosphereStart(IcosphereOptions{}).build(Vec3::Zero(), 1.0));
    const std::vector<Vec3> positions = ball.mesh.positions;
    const WorstTetSplitStats s = split_worst_tets(ball.mesh, ball.guard, ball.pinned, floors(0.99, 0), 32);
    CHECK(s.skipped);
    CHECK(s.splits + s.put_back == 0);
    CHECK(s.tets_under_floors_after == s.tets_under_floors_before);
    CHECK(ball.mesh.positions == positions);
  }
}
