// Surface readers: every format on small hand-written files (binary ones written here byte by byte),
// compared with the vertices and faces they were written from; then one bad file per failure class.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "core/io/input_error.h"
#include "core/io/medit_reader.h"
#include "core/io/surface_reader.h"
#include "test_support.h"

using namespace advol;
using advol::test::TempDir;

namespace {

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

void write_bytes(const std::string& path, const std::vector<unsigned char>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

// Little- or big-endian appenders for the binary files.
template <class T>
void put(std::vector<unsigned char>& out, T value, bool big_endian = false) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));  // the test host is little-endian (x86/arm64)
  for (size_t i = 0; i < sizeof(T); ++i) out.push_back(big_endian ? b[sizeof(T) - 1 - i] : b[i]);
}

// A square pyramid: base 0..3 at z = 0, apex 4; faces outward, the base as one quad in the files.
const std::vector<Vec3> kPyramid = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}};
// The base quad (3,2,1,0) fan-triangulated from its first corner, then the four sides.
const std::vector<Tri> kPyramidFaces = {{3, 2, 1}, {3, 1, 0}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};

void require_pyramid(const TriMesh& m) {
  REQUIRE(m.vertices.size() == kPyramid.size());
  for (size_t i = 0; i < kPyramid.size(); ++i) CHECK(m.vertices[i] == kPyramid[i]);
  CHECK(m.faces == kPyramidFaces);
}

// A face as its three corner positions, rotated so the smallest comes first (orientation kept).
using PointFace = std::array<std::array<double, 3>, 3>;
std::vector<PointFace> point_faces(const TriMesh& m) {
  std::vector<PointFace> out;
  for (const Tri& f : m.faces) {
    PointFace pf;
    for (int k = 0; k < 3; ++k) pf[k] = {m.vertices[f[k]].x(), m.vertices[f[k]].y(), m.vertices[f[k]].z()};
    while (!(pf[0] <= pf[1] && pf[0] <= pf[2])) std::rotate(pf.begin(), pf.begin() + 1, pf.end());
    out.push_back(pf);
  }
  std::sort(out.begin(), out.end());
  return out;
}
std::vector<PointFace> point_faces(const std::vector<Vec3>& v, const std::vector<Tri>& f) {
  TriMesh m;
  m.vertices = v;
  m.faces = f;
  return point_faces(m);
}

// The unit corner tet 0=(0,0,0) 1=(1,0,0) 2=(0,1,0) 3=(0,0,1), faces outward.
const std::vector<Vec3> kTet = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const std::vector<Tri> kTetFaces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

// read_surface must throw an InputError naming the file and containing `what`.
void require_rejected(const std::string& path, const std::string& what) {
  INFO("file " << path);
  try {
    read_surface(path);
    FAIL("no InputError");
  } catch (const InputError& e) {
    const std::string message = e.what();
    INFO("message: " << message);
    CHECK(message.rfind(path + ": ", 0) == 0);
    CHECK(message.find(what) != std::string::npos);
    CHECK(message.find('\n') == std::string::npos);
  }
}

}  // namespace

TEST_CASE("OBJ: quads fan-triangulated, v/vt/vn corners, relative indices, ignored statements", "[surface]") {
  TempDir dir;
  const std::string path = dir.file("pyramid.obj");
  write_text(path,
             "# a pyramid\nmtllib pyramid.mtl\no pyramid\n"
             "v 0 0 0\nv 1 0 0\r\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nv 0.5 0.5 1.0 1.0\n"
             "g sides\nusemtl red\ns 1\n"
             "f 4/1/1 3/1/1 2/1/1 1/1/1\n"
             "f 1//1 2//1 5//1   # comment after a face\n"
             "f -4 -3 -1\n"
             "f 3/1 4/1 5/1\n"
             "f +4 1 5");  // no final newline
  require_pyramid(read_surface(path));
  // The extension is matched case-insensitively.
  const std::string upper = dir.file("PYRAMID.OBJ");
  std::filesystem::copy_file(path, upper);
  require_pyramid(read_surface(upper));
}

TEST_CASE("OFF: header variants, colours after records, polygon faces", "[surface]") {
  TempDir dir;
  const std::string body =
      "# vertices with colours\n0 0 0 255 0 0\n1 0 0 255 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n"
      "4 3 2 1 0 10 20 30\n3 0 1 4\n3 1 2 4\n3 2 3 4\n3 3 0 4 1 1 1\n";
  const std::string a = dir.file("a.off"), b = dir.file("b.off"), c = dir.file("c.off");
  write_text(a, "OFF\n5 5 8\n" + body);
  write_text(b, "OFF 5 5 8\n" + body);
  write_text(c, "COFF\n# counts\n5 5 0\n" + body);
  require_pyramid(read_surface(a));
  require_pyramid(read_surface(b));
  require_pyramid(read_surface(c));
}

