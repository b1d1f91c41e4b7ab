// check_surface: verdicts on every model of the shared set (expected values from MANIFEST.md), on
// synthetic defects whose counts are derived by hand, and the `advol check` command.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>
#include <tbb/global_control.h>

#include "core/geometry/predicates.h"
#include "core/io/surface_reader.h"
#include "core/mesh/tet_mesh.h"
#include "core/validate/surface_check.h"
#include "test_support.h"

using advol::test::slurp;

using namespace advol;
using advol::test::mesh_path;

namespace {

struct ModelExpectation {
  const char* file;  // under meshes/
  int vertices;
  int faces;
  std::vector<std::string> reasons;  // empty = valid
};

// From MANIFEST.md (V, F, checker verdict). Two differences from the manifest's verdict column, both
// explained there: the CGAL helper splits non-manifold edges and vertices apart before testing, so it
// also calls the faces that touch at bad_nonmanifold_edge/_vertex "self-intersecting". The exact
// predicates here test the faces as they are: faces sharing the non-manifold vertex or edge meet only
// there, which is not a self-intersection.
const std::vector<ModelExpectation>& developer_set() {
  static const std::vector<ModelExpectation> set = {
      {"sphere.obj", 1442, 2880, {}},
      {"duck.obj", 901, 1798, {}},
      {"bone.obj", 1513, 3022, {}},
      {"femur.obj", 5591, 11178, {}},
      {"chamfer.obj", 1473, 2942, {}},
      {"fandisk.obj", 6750, 13496, {}},
      {"cubespikes.obj", 5698, 11392, {}},
      {"ant.obj", 7236, 14468, {}},
      {"spider.obj", 15201, 30398, {}},
      {"hand_olivier.obj", 14684, 29364, {}},
      {"camile_hand.obj", 16565, 33126, {}},
      {"foot.obj", 10342, 20680, {}},
      {"buste.obj", 17341, 34678, {}},
      {"armadillo_av2023-03.obj", 15508, 31012, {}},
      {"angel2.obj", 3444, 6884, {"9 misoriented edges", "self-intersecting (3 pairs)"}},
      {"bad_open_sphere.obj", 1441, 2874, {"open (6 boundary edges)"}},
      {"bad_nonmanifold_edge.obj", 14, 24, {"1 non-manifold edges"}},
      {"bad_nonmanifold_vertex.obj", 11, 16, {"1 non-manifold vertices", "2 components"}},
      {"bad_torus_genus1.obj", 1152, 2304, {"genus 1"}},
  };
  return set;
}

const std::vector<ModelExpectation>& thesis_extra_set() {
  static const std::vector<ModelExpectation> set = {
      {"thesis_extra/airplane.obj", 5400, 10796, {}},
      {"thesis_extra/angel1.obj", 3888, 7772, {}},
      {"thesis_extra/angel3.obj", 3096, 6188, {"17 misoriented edges"}},
      {"thesis_extra/bird.obj", 4331, 8658, {}},
      {"thesis_extra/blade.obj", 14106, 28208, {}},
      {"thesis_extra/bumpy_sphere.obj", 5724, 11444, {}},
      {"thesis_extra/devil.obj", 12887, 25770, {}},
      {"thesis_extra/dog.obj", 3588, 7172, {"7 misoriented edges"}},
      {"thesis_extra/frog.obj", 5697, 11390, {}},
      {"thesis_extra/gargoyle.obj", 13024, 26044, {}},
      {"thesis_extra/hand.obj", 3497, 6990, {}},
      {"thesis_extra/homer.obj", 13639, 27274, {}},
      {"thesis_extra/horse.obj", 9377, 18750, {}},
      {"thesis_extra/memento.obj", 11629, 23254, {}},
      {"thesis_extra/moai.obj", 10002, 20000, {}},
      {"thesis_extra/mouse.obj", 13961, 27918, {}},
      {"thesis_extra/octa_flower.obj", 7994, 15984, {}},
      {"thesis_extra/pig.obj", 15594, 31184, {}},
      {"thesis_extra/ramses.obj", 13505, 27006, {}},
      {"thesis_extra/sphinx.obj", 10608, 21212, {}},
      {"thesis_extra/table4.obj", 13714, 27424, {}},
      {"thesis_extra/table4_2.obj", 13929, 27854, {}},
      {"thesis_extra/table8.obj", 13375, 26746, {}},
  };
  return set;
}

void check_model(const ModelExpectation& m) {
  INFO("model " << m.file);
  const TriMesh mesh = read_surface(mesh_path(m.file));
  const SurfaceReport r = check_surface(mesh);
  CHECK(r.referenced_vertices == m.vertices);
  CHECK(r.faces == m.faces);
  CHECK(r.reasons == m.reasons);
  CHECK(r.valid == m.reasons.empty());
  CHECK(r.self_intersections_tested);
  // Every model of the set is closed and genus 0 except the deliberately bad ones.
  if (m.reasons.empty()) {
    CHECK(r.closed);
    CHECK(r.genus == 0.0);
    CHECK(r.euler_characteristic == 2);
    CHECK(r.outward == true);
    CHECK(r.warnings.empty());
  }
}

// Appends the closed surface of tet abcd, outward (kTetFace order for a positive tet).
void add_tet_surface(TriMesh& m, Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  if (orient3d(a, b, c, d) < 0) std::swap(b, c);
  const int base = static_cast<int>(m.vertices.size());
  for (const Vec3& p : {a, b, c, d}) m.vertices.push_back(p);
  for (const auto& f : kTetFace) m.faces.push_back({base + f[0], base + f[1], base + f[2]});
}

TriMesh sphere() { return read_surface(mesh_path("sphere.obj")); }

bool has_reason_starting(const SurfaceReport& r, const std::string& prefix) {
  return std::any_of(r.reasons.begin(), r.reasons.end(), [&](const std::string& s) { return s.rfind(prefix, 0) == 0; });
}


}  // namespace

