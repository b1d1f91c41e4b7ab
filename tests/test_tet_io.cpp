// Tet mesh writers and readers: bit-exact round trips of every format, attributes through .vtu,
// the atomic writer, hand-written Gmsh files of both versions, and bad files.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/geometry/predicates.h"
#include "core/io/atomic_file.h"
#include "core/io/input_error.h"
#include "core/io/read_formats.h"
#include "core/io/surface_reader.h"
#include "core/io/tet_mesh_reader.h"
#include "core/io/tet_writers.h"
#include "core/mesh/tet_mesh.h"
#include "core/quality/mesh_quality.h"
#include "test_support.h"

using namespace advol;

namespace {

// Two unit cubes of 6 tets side by side, with coordinates that have no short decimal form
// (thirds, tiny and huge exponents scaled in) so that any rounding in the text would show.
TetMesh awkward_mesh() {
  TetMesh m;
  const double c[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int ring[6] = {1, 2, 3, 7, 4, 5};
  const Vec3 scale(1.0 / 3.0, std::sqrt(2.0), 1e-7 * M_PI);
  for (int cube = 0; cube < 2; ++cube) {
    const int base = m.num_vertices();
    for (int i = 0; i < 8; ++i) {
      if (cube == 1 && c[i][0] == 0) continue;  // shared face with cube 0
      m.add_vertex(Vec3((c[i][0] + cube) * scale.x() + 1e5, c[i][1] * scale.y() - 0.1, c[i][2] * scale.z()));
    }
    // Vertex ids of this cube's 8 corners.
    int v[8];
    for (int i = 0, k = 0; i < 8; ++i) {
      if (cube == 1 && c[i][0] == 0) {
        // Corner (0,y,z) of cube 1 is corner (1,y,z) of cube 0.
        for (int j = 0; j < 8; ++j)
          if (c[j][0] == 1 && c[j][1] == c[i][1] && c[j][2] == c[i][2]) v[i] = j;
      } else {
        v[i] = base + k++;
      }
    }
    for (int k = 0; k < 6; ++k) {
      Tet t{v[0], v[ring[k]], v[ring[(k + 1) % 6]], v[6]};
      if (orient3d(m.positions[t[0]], m.positions[t[1]], m.positions[t[2]], m.positions[t[3]]) < 0) std::swap(t[1], t[2]);
      m.add_tet(t);
    }
  }
  m.rebuild_adjacency();
  return m;
}

bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }

std::vector<Tet> sorted_tets(const TetMesh& m) {
  std::vector<Tet> t;
  for (int i = 0; i < m.tet_slots(); ++i) if (m.alive(i)) t.push_back(m.tets[i]);
  std::sort(t.begin(), t.end());
  return t;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// The InputError message of read_tet_mesh(path), or "" if it did not throw one.
std::string read_error(const std::string& path) {
  try {
    read_tet_mesh(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("every tet format round-trips positions bit for bit and tets exactly", "[quality]") {
  const TetMesh m = awkward_mesh();
  REQUIRE(m.check_invariants().ok);
  REQUIRE(m.num_vertices() == 12);
  test::TempDir dir;
  for (const char* ext : {".mesh", ".vtu", ".msh"}) {
    INFO(ext);
    const std::string path = dir.file(std::string("m") + ext);
    write_tet_mesh(m, path);
    const TetMesh back = read_tet_mesh(path);
    REQUIRE(back.num_vertices() == m.num_vertices());
    for (int v = 0; v < m.num_vertices(); ++v) CHECK(same_bits(back.positions[v], m.positions[v]));
    CHECK(sorted_tets(back) == sorted_tets(m));
    const auto r = back.check_invariants();
    CHECK(r.ok);
    CHECK(back.boundary_faces().size() == 20);
  }
}

TEST_CASE("writers drop dead tets and unused vertices, .vtu keeps attributes", "[quality]") {
  TetMesh m = awkward_mesh();
  m.add_vertex(Vec3(7, 7, 7));  // used by no tet
  auto& dist = m.vertex_attributes.get_or_add("distance");
  for (int v = 0; v < m.num_vertices(); ++v) dist[v] = 1.0 / (v + 3.0);
  dist[2] = std::nan("");
  auto& front = m.tet_attributes.get_or_add("front id");
  for (int t = 0; t < m.tet_slots(); ++t) front[t] = t * 0.1;
  m.tet_attributes.get_or_add("scaled_jacobian", 42.0);  // stale copy of a derived field
  test::TempDir dir;
  const std::string path = dir.file("a.vtu");
  write_vtu(m, path);
  const TetMesh back = read_tet_mesh(path);
  CHECK(back.num_vertices() == 12);
  CHECK(back.num_live_tets() == 12);
  const auto* d = back.vertex_attributes.find("distance");
  REQUIRE(d);
  for (int v = 0; v < 12; ++v) {
    if (v == 2) CHECK(std::isnan((*d)[v]));
    else CHECK((*d)[v] == dist[v]);
  }
  const auto* f = back.tet_attributes.find("front id");
  REQUIRE(f);
  for (int t = 0; t < 12; ++t) CHECK((*f)[t] == front[t]);
  // Derived fields are recomputed by the writer and not read back as attributes.
  CHECK(back.tet_attributes.find("scaled_jacobian") == nullptr);
  CHECK(back.tet_attributes.find("volume") == nullptr);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text.find("Name=\"front id\"") != std::string::npos);
  CHECK(text.find("Name=\"radius_ratio\"") != std::string::npos);
  // The stale attribute was not written beside the recomputed field.
  const size_t first = text.find("Name=\"scaled_jacobian\"");
  CHECK(first != std::string::npos);
  CHECK(text.find("Name=\"scaled_jacobian\"", first + 1) == std::string::npos);

  // A dead tet is not written.
  TetMesh holed = awkward_mesh();
  holed.tet_alive[0] = 0;
  holed.rebuild_adjacency();
  write_medit_mesh(holed, dir.file("holed.mesh"));
  CHECK(read_tet_mesh(dir.file("holed.mesh")).num_live_tets() == 11);
}

TEST_CASE("boundary and surface OBJ writers", "[quality]") {
  const TetMesh m = awkward_mesh();
  test::TempDir dir;
  write_tet_mesh(m, dir.file("b.obj"));
  const TriMesh boundary = read_obj(dir.file("b.obj"));
  CHECK(boundary.vertices.size() == 12);  // every vertex of two cubes is on the boundary
  CHECK(boundary.faces.size() == 20);
  // Two boxes of (1/3) x sqrt(2) x 1e-7 pi; the large offset costs some digits in signed_volume().
  const double box = (1.0 / 3.0) * std::sqrt(2.0) * (1e-7 * M_PI);
  CHECK(m.total_volume() == Approx(2 * box).epsilon(1e-9));
  CHECK(boundary.signed_volume() == Approx(2 * box).epsilon(1e-9));
  CHECK(m.total_volume() > 0);

  write_surface_obj(boundary, dir.file("s.obj"));
  const TriMesh again = read_obj(dir.file("s.obj"));
  REQUIRE(again.vertices.size() == boundary.vertices.size());
  for (size_t v = 0; v < again.vertices.size(); ++v) CHECK(same_bits(again.vertices[v], boundary.vertices[v]));
  CHECK(again.faces == boundary.faces);
}

TEST_CASE("atomic writes: a throwing writer leaves no file, missing folders and unknown formats are InputError", "[quality]") {
  test::TempDir dir;
  const std::string path = dir.file("x.mesh");
  CHECK_THROWS(write_file_atomically(path, [](std::ostream& out) {
    out << "partial";
    throw std::runtime_error("writer failed");
  }));
  CHECK(!std::filesystem::exists(path));
  CHECK(std::filesystem::is_empty(dir.path()));  // no temporary left behind either

  const TetMesh m = awkward_mesh();
  for (const char* ext : {".mesh", ".vtu", ".msh", ".obj"})
    CHECK_THROWS_AS(write_tet_mesh(m, dir.file(std::string("no/such/folder/m") + ext)), InputError);
  CHECK_THROWS_AS(write_tet_mesh(m, dir.file("m.xyz")), InputError);
  CHECK(std::filesystem::is_empty(dir.path()));

  // An existing file is replaced only by a complete one.
  write_tet_mesh(m, path);
  const auto size = std::filesystem::file_size(path);
  CHECK_THROWS(write_file_atomically(path, [](std::ostream&) { throw std::runtime_error("no"); }));
  CHECK(std::filesystem::file_size(path) == size);
}

TEST_CASE("Gmsh 2.2 and 4.1 files written by hand, inverted tets are kept as they are", "[quality]") {
  test::TempDir dir;
  // Two tets sharing face 1-2-3; the second one (5 4 2 3 in 4.1 tags) is written inverted.
  write_text(dir.file("v2.msh"),
             "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n3 7 \"vol ume\"\n$EndPhysicalNames\n"
             "$Nodes\n5\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n5 1 1 1\n$EndNodes\n"
             "$Elements\n4\n1 15 2 0 1 1\n2 2 2 1 1 2 3 4\n3 4 2 7 1 1 2 3 4\n4 4 2 7 1 5 2 3 4\n$EndElements\n");
  const TetMesh a = read_tet_mesh(dir.file("v2.msh"));
  CHECK(a.num_vertices() == 5);
  CHECK(a.num_live_tets() == 2);
  const MeshQuality qa = mesh_quality(a);
  CHECK(qa.inverted == 1);  // 5 2 3 4 is negatively oriented; not silently flipped
  CHECK(a.tets[1] == Tet{4, 1, 2, 3});

  // 4.1 with non-contiguous node tags, two node blocks (one parametric on a curve) and skipped sections.
  write_text(dir.file("v4.msh"),
             "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n0 1 0 1\n1 0 0 0 1 0 0 0 0\n1 0 0 0 1 1 1 0 0\n$EndEntities\n"
             "$Nodes\n2 4 10 40\n1 1 1 2\n10\n20\n0 0 0 0.0\n1 0 0 1.0\n3 1 0 2\n30\n40\n0 1 0\n0 0 1\n$EndNodes\n"
             "$Comments\nanything $Nodes here\n$EndComments\n"
             "$Elements\n2 2 1 2\n1 1 1 1\n1 10 20\n3 1 4 1\n2 10 20 30 40\n$EndElements\n");
  const TetMesh b = read_tet_mesh(dir.file("v4.msh"));
  REQUIRE(b.num_vertices() == 4);
  CHECK(b.positions[3] == Vec3(0, 0, 1));
  CHECK(b.tets[0] == Tet{0, 1, 2, 3});
  CHECK(mesh_quality(b).inverted == 0);
}

TEST_CASE("bad tet mesh files are InputErrors naming the file", "[quality]") {
  test::TempDir dir;
  auto bad = [&](const std::string& name, const std::string& text) {
    write_text(dir.file(name), text);
    const std::string message = read_error(dir.file(name));
    INFO(name << ": " << message);
    CHECK(message.find(dir.file(name)) != std::string::npos);
    return message;
  };
  const std::string header = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  CHECK(bad("binary.msh", "$MeshFormat\n4.1 1 8\n\x01\x00\x00\x00\n$EndMeshFormat\n").find("binary") != std::string::npos);
  CHECK(bad("v3.msh", "$MeshFormat\n3.0 0 8\n$EndMeshFormat\n").find("version") != std::string::npos);
  CHECK(!bad("garbage.msh", "hello world").empty());
  CHECK(!bad("truncated.msh", header + "$Nodes\n1 4 1 4\n3 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0").empty());
  CHECK(bad("missing_node.msh", header + "$Nodes\n1 1 1 1\n3 1 0 1\n1\n0 0 0\n$EndNodes\n"
                                        "$Elements\n1 1 1 1\n3 1 4 1\n1 1 2 3 4\n$EndElements\n")
            .find("node 2") != std::string::npos);
  CHECK(bad("hex.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n$Elements\n1\n"
                       "1 5 0 1 1 1 1 1 1 1 1\n$EndElements\n")
            .find("type 5") != std::string::npos);
  CHECK(bad("no_tets.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n$Elements\n0\n$EndElements\n")
            .find("no tetrahedra") != std::string::npos);
  CHECK(bad("repeated.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n"
                            "$Elements\n1\n1 4 0 1 2 3 3\n$EndElements\n")
            .find("twice") != std::string::npos);
  CHECK(bad("nan.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 nan 0 0\n$EndNodes\n").size() > 0);

  const std::string vtu_head =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\">\n<UnstructuredGrid>\n"
      "<Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">\n";
  const std::string points =
      "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points>\n";
  auto cells = [](const std::string& conn, const std::string& type) {
    return "<Cells><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">" + conn +
           "</DataArray><DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">4</DataArray>"
           "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">" + type + "</DataArray></Cells>\n";
  };
  const std::string tail = "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  // The good one first, so that the bad ones below fail for their own reason.
  write_text(dir.file("good.vtu"), vtu_head + points + cells("0 1 2 3", "10") + tail);
  CHECK(read_tet_mesh(dir.file("good.vtu")).num_live_tets() == 1);
  CHECK(bad("binary.vtu", vtu_head + "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\">AAAA"
                                     "</DataArray></Points>\n" + cells("0 1 2 3", "10") + tail)
            .find("ASCII") != std::string::npos);
  CHECK(bad("hexcell.vtu", vtu_head + points + cells("0 1 2 3", "12") + tail).find("type 12") != std::string::npos);
  CHECK(bad("range.vtu", vtu_head + points + cells("0 1 2 9", "10") + tail).find("point 9") != std::string::npos);
  CHECK(bad("short.vtu", vtu_head + points + cells("0 1 2", "10") + tail).find("connectivity") != std::string::npos);
  CHECK(!bad("nopiece.vtu", "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid></UnstructuredGrid></VTKFile>").empty());
  CHECK(!bad("poly.vtu", "<VTKFile type=\"PolyData\"></VTKFile>").empty());
  CHECK(!bad("truncated.vtu", (vtu_head + points).substr(0, 150)).empty());

  CHECK(!bad("notets.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 0 0 0\nEnd\n").empty());
  CHECK(read_error(dir.file("missing.vtu")).find("missing.vtu") != std::string::npos);
  CHECK(bad("x.xyz", "1 2 3").find("unknown") != std::string::npos);
}

TEST_CASE("advol convert between tet formats, to the boundary, and between surfaces", "[quality]") {
  test::TempDir dir;
  const TetMesh m = awkward_mesh();
  write_medit_mesh(m, dir.file("in.mesh"));
  const std::string log = dir.file("log.txt");
  CHECK(test::run_advol("convert '" + dir.file("in.mesh") + "' '" + dir.file("a.vtu") + "'", log) == 0);
  CHECK(test::run_advol("convert '" + dir.file("a.vtu") + "' '" + dir.file("b.msh") + "'", log) == 0);
  CHECK(test::run_advol("convert '" + dir.file("b.msh") + "' '" + dir.file("c.mesh") + "'", log) == 0);
  const TetMesh c = read_tet_mesh(dir.file("c.mesh"));
  REQUIRE(c.num_vertices() == m.num_vertices());
  for (int v = 0; v < m.num_vertices(); ++v) CHECK(same_bits(c.positions[v], m.positions[v]));
  CHECK(sorted_tets(c) == sorted_tets(m));
  CHECK(test::run_advol("convert '" + dir.file("c.mesh") + "' '" + dir.file("d.obj") + "'", log) == 0);
  CHECK(read_surface(dir.file("d.obj")).faces.size() == 20);
  // Surface to surface.
  CHECK(test::run_advol("convert '" + test::mesh_path("duck.obj") + "' '" + dir.file("duck.obj") + "'", log) == 0);
  const TriMesh duck = read_surface(test::mesh_path("duck.obj"));
  const TriMesh copy = read_surface(dir.file("duck.obj"));
  REQUIRE(copy.vertices.size() == duck.vertices.size());
  for (size_t v = 0; v < duck.vertices.size(); ++v) CHECK(same_bits(copy.vertices[v], duck.vertices[v]));
  CHECK(copy.faces == duck.faces);
  // Refused conversions and bad usage exit with 2.
  CHECK(test::run_advol("convert '" + test::mesh_path("duck.obj") + "' '" + dir.file("duck.vtu") + "'", log) == 2);
  CHECK(!std::filesystem::exists(dir.file("duck.vtu")));
  CHECK(test::run_advol("convert '" + dir.file("in.mesh") + "' '" + dir.file("out.xyz") + "'", log) == 2);
  CHECK(test::run_advol("convert '" + dir.file("in.mesh") + "'", log) == 2);
  CHECK(test::run_advol("convert '" + dir.file("nothing.mesh") + "' '" + dir.file("o.vtu") + "'", log) == 2);
  CHECK(test::run_advol("convert --help", log) == 0);
  // A tet mesh with an inverted tet is refused, not written.
  write_text(dir.file("inv.msh"), "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n"
                                  "$EndNodes\n$Elements\n1\n1 4 0 2 1 3 4\n$EndElements\n");
  CHECK(test::run_advol("convert '" + dir.file("inv.msh") + "' '" + dir.file("inv.vtu") + "'", log) == 2);
  CHECK(!std::filesystem::exists(dir.file("inv.vtu")));
  CHECK(test::run_advol("quality '" + dir.file("inv.msh") + "' --json", log) == 0);
  std::ifstream in(log);
  CHECK(nlohmann::json::parse(in)["inverted"] == 1);
}