TEST_CASE("STL ASCII: corners welded into shared vertices", "[surface]") {
  TempDir dir;
  const std::string path = dir.file("tet.stl");
  std::string text = "solid tet exported by hand\n";
  for (const Tri& f : kTetFaces) {
    text += "  facet normal 0 0 0\n    outer loop\n";
    for (int v : f)
      text += "      vertex " + std::to_string(kTet[v].x()) + " " + std::to_string(kTet[v].y()) + " " +
              std::to_string(kTet[v].z()) + "\n";
    text += "    endloop\n  endfacet\n";
  }
  text += "endsolid tet\n";
  write_text(path, text);
  const TriMesh m = read_surface(path);
  CHECK(m.vertices.size() == 4);
  CHECK(m.faces.size() == 4);
  CHECK(point_faces(m) == point_faces(kTet, kTetFaces));
}

TEST_CASE("STL binary: detected by size even with a 'solid' header, -0.0 welds with 0.0", "[surface]") {
  TempDir dir;
  const std::string path = dir.file("tet.stl");
  std::vector<unsigned char> bytes;
  const std::string header = "solid but actually binary";
  bytes.insert(bytes.end(), header.begin(), header.end());
  bytes.resize(80, ' ');
  put<std::uint32_t>(bytes, static_cast<std::uint32_t>(kTetFaces.size()));
  bool negative_zero = false;
  for (const Tri& f : kTetFaces) {
    for (int k = 0; k < 3; ++k) put<float>(bytes, 0.0f);  // normal, ignored
    for (int v : f)
      for (int k = 0; k < 3; ++k) {
        float c = static_cast<float>(kTet[v][k]);
        if (c == 0.0f && (negative_zero = !negative_zero)) c = -0.0f;
        put<float>(bytes, c);
      }
    put<std::uint16_t>(bytes, 0);
  }
  REQUIRE(bytes.size() == 84 + 50 * kTetFaces.size());
  write_bytes(path, bytes);
  const TriMesh m = read_surface(path);
  CHECK(m.vertices.size() == 4);
  CHECK(point_faces(m) == point_faces(kTet, kTetFaces));
}

TEST_CASE("PLY ASCII: extra vertex properties, extra element and extra face property skipped", "[surface]") {
  TempDir dir;
  const std::string path = dir.file("pyramid.ply");
  write_text(path,
             "ply\nformat ascii 1.0\ncomment written by hand\n"
             "element vertex 5\nproperty float nx\nproperty float x\nproperty float y\nproperty float z\n"
             "property uchar red\nproperty list uchar float extra\n"
             "element edge 2\nproperty int vertex1\nproperty int vertex2\n"
             "element face 5\nproperty list uchar int vertex_indices\nproperty uchar flags\n"
             "end_header\n"
             "9 0 0 0 255 2 0.5 0.5\n9 1 0 0 255 0\n9 1 1 0 255 1 7\n9 0 1 0 255 0\n9 0.5 0.5 1 255 0\n"
             "0 1\n1 2\n"
             "4 3 2 1 0 1\n3 0 1 4 1\n3 1 2 4 1\n3 2 3 4 1\n3 3 0 4 1\n");
  require_pyramid(read_surface(path));
}

