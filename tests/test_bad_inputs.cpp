// Hostile and odd inputs through the tool, as a user meets them (issue 5, item 1). Every bad surface,
// tet mesh or config ends in exit 2 and one line that names the file (or the config key) and the
// problem; surfaces that are valid but odd (1e-9 across, near 1e30, far beyond, inside-out) give a valid
// mesh and a warning. The reader-level classes (garbage, NaN, bad indices, no faces, ...) are also in
// test_surface_io.cpp and test_tet_io.cpp; here they go through `advol` itself.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "core/io/tet_mesh_reader.h"
#include "core/io/tet_writers.h"
#include "core/quality/mesh_quality.h"
#include "core/validate/orient_outward.h"
#include "mesh_builders.h"
#include "test_support.h"

using namespace advol;
using advol::test::TempDir;

namespace {

std::string quote(const std::string& s) { return "'" + s + "'"; }

void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

struct Run {
  int code;
  std::string log;
  std::vector<std::string> lines() const {
    std::vector<std::string> out;
    std::istringstream in(log);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  }
};

Run run_tool(const TempDir& dir, const std::string& args) {
  const std::string log = dir.file("log.txt");
  const int code = test::run_advol(args, log);
  return {code, test::slurp(log)};
}

// The tool refused the input the way a user should see it: exit 2, nothing but one line, an error
// (not an internal error) naming `subject` (a path or a config key) and containing `problem`.
void require_one_line_refusal(const Run& r, const std::string& subject, const std::string& problem) {
  INFO("log: " << r.log);
  REQUIRE(r.code == 2);
  const auto lines = r.lines();
  REQUIRE(lines.size() == 1);
  CHECK(lines[0].find(": error: ") != std::string::npos);
  CHECK(lines[0].find("internal error") == std::string::npos);
  CHECK(lines[0].find(subject) != std::string::npos);
  CHECK(lines[0].find(problem) != std::string::npos);
}

// ---- surfaces, built here ----

// The octahedron subdivided `levels` times, its vertices pushed onto the sphere of radius 1/2 around
// the origin; faces outward. Convex, so it is a valid target at any subdivision.
TriMesh octasphere(int levels) {
  TriMesh m;
  m.vertices = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  m.faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      m.vertices.push_back((m.vertices[a] + m.vertices[b]).normalized());
      return midpoint[key] = static_cast<int>(m.vertices.size()) - 1;
    };
    std::vector<Tri> faces;
    for (const Tri& f : m.faces) {
      const int ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      faces.insert(faces.end(), {{f[0], ab, ca}, {f[1], bc, ab}, {f[2], ca, bc}, {ab, bc, ca}});
    }
    m.faces = faces;
  }
  for (Vec3& p : m.vertices) p *= 0.5;
  return m;
}

