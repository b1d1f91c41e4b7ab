// Uniform red subdivision (core/ops/red_subdivision.h): every tet into 8 in one sweep.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <set>
#include <vector>

#include "core/ops/red_refinement.h"
#include "core/ops/red_subdivision.h"
#include "core/quality/mesh_quality.h"
#include "tests/mesh_builders.h"
#include "tests/mesh_checks.h"

using namespace advol;
using namespace advol::test;

namespace {

// Live tets as sets of corner positions: comparable across meshes that number vertices differently.
std::set<std::array<std::array<double, 3>, 4>> tets_by_position(const TetMesh& m) {
  std::set<std::array<std::array<double, 3>, 4>> out;
  for (int t = 0; t < m.tet_slots(); ++t) {
    if (!m.alive(t)) continue;
    std::array<std::array<double, 3>, 4> corners;
    for (int i = 0; i < 4; ++i) {
      const Vec3& p = m.positions[m.tets[t][i]];
      corners[i] = {p.x(), p.y(), p.z()};
    }
    std::sort(corners.begin(), corners.end());
    out.insert(corners);
  }
  return out;
}

}  // namespace

TEST_CASE("red subdivision of one tet: 8 positive tets, 6 midpoints, the boundary cut into 16", "[ops]") {
  TetMesh m = single_tet();
  const double volume = m.total_volume();
  const RedSubdivisionStats s = red_subdivide_all(m);
  REQUIRE(s.applied);
  CHECK(s.new_vertices == 6);
  CHECK(s.new_tets == 8);
  CHECK(m.num_vertices() == 10);
  require_valid(m, volume);
  CHECK(m.boundary_faces().size() == 16);
  // The corner tets are the parent at half size: each old vertex keeps exactly one tet.
  for (int v = 0; v < 4; ++v) CHECK(m.vertex_star(v).size() == 1);
}

TEST_CASE("red subdivision of the Kuhn cube gives the same tets as red refinement of every edge", "[ops]") {
  TetMesh subdivided = cube_six_tets();
  TetMesh refined = cube_six_tets();
  const double worst_before = mesh_quality_brief(subdivided).min_sj;
  REQUIRE(red_subdivide_all(subdivided).applied);
  red_refine_long_edges(refined, 0.9);  // every edge (1, sqrt2, sqrt3) is long
  require_valid(subdivided, 1.0);
  CHECK(subdivided.num_live_tets() == 48);
  CHECK(tets_by_position(subdivided) == tets_by_position(refined));
  // Every octahedron took the Freudenthal diagonal: the children are Kuhn tets again.
  CHECK(mesh_quality_brief(subdivided).min_sj == Approx(worst_before).epsilon(1e-12));
  // Twice more: the shape never degrades.
  for (int k = 0; k < 2; ++k) REQUIRE(red_subdivide_all(subdivided).applied);
  CHECK(subdivided.num_live_tets() == 48 * 64);
  CHECK(mesh_quality_brief(subdivided).min_sj == Approx(worst_before).epsilon(1e-9));
  require_valid(subdivided, 1.0);
}

TEST_CASE("red subdivision: midpoints get the mean of their ends' attributes, children their parent's", "[ops]") {
  TetMesh m = cube_six_tets();
  std::vector<double>& height = m.vertex_attributes.get_or_add("height");
  for (int v = 0; v < m.num_vertices(); ++v) height[v] = m.positions[v].z();
  std::vector<double>& label = m.tet_attributes.get_or_add("label");
  for (int t = 0; t < m.tet_slots(); ++t) label[t] = t;
  const TetMesh before = m;
  REQUIRE(red_subdivide_all(m).applied);
  const std::vector<double>& h = *m.vertex_attributes.find("height");
  for (int v = 0; v < m.num_vertices(); ++v) CHECK(h[v] == Approx(m.positions[v].z()));
  // Each child lies inside its parent: its centroid is strictly inside the parent tet it names.
  const std::vector<double>& l = *m.tet_attributes.find("label");
  for (int t = 0; t < m.tet_slots(); ++t) {
    const Tet& c = m.tets[t];
    const Vec3 centroid = 0.25 * (m.positions[c[0]] + m.positions[c[1]] + m.positions[c[2]] + m.positions[c[3]]);
    const Tet& p = before.tets[static_cast<int>(l[t])];
    for (int f = 0; f < 4; ++f) {
      const Vec3& a = before.positions[p[kTetFace[f][0]]];
      const Vec3& b = before.positions[p[kTetFace[f][1]]];
      const Vec3& d = before.positions[p[kTetFace[f][2]]];
      // Inside = on the same side of every face as the parent's opposite vertex.
      CHECK(orient3d(a, b, d, centroid) == orient3d(a, b, d, before.positions[p[f]]));
    }
  }
}

TEST_CASE("red subdivision drops dead slots and leaves a flat mesh unchanged", "[ops]") {
  TetMesh m = two_tets_sharing_face();
  m.tet_alive[1] = 0;  // one tet left; its neighbour across the shared face is gone
  m.rebuild_adjacency();
  REQUIRE(red_subdivide_all(m).applied);
  CHECK(m.tet_slots() == 8);
  CHECK(m.num_live_tets() == 8);
  CHECK(m.check_invariants().ok);

  // A flat tet has flat children: refused, nothing written.
  TetMesh flat;
  for (const Vec3& p : {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)}) flat.add_vertex(p);
  flat.add_tet({0, 1, 2, 3});
  flat.rebuild_adjacency();
  const TetMesh copy = flat;
  CHECK_FALSE(red_subdivide_all(flat).applied);
  CHECK(flat.positions == copy.positions);
  CHECK(flat.tets == copy.tets);
}