TEST_CASE("Every model of the shared set is in the expectation tables", "[surface]") {
  std::set<std::string> listed;
  for (const auto* set : {&developer_set(), &thesis_extra_set()})
    for (const auto& m : *set) listed.insert(m.file);
  for (const char* folder : {"", "thesis_extra/"})
    for (const auto& entry : std::filesystem::directory_iterator(mesh_path(folder)))
      if (entry.path().extension() == ".obj") {
        const std::string name = std::string(folder) + entry.path().filename().string();
        INFO("model " << name);
        CHECK(listed.count(name) == 1);
      }
  CHECK(listed.size() == 14 + 5 + 23);
}

TEST_CASE("Verdicts on the developer set match MANIFEST.md", "[surface]") {
  for (const auto& m : developer_set()) check_model(m);
}

TEST_CASE("Verdicts on thesis_extra match MANIFEST.md", "[surface]") {
  for (const auto& m : thesis_extra_set()) check_model(m);
}

TEST_CASE("The largest developer model, buste (34678 faces), checks valid", "[surface]") {
  // Its time is measured in bench/ (BM_SurfaceCheckBuste), not bounded here: machines are shared.
  CHECK(check_surface(read_surface(mesh_path("buste.obj"))).valid);
}

TEST_CASE("Self-intersection result does not depend on the thread count", "[surface]") {
  const TriMesh mesh = read_surface(mesh_path("angel2.obj"));
  const SurfaceReport parallel = check_surface(mesh);
  SurfaceReport serial;
  {
    tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    serial = check_surface(mesh);
  }
  CHECK(parallel.self_intersecting_pairs == 3);
  CHECK(serial.self_intersecting_pairs == parallel.self_intersecting_pairs);
  CHECK(serial.intersecting_pairs_sample == parallel.intersecting_pairs_sample);
  REQUIRE(parallel.intersecting_pairs_sample.size() == 3);
  for (const auto& p : parallel.intersecting_pairs_sample) CHECK(p[0] < p[1]);
}

TEST_CASE("A sphere with one vertex pushed through the far side self-intersects", "[surface]") {
  TriMesh m = sphere();
  const Vec3 centre = m.bounding_box().centre();
  m.vertices[0] = centre - 1.3 * (m.vertices[0] - centre);
  const SurfaceReport r = check_surface(m);
  CHECK(r.closed);
  CHECK(r.oriented);
  CHECK(r.genus == 0.0);
  CHECK(r.self_intersecting_pairs > 0);
  CHECK_FALSE(r.valid);
  CHECK(std::find(r.reasons.begin(), r.reasons.end(),
                  "self-intersecting (" + std::to_string(r.self_intersecting_pairs) + " pairs)") != r.reasons.end());
  // Without the self-intersection test the same surface passes: nothing else is wrong with it.
  SurfaceCheckOptions no_si;
  no_si.self_intersections = false;
  const SurfaceReport quick = check_surface(m, no_si);
  CHECK(quick.valid);
  CHECK_FALSE(quick.self_intersections_tested);
}

