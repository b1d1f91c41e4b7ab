// Peeling flat tets off the boundary (core/ops/boundary_peel.h).
#include <catch2/catch.hpp>

#include "core/mesh/tet_mesh.h"
#include "core/ops/boundary_peel.h"
#include "tests/mesh_builders.h"
#include "tests/mesh_checks.h"

using namespace advol;
using namespace advol::test;


TEST_CASE("a tet with three boundary faces is peeled and its apex goes", "[peel]") {
  TetMesh m = two_tets_sharing_face();  // apexes 3 and 4 each belong to one tet only
  const int upper = m.local_index(0, 4) >= 0 ? 0 : 1;
  const double below = m.signed_volume(1 - upper);
  REQUIRE(peel_boundary_tet(m, upper));
  REQUIRE(m.vertex_tet[4] == kNoTet);
  m.compact();
  require_valid(m, below);
  REQUIRE(m.num_live_tets() == 1);
}

TEST_CASE("a tet with two boundary faces is peeled when its inner edge is interior", "[peel]") {
  TetMesh m = cube_six_tets();  // every tet: two faces on the cube's sides, two on the diagonal 0-6
  REQUIRE(peel_boundary_tet(m, 0));
  m.compact();
  require_valid(m, 5.0 / 6.0);
}

TEST_CASE("peeling refuses tets it would break the mesh for", "[peel]") {
  SECTION("a lone tet (four boundary faces)") {
    TetMesh m = single_tet();
    REQUIRE(!peel_boundary_tet(m, 0));
  }
  SECTION("a tet with one boundary face") {
    TetMesh m = octahedron_ball();
    for (int t = 0; t < m.tet_slots(); ++t) REQUIRE(!peel_boundary_tet(m, t));
    require_valid(m, 4.0 / 3.0);
  }
  SECTION("two boundary faces whose inner edge is already on the boundary") {
    // After peeling one Kuhn tet of the cube, its neighbours' inner edge 0-6 lies on the boundary.
    TetMesh m = cube_six_tets();
    REQUIRE(peel_boundary_tet(m, 0));
    int refused = 0;
    for (int t = 1; t < m.tet_slots(); ++t) {
      int faces = 0;
      for (int i = 0; i < 4; ++i) faces += m.is_boundary_face(t, i);
      if (faces == 2 && !peel_boundary_tet(m, t)) ++refused;
    }
    REQUIRE(refused > 0);
    REQUIRE(m.check_invariants().ok);
  }
}

TEST_CASE("peel_flat_boundary_tets removes only flat tets", "[peel]") {
  TetMesh m = two_tets_sharing_face(Vec3(0.3, 0.3, -1), Vec3(0.3, 0.3, 1e-4));
  const BoundaryPeelStats s = peel_flat_boundary_tets(m, 0.1);
  REQUIRE(s.peeled == 1);
  m.compact();
  REQUIRE(m.num_live_tets() == 1);
  require_valid(m, 1.0 / 6.0);  // the tet on z = -1 below the unit right triangle
  REQUIRE(peel_flat_boundary_tets(m, 0.1).peeled == 0);  // the lone tet stays
}