TEST_CASE("PLY binary: double and float coordinates, uchar/int counts, int/uint indices, both byte orders", "[surface]") {
  TempDir dir;
  // Corners of the pyramid's five polygons (base quad first), as written in every file.
  const std::vector<std::vector<int>> polygons = {{3, 2, 1, 0}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};

  SECTION("little endian, double xyz among other properties, uint8 count, int32 'vertex_indices'") {
    const std::string path = dir.file("le.ply");
    const std::string header =
        "ply\r\nformat binary_little_endian 1.0\r\nelement vertex 5\r\nproperty float confidence\r\n"
        "property double x\r\nproperty double y\r\nproperty double z\r\nproperty uchar red\r\n"
        "element face 5\r\nproperty list uchar int vertex_indices\r\nproperty short flags\r\nend_header\r\n";
    std::vector<unsigned char> bytes(header.begin(), header.end());
    for (const Vec3& p : kPyramid) {
      put<float>(bytes, 0.5f);
      for (int k = 0; k < 3; ++k) put<double>(bytes, p[k]);
      put<std::uint8_t>(bytes, 200);
    }
    for (const auto& poly : polygons) {
      put<std::uint8_t>(bytes, static_cast<std::uint8_t>(poly.size()));
      for (int v : poly) put<std::int32_t>(bytes, v);
      put<std::int16_t>(bytes, -1);
    }
    write_bytes(path, bytes);
    require_pyramid(read_surface(path));
  }
  SECTION("little endian, float xyz, int32 count, uint32 'vertex_index', an extra element after the faces") {
    const std::string path = dir.file("le2.ply");
    const std::string header =
        "ply\nformat binary_little_endian 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
        "property float z\nelement face 5\nproperty list int uint vertex_index\n"
        "element material 1\nproperty list uchar uchar name\nend_header\n";
    std::vector<unsigned char> bytes(header.begin(), header.end());
    for (const Vec3& p : kPyramid)
      for (int k = 0; k < 3; ++k) put<float>(bytes, static_cast<float>(p[k]));
    for (const auto& poly : polygons) {
      put<std::int32_t>(bytes, static_cast<std::int32_t>(poly.size()));
      for (int v : poly) put<std::uint32_t>(bytes, static_cast<std::uint32_t>(v));
    }
    put<std::uint8_t>(bytes, 3);
    for (char c : std::string("red")) put<char>(bytes, c);
    write_bytes(path, bytes);
    require_pyramid(read_surface(path));
  }
  SECTION("big endian") {
    const std::string path = dir.file("be.ply");
    const std::string header =
        "ply\nformat binary_big_endian 1.0\nelement vertex 5\nproperty double x\nproperty double y\n"
        "property double z\nelement face 5\nproperty list uchar uint vertex_indices\nend_header\n";
    std::vector<unsigned char> bytes(header.begin(), header.end());
    for (const Vec3& p : kPyramid)
      for (int k = 0; k < 3; ++k) put<double>(bytes, p[k], true);
    for (const auto& poly : polygons) {
      put<std::uint8_t>(bytes, static_cast<std::uint8_t>(poly.size()));
      for (int v : poly) put<std::uint32_t>(bytes, static_cast<std::uint32_t>(v), true);
    }
    write_bytes(path, bytes);
    require_pyramid(read_surface(path));
  }
}

TEST_CASE("Medit .mesh: boundary of the tets, oriented outward whatever the tet's written orientation", "[surface]") {
  TempDir dir;
  const std::string path = dir.file("two_tets.mesh");
  // Tets abcd (positive) and cbde (negative as written: its faces must be turned) share face bcd.
  // Vertex 6 is used by no tet: the surface drops it.
  write_text(path,
             "MeshVersionFormatted 2\n# a comment\nDimension\n3\n"
             "Vertices\n6\n0 0 0 1\n1 0 0 1\n0 1 0 1\n0 0 1 1\n1 1 1 1\n5 5 5 0\n"
             "Edges\n1\n1 2 0\n"
             "Triangles\n1\n1 2 3 7\n"
             "Tetrahedra\n2\n1 2 3 4 0\n3 2 4 5 0\n"
             "Corners\n1\n1\n"
             "End\n");
  const MeditTets tets = read_medit_tet_mesh(path);
  CHECK(tets.vertices.size() == 6);
  CHECK(tets.tets == std::vector<std::array<int, 4>>{{0, 1, 2, 3}, {2, 1, 3, 4}});
  CHECK(tets.triangles == std::vector<Tri>{{0, 1, 2}});

  const TriMesh surface = read_surface(path);
  CHECK(surface.vertices.size() == 5);
  CHECK(surface.faces.size() == 6);  // 8 tet faces minus the shared one, twice
  // Outward faces by hand: abcd's three faces at a, and cbde's three faces at e, each turned so its
  // normal points away from the other corner of its tet.
  const std::vector<Vec3> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  const std::vector<Tri> expected = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 4}, {2, 3, 4}, {3, 1, 4}};
  CHECK(point_faces(surface) == point_faces(v, expected));
  CHECK(surface.signed_volume() == Approx(0.5));  // 1/6 + 1/3
}

