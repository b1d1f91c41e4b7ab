// TetMesh core: adjacency, stars, replace_tets, compaction and invariants on meshes built here.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/geometry/predicates.h"
#include "core/mesh/tet_mesh.h"

using namespace advol;

namespace {

// A unit cube split into 6 positively oriented tets around the diagonal 0-6.
TetMesh cube_six_tets() {
  TetMesh m;
  const double c[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (auto& p : c) m.add_vertex(Vec3(p[0], p[1], p[2]));
  const int ring[6] = {1, 2, 3, 7, 4, 5};
  for (int k = 0; k < 6; ++k) {
    Tet t{0, ring[k], ring[(k + 1) % 6], 6};
    if (orient3d(m.positions[t[0]], m.positions[t[1]], m.positions[t[2]], m.positions[t[3]]) < 0) std::swap(t[1], t[2]);
    m.add_tet(t);
  }
  m.rebuild_adjacency();
  return m;
}

}  // namespace

TEST_CASE("orient3d sign convention: positive for a right-handed tet, exact on coplanar points") {
  CHECK(orient3d(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)) == 1);
  CHECK(orient3d(Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(1, 0, 0), Vec3(0, 0, 1)) == -1);
  // Exactly coplanar points (plane z = x) far from the origin, and a point 2^-50 off that plane.
  const Vec3 shift = Vec3::Constant(1099511627776.0);  // 2^40: every sum below is exact
  const Vec3 a(0, 0, 0), b(1, 0, 1), c(0, 1, 0), d(0.375, 0.75, 0.375);
  CHECK(orient3d(a + shift, b + shift, c + shift, d + shift) == 0);
  CHECK(orient3d(a, b, c, d + Vec3(0, 0, std::ldexp(1.0, -50))) != 0);
  CHECK(orient3d(a, b, c, d + Vec3(0, 0, std::ldexp(1.0, -50))) == -orient3d(a, b, c, d - Vec3(0, 0, std::ldexp(1.0, -50))));
}

TEST_CASE("cube of six tets: adjacency, boundary, stars and invariants") {
  TetMesh m = cube_six_tets();
  auto r = m.check_invariants();
  INFO((r.problems.empty() ? std::string() : r.problems.front()));
  CHECK(r.ok);
  CHECK(m.boundary_faces().size() == 12);
  CHECK(r.euler_boundary == 2);
  CHECK(r.euler_volume == 1);
  CHECK(m.vertex_star(0).size() == 6);
  CHECK(m.vertex_star(1).size() == 2);
  CHECK(m.edge_shell(0, 6).size() == 6);
  CHECK(m.edge_shell(1, 7).empty());
  CHECK(m.total_volume() == Approx(1.0));
  for (int v = 0; v < 8; ++v) CHECK(m.is_boundary_vertex(v));
}

TEST_CASE("replace_tets keeps adjacency consistent and compact drops tombstones") {
  TetMesh m = cube_six_tets();
  // Split the diagonal 0-6 at its midpoint: each of the 6 tets becomes 2.
  const int mid = m.add_vertex(0.5 * (m.positions[0] + m.positions[6]));
  std::vector<int> shell = m.edge_shell(0, 6);
  std::vector<Tet> fresh;
  for (int t : shell) {
    Tet a = m.tets[t], b = m.tets[t];
    for (int i = 0; i < 4; ++i) { if (a[i] == 6) a[i] = mid; if (b[i] == 0) b[i] = mid; }
    fresh.push_back(a);
    fresh.push_back(b);
  }
  m.replace_tets(shell, fresh);
  auto r = m.check_invariants();
  INFO((r.problems.empty() ? std::string() : r.problems.front()));
  CHECK(r.ok);
  CHECK(m.num_live_tets() == 12);
  CHECK(m.vertex_star(mid).size() == 12);
  CHECK(!m.is_boundary_vertex(mid));

  // A broken replacement (a cavity face left uncovered) is refused.
  TetMesh broken = cube_six_tets();
  std::vector<int> one{0};
  CHECK_THROWS(broken.replace_tets(one, {}));

  // Kill a tet by hand, then compact: slots shrink, invariants still hold (boundary now open).
  m.vertex_attributes.get_or_add("id");
  for (int v = 0; v < m.num_vertices(); ++v) m.vertex_attributes.get_or_add("id")[v] = v;
  m.compact();
  CHECK(m.tet_slots() == 12);
  CHECK(m.vertex_attributes.find("id")->at(mid) == mid);
}

TEST_CASE("check_invariants catches an inverted tet and a broken neighbour table") {
  TetMesh m = cube_six_tets();
  std::swap(m.tets[0][1], m.tets[0][2]);
  CHECK_FALSE(m.check_invariants().ok);
  TetMesh n = cube_six_tets();
  n.neighbours[0] = {kNoTet, kNoTet, kNoTet, kNoTet};
  CHECK_FALSE(n.check_invariants().ok);
}

TEST_CASE("an attribute array keeps its place when its store is assigned from a snapshot", "[mesh]") {
  AttributeStore store;
  store.resize(3);
  for (const char* name : {"active", "front", "size_scale"}) store.get_or_add(name, 0.5);
  const AttributeStore snapshot = store;
  const std::vector<double>* scale = store.find("size_scale");
  store.get_or_add("size_scale")[1] = 0.25;
  store.get_or_add("extra");
  store = snapshot;
  CHECK(store.find("size_scale") == scale);
  CHECK(scale->at(1) == 0.5);
  CHECK(store.find("extra") == nullptr);
  CHECK(store.all().size() == 3);
}