// The unit corner tet, faces outward; `offset` moves it.
TriMesh corner_tet(const Vec3& offset = Vec3::Zero()) {
  TriMesh m;
  m.vertices = {offset, offset + Vec3(1, 0, 0), offset + Vec3(0, 1, 0), offset + Vec3(0, 0, 1)};
  m.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

TriMesh merged(const TriMesh& a, const TriMesh& b) {
  TriMesh m = a;
  const int n = static_cast<int>(a.vertices.size());
  m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (Tri f : b.faces) m.faces.push_back({f[0] + n, f[1] + n, f[2] + n});
  return m;
}

TriMesh scaled(TriMesh m, int exponent) {
  for (Vec3& p : m.vertices)
    for (int a = 0; a < 3; ++a) p[a] = std::ldexp(p[a], exponent);
  return m;
}

TriMesh reversed(TriMesh m) {
  for (Tri& f : m.faces) std::swap(f[1], f[2]);
  return m;
}

// A torus of 4 x 3 quads (R = 2, r = 1), each split in two, oriented outward: closed, genus 1.
TriMesh torus() {
  TriMesh m;
  const int n = 4, k = 3;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < k; ++j) {
      const double u = 2 * pi * i / n, v = 2 * pi * j / k;
      m.vertices.emplace_back((2 + std::cos(v)) * std::cos(u), (2 + std::cos(v)) * std::sin(u), std::sin(v));
    }
  auto id = [&](int i, int j) { return (i % n) * k + (j % k); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < k; ++j) {
      m.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

// ---- the formats, written here from a TriMesh or a TetMesh ----

std::string number(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

std::string as_obj(const TriMesh& m) {
  std::string s;
  for (const Vec3& p : m.vertices) s += "v " + number(p.x()) + " " + number(p.y()) + " " + number(p.z()) + "\n";
  for (const Tri& f : m.faces)
    s += "f " + std::to_string(f[0] + 1) + " " + std::to_string(f[1] + 1) + " " + std::to_string(f[2] + 1) + "\n";
  return s;
}

std::string as_off(const TriMesh& m) {
  std::string s = "OFF\n" + std::to_string(m.vertices.size()) + " " + std::to_string(m.faces.size()) + " 0\n";
  for (const Vec3& p : m.vertices) s += number(p.x()) + " " + number(p.y()) + " " + number(p.z()) + "\n";
  for (const Tri& f : m.faces) s += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
  return s;
}

std::string as_ascii_stl(const TriMesh& m) {
  std::string s = "solid test\n";
  for (const Tri& f : m.faces) {
    s += "facet normal 0 0 0\nouter loop\n";
    for (int v : f) s += "vertex " + number(m.vertices[v].x()) + " " + number(m.vertices[v].y()) + " " + number(m.vertices[v].z()) + "\n";
    s += "endloop\nendfacet\n";
  }
  return s + "endsolid test\n";
}

template <class T>
void append(std::string& s, T value) {
  char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));  // little-endian hosts (x86, arm64)
  s.append(b, sizeof(T));
}

std::string as_binary_stl(const TriMesh& m) {
  std::string s(80, ' ');
  append<std::uint32_t>(s, static_cast<std::uint32_t>(m.faces.size()));
  for (const Tri& f : m.faces) {
    for (int i = 0; i < 3; ++i) append<float>(s, 0.0f);
    for (int v : f)
      for (int a = 0; a < 3; ++a) append<float>(s, static_cast<float>(m.vertices[v][a]));
    append<std::uint16_t>(s, 0);
  }
  return s;
}

std::string ply_header(const TriMesh& m, const std::string& format) {
  return "ply\nformat " + format + " 1.0\nelement vertex " + std::to_string(m.vertices.size()) +
         "\nproperty double x\nproperty double y\nproperty double z\nelement face " + std::to_string(m.faces.size()) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
}

std::string as_ascii_ply(const TriMesh& m) {
  std::string s = ply_header(m, "ascii");
  for (const Vec3& p : m.vertices) s += number(p.x()) + " " + number(p.y()) + " " + number(p.z()) + "\n";
  for (const Tri& f : m.faces) s += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
  return s;
}

std::string as_binary_ply(const TriMesh& m) {
  std::string s = ply_header(m, "binary_little_endian");
  for (const Vec3& p : m.vertices)
    for (int a = 0; a < 3; ++a) append<double>(s, p[a]);
  for (const Tri& f : m.faces) {
    append<std::uint8_t>(s, 3);
    for (int v : f) append<std::int32_t>(s, v);
  }
  return s;
}

std::string as_medit_triangles(const TriMesh& m) {
  std::string s = "MeshVersionFormatted 2\nDimension 3\nVertices\n" + std::to_string(m.vertices.size()) + "\n";
  for (const Vec3& p : m.vertices) s += number(p.x()) + " " + number(p.y()) + " " + number(p.z()) + " 0\n";
  s += "Triangles\n" + std::to_string(m.faces.size()) + "\n";
  for (const Tri& f : m.faces)
    s += std::to_string(f[0] + 1) + " " + std::to_string(f[1] + 1) + " " + std::to_string(f[2] + 1) + " 0\n";
  return s + "End\n";
}

// The last 8 bytes of each file hold part of its last record (End / closing tags are shorter), so
// cutting them truncates data rather than a trailer a reader may do without.
// Tallies for the summary line each test case prints (the issue's note quotes them).
struct Tally {
  int refused_one_line = 0;  // exit 2 and a one-line error
  int refused_verdict = 0;   // exit 2 from `advol check`'s verdict (the file was readable)
  int accepted_with_warning = 0;
};

}  // namespace