TEST_CASE("Medit .mesh without tets: its Triangles are the surface", "[surface]") {
  TempDir dir;
  const std::string path = dir.file("tri.mesh");
  write_text(path,
             "MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n"
             "Triangles\n4\n1 3 2 0\n1 2 4 0\n1 4 3 0\n2 3 4 0\nEnd\n");
  const TriMesh m = read_surface(path);
  CHECK(m.faces == kTetFaces);
  CHECK(m.vertices == kTet);
}

TEST_CASE("Bad surface files: one InputError naming the file per failure class", "[surface]") {
  TempDir dir;
  auto file = [&](const std::string& name, const std::string& text) {
    const std::string path = dir.file(name);
    write_text(path, text);
    return path;
  };
  const std::string tet_off = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

  SECTION("missing file, folder, unknown or no extension") {
    require_rejected(dir.file("missing.obj"), "cannot open");
    require_rejected(file("mesh.xyz", "v 0 0 0\n"), "unsupported extension '.xyz'");
    require_rejected(file("noext", "v 0 0 0\n"), "no file extension");
    std::filesystem::create_directory(dir.file("folder.obj"));
    require_rejected(dir.file("folder.obj"), "is a folder");
  }
  SECTION("empty file and meshes without faces") {
    require_rejected(file("empty.obj", ""), "no faces");
    require_rejected(file("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "no faces");
    require_rejected(file("points.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "no faces");
    require_rejected(file("empty.off", ""), "end of file");
    require_rejected(file("vertices_only.mesh", "MeshVersionFormatted 1\nDimension 3\nVertices\n1\n0 0 0 0\nEnd\n"),
                     "no Tetrahedra or Triangles");
    require_rejected(file("empty.stl", "solid empty\nendsolid empty\n"), "no faces");
    std::vector<unsigned char> zero(80, 0);
    put<std::uint32_t>(zero, 0);
    write_bytes(dir.file("zero.stl"), zero);
    require_rejected(dir.file("zero.stl"), "no faces");
    require_rejected(file("noface.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                        "property float z\nend_header\n0 0 0\n"),
                     "no 'face' element");
    require_rejected(file("zeroface.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                          "property float z\nelement face 0\nproperty list uchar int vertex_indices\n"
                                          "end_header\n0 0 0\n"),
                     "no faces");
  }
  SECTION("truncated files") {
    require_rejected(file("short.off", tet_off.substr(0, 30)), "truncated");
    require_rejected(file("short_faces.off", tet_off.substr(0, tet_off.size() - 8)), "truncated");
    require_rejected(file("short.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2"), "line 4: face with 2 corners");
    require_rejected(file("short.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"),
                     "end of file");
    require_rejected(file("short.mesh", "MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n"),
                     "truncated");
    require_rejected(file("short2.mesh", "MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n"
                                         "0 0 1 0\nTetrahedra\n1\n1 2 3\n"),
                     "end of file");
    const std::string ply_header = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                                   "property float y\nproperty float z\nelement face 1\n"
                                   "property list uchar int vertex_indices\nend_header\n";
    std::vector<unsigned char> ply(ply_header.begin(), ply_header.end());
    for (int i = 0; i < 9; ++i) put<float>(ply, 0.0f);
    put<std::uint8_t>(ply, 3);
    put<std::int32_t>(ply, 0);  // two of the three corners are missing
    write_bytes(dir.file("short.ply"), ply);
    require_rejected(dir.file("short.ply"), "truncated");
    require_rejected(file("header.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"), "end_header");
  }
  SECTION("binary STL whose triangle count does not match its size") {
    std::vector<unsigned char> bytes(80, 0);
    put<std::uint32_t>(bytes, 2);
    bytes.resize(84 + 50 + 10, 0);  // one and a bit triangles for a count of 2
    write_bytes(dir.file("count.stl"), bytes);
    require_rejected(dir.file("count.stl"), "says 2 triangles");
    write_bytes(dir.file("tiny.stl"), std::vector<unsigned char>(20, 1));
    require_rejected(dir.file("tiny.stl"), "too short");
  }
  SECTION("garbage") {
    std::vector<unsigned char> noise;
    for (int i = 0; i < 3000; ++i) noise.push_back(static_cast<unsigned char>((i * 7919 + 13) % 256));
    for (const char* name : {"noise.obj", "noise.off", "noise.ply", "noise.mesh", "noise.stl"}) {
      write_bytes(dir.file(name), noise);
      require_rejected(dir.file(name), "");
    }
    require_rejected(file("text.obj", "hello world\n"), "line 1: unknown OBJ statement 'hello'");
    require_rejected(file("text.off", "hello world\n"), "missing OFF header");
    require_rejected(file("text.ply", "hello\n"), "not a PLY file");
    require_rejected(file("text.mesh", "MeshVersionFormatted 1\nBananas 3\n"), "line 2: unknown section 'Bananas'");
    require_rejected(file("text.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 zero 0\n"),
                     "line 4: expected y coordinate");
    require_rejected(file("nul.obj", std::string("v 0 0 0\nv 1 0\0 0\n", 17)), "line 2: binary data");
    require_rejected(file("word.off", "OFF\n4 4 0\n0 0 0\n1 0 x\n"), "line 4: expected z coordinate, found 'x'");
  }
  SECTION("missing sections") {
    require_rejected(file("novertices.mesh", "MeshVersionFormatted 1\nDimension 3\nTriangles\n0\nEnd\n"),
                     "no Vertices section");
    require_rejected(file("noformat.ply", "ply\nelement vertex 0\nend_header\n"), "no 'format' line");
    require_rejected(file("novertex.ply", "ply\nformat ascii 1.0\nelement face 0\nproperty list uchar int "
                                          "vertex_indices\nend_header\n"),
                     "no 'vertex' element");
    require_rejected(file("noz.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                     "element face 0\nproperty list uchar int vertex_indices\nend_header\n0 0\n"),
                     "no scalar 'z'");
  }
  SECTION("NaN and Inf coordinates") {
    require_rejected(file("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"), "line 2: non-finite coordinate 'nan'");
    require_rejected(file("inf.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 -inf 0\n3 0 1 2\n"), "line 5: non-finite");
    require_rejected(file("huge.obj", "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n"), "line 2:");
    require_rejected(file("nan.mesh", "Dimension 3\nVertices\n3\n0 0 0 0\nNaN 0 0 0\n0 1 0 0\nTriangles\n1\n1 2 3 0\n"),
                     "line 5: non-finite");
    std::vector<unsigned char> stl(80, 0);
    put<std::uint32_t>(stl, 1);
    for (int i = 0; i < 12; ++i) put<float>(stl, i == 7 ? std::numeric_limits<float>::quiet_NaN() : 0.0f);
    put<std::uint16_t>(stl, 0);
    write_bytes(dir.file("nan.stl"), stl);
    require_rejected(dir.file("nan.stl"), "triangle 1 has a non-finite coordinate");
    const std::string header = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\n"
                               "property double y\nproperty double z\nelement face 1\n"
                               "property list uchar int vertex_indices\nend_header\n";
    std::vector<unsigned char> ply(header.begin(), header.end());
    for (int i = 0; i < 9; ++i) put<double>(ply, i == 4 ? std::numeric_limits<double>::infinity() : 0.0);
    put<std::uint8_t>(ply, 3);
    for (int v = 0; v < 3; ++v) put<std::int32_t>(ply, v);
    write_bytes(dir.file("inf.ply"), ply);
    require_rejected(dir.file("inf.ply"), "vertex 2 has a non-finite coordinate");
  }
  SECTION("out-of-range and negative indices") {
    require_rejected(file("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 9\n"), "line 5: vertex index 9 out of range");
    require_rejected(file("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), "line 4: vertex index 0");
    require_rejected(file("relative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n"),
                     "line 4: relative vertex index -4 reaches before the first vertex");
    require_rejected(file("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"), "line 6: vertex index 3 out of range");
    require_rejected(file("negative.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"), "vertex index -1 out of range");
    require_rejected(file("range.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                       "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                       "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n"),
                     "refers to vertex 5, out of range");
    require_rejected(file("negative.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                          "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                          "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"),
                     "refers to vertex -1");
    require_rejected(file("range.mesh", "Dimension 3\nVertices\n3\n0 0 0 0\n1 0 0 0\n0 1 0 0\nTriangles\n1\n1 2 4 0\n"),
                     "line 9: Triangles: vertex index 4 out of range");
    require_rejected(file("zero.mesh", "Dimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\nTetrahedra\n1\n"
                                       "0 1 2 3 0\n"),
                     "Tetrahedra: vertex index 0 out of range");
  }
}

TEST_CASE("Reading the largest developer model gives the counts MANIFEST.md lists", "[surface]") {
  // Its time is measured in bench/ (BM_SurfaceReadBuste), not bounded here: machines are shared.
  const TriMesh m = read_surface(advol::test::mesh_path("buste.obj"));
  CHECK(m.vertices.size() == 17341);
  CHECK(m.faces.size() == 34678);
}