TEST_CASE("Two overlapping closed tetra surfaces: 2 components, self-intersecting", "[surface]") {
  TriMesh m;
  add_tet_surface(m, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  // The second tet's corner (0.25,0.25,0.25) lies inside the first: their boundaries cross.
  add_tet_surface(m, {0.25, 0.25, 0.25}, {1.25, 0.25, 0.25}, {0.25, 1.25, 0.25}, {0.25, 0.25, 1.25});
  const SurfaceReport r = check_surface(m);
  CHECK(r.closed);
  CHECK(r.components == 2);
  CHECK(r.self_intersecting_pairs > 0);
  CHECK(has_reason_starting(r, "2 components"));
  CHECK(has_reason_starting(r, "self-intersecting ("));
  // Apart, the same two tets do not intersect.
  TriMesh apart;
  add_tet_surface(apart, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  add_tet_surface(apart, {5, 0, 0}, {6, 0, 0}, {5, 1, 0}, {5, 0, 1});
  CHECK(check_surface(apart).self_intersecting_pairs == 0);
  CHECK(check_surface(apart).reasons == std::vector<std::string>{"2 components"});
}

TEST_CASE("Two tets touching at one point: a shared vertex is non-manifold, a duplicated one touches", "[surface]") {
  // A lies in z <= 0 and B in z >= 0; they meet only at the origin, where each has 3 faces.
  const Vec3 p(0, 0, 0);
  TriMesh shared;
  add_tet_surface(shared, p, {-1, -1, -1}, {1, -1, -1}, {0, 1, -1});
  add_tet_surface(shared, p, {-1, -1, 1}, {1, -1, 1}, {0, 1, 1});
  TriMesh duplicated = shared;
  // Merge B's copy of the origin (vertex 4) into A's (vertex 0).
  for (Tri& f : shared.faces)
    for (int& v : f)
      if (v == 4) v = 0;
  const SurfaceReport s = check_surface(shared);
  CHECK(s.nonmanifold_vertices == 1);
  CHECK(s.unreferenced_vertices == 1);  // the merged-away copy
  CHECK(s.self_intersecting_pairs == 0);  // faces sharing the vertex meet only there
  CHECK(s.reasons == std::vector<std::string>{"1 non-manifold vertices", "2 components"});

  const SurfaceReport d = check_surface(duplicated);
  CHECK(d.nonmanifold_vertices == 0);
  CHECK(d.duplicate_vertices == 1);
  CHECK(d.self_intersecting_pairs == 9);  // each of A's 3 faces at the origin touches each of B's 3
  CHECK(d.reasons == std::vector<std::string>{"2 components", "self-intersecting (9 pairs)"});
  CHECK(d.warnings == std::vector<std::string>{"1 duplicate vertices (exactly equal coordinates)"});
}

TEST_CASE("Inside-out, misoriented and open versions of the sphere", "[surface]") {
  const TriMesh original = sphere();
  const SurfaceReport base = check_surface(original);
  REQUIRE(base.valid);

  TriMesh reversed = original;
  for (Tri& f : reversed.faces) std::swap(f[1], f[2]);
  const SurfaceReport inside_out = check_surface(reversed);
  CHECK(inside_out.outward == false);
  CHECK(inside_out.signed_volume == Approx(-base.signed_volume));
  CHECK(inside_out.reasons == std::vector<std::string>{"inside-out (negative volume)"});

  TriMesh one_flipped = original;
  std::swap(one_flipped.faces[10][1], one_flipped.faces[10][2]);
  const SurfaceReport misoriented = check_surface(one_flipped);
  CHECK(misoriented.misoriented_edges == 3);  // the three edges of the flipped face
  CHECK_FALSE(misoriented.outward.has_value());
  CHECK(misoriented.reasons == std::vector<std::string>{"3 misoriented edges"});

  TriMesh holed = original;
  holed.faces.erase(holed.faces.begin() + 10);
  const SurfaceReport open = check_surface(holed);
  CHECK(open.boundary_edges == 3);
  CHECK_FALSE(open.genus.has_value());
  CHECK(open.euler_characteristic == 1);  // a disc: 2 - 1 face
  CHECK(open.reasons == std::vector<std::string>{"open (3 boundary edges)"});
}

TEST_CASE("Degenerate faces: a zero-area sliver and a repeated index", "[surface]") {
  // A tet whose face 0-1-2 is split at the exact midpoint m of edge 1-2, with the flat sliver 1-2-m
  // closing the gap: closed, oriented, genus 0, but one face has collinear corners.
  TriMesh sliver;
  sliver.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.5, 0.5, 0}};
  sliver.faces = {{0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 4, 1}, {0, 2, 4}, {1, 4, 2}};
  const SurfaceReport s = check_surface(sliver);
  CHECK(s.closed);
  CHECK(s.oriented);
  CHECK(s.genus == 0.0);
  CHECK(s.degenerate_area == 1);
  CHECK(has_reason_starting(s, "1 degenerate faces"));
  CHECK_FALSE(s.valid);

  TriMesh repeated;
  add_tet_surface(repeated, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  repeated.faces.push_back({0, 0, 1});
  const SurfaceReport r = check_surface(repeated);
  CHECK(r.degenerate_index == 1);
  CHECK(has_reason_starting(r, "1 degenerate faces"));
}

TEST_CASE("check_surface survives broken meshes that no reader would produce", "[surface]") {
  const SurfaceReport empty = check_surface(TriMesh{});
  CHECK_FALSE(empty.valid);
  CHECK(empty.reasons == std::vector<std::string>{"0 components"});

  TriMesh bad;
  add_tet_surface(bad, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  bad.faces.push_back({0, 1, 99});
  bad.faces.push_back({-1, 1, 2});
  const SurfaceReport r = check_surface(bad);
  CHECK(r.invalid_faces == 2);
  CHECK(r.faces == 4);
  CHECK(r.reasons == std::vector<std::string>{"2 faces with out-of-range vertex indices"});
}

TEST_CASE("to_json carries the counts, the verdict and null for undefined values", "[surface]") {
  TriMesh holed = sphere();
  holed.faces.pop_back();
  const nlohmann::json j = to_json(check_surface(holed));
  CHECK(j.at("valid") == false);
  CHECK(j.at("boundary_edges") == 3);
  CHECK(j.at("genus").is_null());
  CHECK(j.at("outward").is_null());
  CHECK(j.at("reasons") == nlohmann::json::array({"open (3 boundary edges)"}));
  const nlohmann::json ok = check_surface(sphere());
  CHECK(ok.at("valid") == true);
  CHECK(ok.at("genus") == 0);
  CHECK(ok.at("genus").is_number_integer());
  CHECK(ok.at("faces") == 2880);
}

TEST_CASE("advol check: exit codes, text and JSON reports", "[surface]") {
  advol::test::TempDir dir;
  const std::string out = dir.file("out.txt");
  auto q = [](const std::string& s) { return "'" + s + "'"; };

  CHECK(advol::test::run_advol("check " + q(mesh_path("sphere.obj")), out) == 0);
  CHECK(slurp(out).find("verdict:          valid") != std::string::npos);

  CHECK(advol::test::run_advol("check " + q(mesh_path("bad_open_sphere.obj")), out) == 2);
  CHECK(slurp(out).find("invalid: open (6 boundary edges)") != std::string::npos);

  CHECK(advol::test::run_advol("check --json " + q(mesh_path("angel2.obj")), out) == 2);
  const nlohmann::json j = nlohmann::json::parse(slurp(out));
  CHECK(j.at("valid") == false);
  CHECK(j.at("misoriented_edges") == 9);
  CHECK(j.at("self_intersecting_pairs") == 3);
  CHECK(j.at("file") == mesh_path("angel2.obj"));

  const std::string missing = dir.file("missing.obj");
  CHECK(advol::test::run_advol("check " + q(missing), out) == 2);
  const std::string error = slurp(out);
  CHECK(error.find(missing) != std::string::npos);
  CHECK(std::count(error.begin(), error.end(), '\n') == 1);

  CHECK(advol::test::run_advol("check --help", out) == 0);
  CHECK(slurp(out).find("usage: advol check") != std::string::npos);
  CHECK(advol::test::run_advol("check", out) == 2);
  CHECK(advol::test::run_advol("check --bogus x.obj", out) == 2);
}