TEST_CASE("surfaces advol mesh refuses: exit 2, one line naming the file and the problem, nothing written",
          "[bad-input]") {
  TempDir dir;
  const std::string out = dir.file("out.mesh");
  Tally tally;
  auto refused = [&](const std::string& name, const std::string& bytes, const std::string& problem) {
    const std::string path = dir.file(name);
    write_file(path, bytes);
    INFO(name);
    require_one_line_refusal(run_tool(dir, "mesh " + quote(path) + " -o " + quote(out)), path, problem);
    CHECK_FALSE(std::filesystem::exists(out));
    ++tally.refused_one_line;
  };
  const TriMesh tet = corner_tet();

  TriMesh duplicate = tet;
  duplicate.faces.push_back(tet.faces[0]);
  refused("duplicate_face.obj", as_obj(duplicate), "3 non-manifold edges");
  TriMesh two_sided = tet;
  two_sided.faces.push_back({tet.faces[0][0], tet.faces[0][2], tet.faces[0][1]});
  refused("duplicate_reversed_face.obj", as_obj(two_sided), "3 non-manifold edges");

  // Vertex 4 is the midpoint of edge 0-1: the face (0,1,4) has zero area, and the rest stays closed
  // and consistently oriented around it.
  TriMesh flat = tet;
  flat.vertices.push_back(Vec3(0.5, 0, 0));
  flat.faces = {{0, 2, 1}, {0, 4, 3}, {4, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 1, 4}};
  refused("zero_area_face.obj", as_obj(flat), "1 degenerate faces");
  TriMesh repeated = tet;
  repeated.faces.push_back({0, 0, 1});
  refused("repeated_index_face.obj", as_obj(repeated), "degenerate faces");

  refused("two_components.obj", as_obj(merged(tet, corner_tet(Vec3(3, 0, 0)))), "2 components");
  refused("self_intersecting.obj", as_obj(merged(tet, corner_tet(Vec3(0.2, 0.2, 0.2)))), "self-intersecting");
  TriMesh open = tet;
  open.faces.pop_back();
  refused("open.obj", as_obj(open), "open (3 boundary edges)");
  // A second tet whose corner is the first tet's vertex 1 (the same index): two fans at one vertex.
  TriMesh pinched = tet;
  pinched.vertices.insert(pinched.vertices.end(), {Vec3(2, 0, 0), Vec3(1, 1, 0), Vec3(1, 0, 1)});
  for (const Tri& f : tet.faces) {
    Tri g;
    for (int k = 0; k < 3; ++k) g[k] = f[k] == 0 ? 1 : f[k] + 3;
    pinched.faces.push_back(g);
  }
  refused("nonmanifold_vertex.obj", as_obj(pinched), "1 non-manifold vertices");
  TriMesh misoriented = tet;
  std::swap(misoriented.faces[3][1], misoriented.faces[3][2]);
  refused("misoriented.obj", as_obj(misoriented), "3 misoriented edges");
  refused("torus.obj", as_obj(torus()), "genus 1");

  refused("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "line 2: non-finite coordinate");
  refused("inf.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 inf 0\n3 0 1 2\n", "non-finite");
  refused("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "vertex index 4 out of range");
  refused("negative.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -2 1\n", "vertex index -2 out of range");
  refused("no_faces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "no faces");
  std::string noise;
  for (int i = 0; i < 2000; ++i) noise += static_cast<char>((i * 7919 + 13) % 256);
  refused("garbage.stl", noise, "");
  refused("garbage.ply", noise, "not a PLY file");
  std::string short_stl = as_binary_stl(tet);
  short_stl[80] = 5;  // five triangles announced, four stored
  refused("wrong_count.stl", short_stl, "binary STL header says 5 triangles");
  // Elements without properties read nothing; a count of 10^18 of them used to spin for ever.
  refused("endless.ply",
          "ply\nformat ascii 1.0\nelement junk 1000000000000000000\nelement vertex 3\nproperty float x\n"
          "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
          "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
          "open (3 boundary edges)");
  refused("huge_count.ply",
          "ply\nformat binary_little_endian 1.0\nelement vertex 100000000\nproperty float x\nproperty float y\n"
          "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n",
          "element 'vertex' count 100000000 is more than the rest of the file can hold");
  // Beyond what a double's arithmetic can hold: the diagonal itself overflows.
  TriMesh too_far = tet;
  too_far.vertices[1] = Vec3(1.5e308, 0, 0);
  too_far.vertices[2] = Vec3(-1.5e308, 1, 0);
  refused("overflow.obj", as_obj(too_far), "coordinates too large");

  // The shared set's deliberately bad models (MANIFEST.md gives the reasons).
  for (const auto& [name, problem] : std::vector<std::pair<std::string, std::string>>{
           {"bad_open_sphere.obj", "open (6 boundary edges)"},
           {"bad_nonmanifold_edge.obj", "1 non-manifold edges"},
           {"bad_nonmanifold_vertex.obj", "1 non-manifold vertices; 2 components"},
           {"bad_torus_genus1.obj", "genus 1"},
           {"angel2.obj", "9 misoriented edges"}}) {
    INFO(name);
    require_one_line_refusal(run_tool(dir, "mesh " + quote(test::mesh_path(name)) + " -o " + quote(out)),
                             test::mesh_path(name), problem);
    ++tally.refused_one_line;
  }
  WARN("bad surfaces refused by advol mesh with exit 2 and one line: " << tally.refused_one_line);
}

TEST_CASE("every format truncated: exit 2 from advol check and advol quality, never a crash", "[bad-input]") {
  TempDir dir;
  Tally tally;
  const TriMesh sphere = octasphere(2);
  const std::vector<std::pair<std::string, std::string>> surfaces = {
      {"sphere.obj", as_obj(sphere)},           {"sphere.off", as_off(sphere)},
      {"ascii.stl", as_ascii_stl(sphere)},      {"binary.stl", as_binary_stl(sphere)},
      {"ascii.ply", as_ascii_ply(sphere)},      {"binary.ply", as_binary_ply(sphere)},
      {"triangles.mesh", as_medit_triangles(sphere)}};
  for (const auto& [name, bytes] : surfaces) {
    const std::string path = dir.file(name);
    write_file(path, bytes);
    INFO(name);
    REQUIRE(run_tool(dir, "check " + quote(path)).code == 0);  // whole, it is valid: truncation is the cause
    for (const size_t keep : {bytes.size() / 2, bytes.size() - 8}) {
      INFO("kept " << keep << " of " << bytes.size() << " bytes");
      write_file(path, bytes.substr(0, keep));
      const Run r = run_tool(dir, "check " + quote(path));
      CHECK(r.code == 2);
      if (r.log.find("verdict:") != std::string::npos) {
        // A cut at a line end can leave a readable file: then the surface it holds is not closed.
        CHECK(r.log.find("verdict:          invalid: ") != std::string::npos);
        ++tally.refused_verdict;
      } else {
        require_one_line_refusal(r, path, "");
        ++tally.refused_one_line;
      }
    }
  }

  const TetMesh ball = test::tet_ball(1);
  for (const std::string name : {"ball.mesh", "ball.vtu", "ball.msh"}) {
    const std::string path = dir.file(name);
    write_tet_mesh(ball, path);
    const std::string bytes = test::slurp(path);
    INFO(name);
    REQUIRE(run_tool(dir, "quality " + quote(path)).code == 0);
    for (const size_t keep : {bytes.size() / 2, bytes.size() - 8}) {
      INFO("kept " << keep << " of " << bytes.size() << " bytes");
      write_file(path, bytes.substr(0, keep));
      require_one_line_refusal(run_tool(dir, "quality " + quote(path)), path, "");
      ++tally.refused_one_line;
    }
  }
  WARN("truncated files: " << tally.refused_one_line << " refused with one line, " << tally.refused_verdict
                           << " read but judged invalid (exit 2)");
}

TEST_CASE("malformed configs: exit 2 and one line naming the config or the key, before the surface is read",
          "[bad-input]") {
  TempDir dir;
  Tally tally;
  const std::string out = dir.file("out.mesh");
  // The surface does not exist: a config error must come first.
  const std::string run = "mesh " + quote(dir.file("not_read.obj")) + " -o " + quote(out);
  auto refused_file = [&](const std::string& name, const std::string& text, const std::string& subject,
                          const std::string& problem) {
    const std::string path = dir.file(name);
    write_file(path, text);
    INFO(name << ": " << text);
    require_one_line_refusal(run_tool(dir, run + " --config " + quote(path)), subject.empty() ? path : subject, problem);
    CHECK_FALSE(std::filesystem::exists(out));
    ++tally.refused_one_line;
  };
  refused_file("trailing_comma.json", R"({"target_edge_length": 0.1,})", "", "invalid JSON");
  refused_file("empty.json", "", "", "invalid JSON");
  refused_file("truncated.json", R"({"limits": {"max_iterations": 5)", "", "invalid JSON");
  refused_file("not_json.json", "target_edge_length = 0.1\n", "", "invalid JSON");
  refused_file("array.json", "[0.1]", "config", "expected a JSON object");
  refused_file("unknown_key.json", R"({"colour": "blue"})", "colour", "unknown key");
  refused_file("unknown_nested_key.json", R"({"limits": {"max_iteration": 5}})", "limits.max_iteration", "unknown key");
  refused_file("unknown_strategy_option.json", R"({"smoother": {"name": "laplacian", "pases": 3}})", "smoother.pases",
               "unknown key");
  refused_file("string_for_number.json", R"({"target_edge_length": "0.1"})", "target_edge_length", "expected a number");
  refused_file("number_for_bool.json", R"({"advance": {"project_at_end": 1}})", "advance.project_at_end",
               "expected true or false");
  refused_file("fraction_for_integer.json", R"({"limits": {"max_iterations": 2.5}})", "limits.max_iterations",
               "expected an integer");
  refused_file("string_for_strategy.json", R"({"smoother": "laplacian"})", "smoother", "expected a JSON object");
  refused_file("number_for_section.json", R"({"limits": 5})", "limits", "expected a JSON object");
  refused_file("too_fast.json", R"({"advance": {"speed_factor": 7}})", "advance.speed_factor", "is not in [0.001, 1]");
  refused_file("no_iterations.json", R"({"limits": {"max_iterations": 0}})", "limits.max_iterations", "is not in [1,");
  refused_file("negative_length.json", R"({"target_edge_length": -0.02})", "target_edge_length", "is not in");
  refused_file("huge_unsigned.json", R"({"limits": {"max_tets": 18446744073709551615}})", "limits.max_tets",
               "18446744073709551615 is not in");
  refused_file("unknown_refinement.json", R"({"refinement": {"name": "magic"}})", "refinement.name", "unknown refinement 'magic'");
  refused_file("unknown_red_scope.json", R"({"refinement": {"name": "thesis_red", "scope": "everything"}})",
               "refinement.scope", "active_front");
  refused_file("unknown_smoother.json", R"({"smoother": {"name": 3}})", "smoother", "");
  refused_file("toward_without_freeze.json", R"({"advance": {"toward_target_after_stalled": 2}})",
               "advance.toward_target_after_stalled", "must be below advance.freeze_after_stalled_iterations (0)");
  refused_file("snap_without_freeze.json",
               R"({"advance": {"reflex_snap_after_stalled": 2, "freeze_after_stalled_iterations": 0, "crease_angle": 60}})",
               "advance.reflex_snap_after_stalled", "must be below advance.freeze_after_stalled_iterations (0)");
  refused_file("snap_without_creases.json",
               R"({"advance": {"reflex_snap_after_stalled": 2, "freeze_after_stalled_iterations": 5, "crease_angle": 0}})",
               "advance.reflex_snap_after_stalled", "needs advance.crease_angle above 0");
  refused_file("retry_not_array.json", R"({"retry_on_stall": {"advance": {}}})", "retry_on_stall", "expected a JSON array");
  refused_file("retry_not_object.json", R"({"retry_on_stall": [3]})", "retry_on_stall[0]", "expected a JSON object");
  refused_file("retry_of_setup.json", R"({"retry_on_stall": [{}, {"target_edge_length": 0.01}]})",
               "retry_on_stall[1].target_edge_length", "a retry may change only advance, start_shape, smoother and refinement");
  refused_file("retry_bad_value.json", R"({"retry_on_stall": [{"advance": {"speed_factor": 7}}]})",
               "retry_on_stall[0]: advance.speed_factor", "is not in [0.001, 1]");
  refused_file("coarse_below_one.json", R"({"advance": {"coarse_factor": 0.5}})", "advance.coarse_factor",
               "is not in [1, 8]");
  refused_file("toward_after_freeze.json",
               R"({"advance": {"toward_target_after_stalled": 5, "freeze_after_stalled_iterations": 5}})",
               "advance.toward_target_after_stalled", "must be below advance.freeze_after_stalled_iterations (5)");

  require_one_line_refusal(run_tool(dir, run + " --config " + quote(dir.file("missing.json"))), dir.file("missing.json"),
                           "cannot open config");
  require_one_line_refusal(run_tool(dir, run + " --set target_edge_length"), "--set target_edge_length", "expected key=value");
  require_one_line_refusal(run_tool(dir, run + " --set limits.threads=many"), "limits.threads", "expected an integer");
  tally.refused_one_line += 3;
  WARN("malformed configs refused with exit 2 and one line: " << tally.refused_one_line);
}

namespace {

struct Meshed {
  int code;
  std::string log;
  nlohmann::json summary;
  TetMesh mesh;
};

// `advol mesh` on `surface` with the default config at a coarse edge length; the output read back.
Meshed mesh_of(const TempDir& dir, const std::string& name, const TriMesh& surface) {
  const std::string path = dir.file(name + ".obj"), out = dir.file(name + ".mesh");
  write_file(path, as_obj(surface));
  const Run r = run_tool(dir, "mesh " + quote(path) + " -o " + quote(out) + " --config " +
                               quote(test::source_path("configs/default.json")) +
                               " --set target_edge_length=0.15 --set limits.timeout_seconds=300 --quiet");
  Meshed m{r.code, r.log, nlohmann::json(), TetMesh()};
  if (std::filesystem::exists(out)) {
    m.summary = nlohmann::json::parse(test::slurp(dir.file(name + ".summary.json")));
    m.mesh = read_tet_mesh(out);
  }
  return m;
}

// What `advol quality` says about the written mesh: the number of inverted and flat tets.
long inverted_by_advol_quality(const TempDir& dir, const std::string& name) {
  const std::string json = dir.file(name + ".quality.json");
  if (test::run_advol("quality " + quote(dir.file(name + ".mesh")) + " --json", json) != 0) return -1;
  const auto q = nlohmann::json::parse(test::slurp(json));
  return q.at("inverted").get<long>() + q.at("degenerate").get<long>();
}

}  // namespace

TEST_CASE("valid but odd surfaces: 1e-9 across, near 1e30, near 1e301 and inside-out give a valid mesh and a warning",
          "[bad-input][mesh]") {
  TempDir dir;
  Tally tally;
  // The unit sphere (diagonal sqrt 3) is the reference; the odd ones are exact copies of it (powers of
  // two, or every face reversed), so the right answer is its mesh, scaled or as it is.
  const TriMesh sphere = octasphere(3);
  const Meshed unit = mesh_of(dir, "unit", sphere);
  INFO(unit.log);
  REQUIRE(unit.code == 0);
  REQUIRE(unit.mesh.check_invariants().ok);
  CHECK(unit.summary["warnings"].empty());

  const std::vector<std::tuple<std::string, int, bool>> cases = {
      {"tiny", -30, false},   // 1.6e-9 across
      {"huge", 100, false},   // coordinates up to 6.3e29
      {"vast", 1000, false},  // coordinates up to 5.4e300
      {"inside_out", 0, true}};
  for (const auto& [name, exponent, inside_out] : cases) {
    INFO(name);
    const TriMesh surface = inside_out ? reversed(sphere) : scaled(sphere, exponent);
    const Meshed odd = mesh_of(dir, name, surface);
    INFO(odd.log);
    REQUIRE(odd.code == 0);
    const std::string warning = inside_out ? kReversedWarning : "meshed at 2^" + std::to_string(-exponent) + " times its size";
    CHECK(odd.log.find("warning: " + dir.file(name + ".obj")) != std::string::npos);
    CHECK(odd.log.find(warning) != std::string::npos);
    REQUIRE(odd.summary["warnings"].size() == 1);
    CHECK(odd.summary["warnings"][0].get<std::string>().find(warning) != std::string::npos);
    CHECK(odd.summary["target"]["scale_exponent"].get<int>() == -exponent);
    CHECK(odd.summary["target"]["diagonal"].get<double>() == std::ldexp(unit.summary["target"]["diagonal"].get<double>(), exponent));

    // Valid: invariants, and 0 inverted or flat tets by `advol quality`.
    const InvariantReport inv = odd.mesh.check_invariants();
    INFO((inv.problems.empty() ? std::string() : inv.problems.front()));
    CHECK(inv.ok);
    CHECK(inverted_by_advol_quality(dir, name) == 0);
    // Correct: the reference mesh, every coordinate scaled by exactly 2^exponent.
    REQUIRE(odd.mesh.num_vertices() == unit.mesh.num_vertices());
    CHECK(odd.mesh.tets == unit.mesh.tets);
    int differing = 0;
    for (int v = 0; v < unit.mesh.num_vertices(); ++v)
      for (int a = 0; a < 3; ++a) differing += odd.mesh.positions[v][a] != std::ldexp(unit.mesh.positions[v][a], exponent);
    CHECK(differing == 0);
    ++tally.accepted_with_warning;
  }
  WARN("valid but odd surfaces meshed with a warning and an exact copy of the reference mesh: " << tally.accepted_with_warning);
}
