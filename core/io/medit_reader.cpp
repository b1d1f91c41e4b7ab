#include "core/io/medit_reader.h"

#include <algorithm>
#include <climits>

#include "core/geometry/predicates.h"
#include "core/io/read_common.h"
#include "core/mesh/tet_mesh.h"

namespace advol {
namespace {

// Sections this reader does not need, with the number of tokens in one entry.
struct SkippedSection {
  const char* name;
  int tokens;
};
constexpr SkippedSection kSkipped[] = {
    {"Edges", 3},          {"Quadrilaterals", 5},       {"Hexahedra", 9},          {"Prisms", 7},
    {"Pyramids", 6},       {"Corners", 1},              {"RequiredVertices", 1},   {"Ridges", 1},
    {"RequiredEdges", 1},  {"RequiredTriangles", 1},    {"RequiredQuadrilaterals", 1},
    {"Normals", 3},        {"Tangents", 3},             {"NormalAtVertices", 2},   {"TangentAtVertices", 2},
    {"NormalAtTriangleVertices", 3},                    {"NormalAtQuadrilateralVertices", 3},
    {"TangentAtEdges", 3}, {"VertexOnGeometricVertex", 2}, {"VertexOnGeometricEdge", 3},
    {"EdgeOnGeometricEdge", 2}, {"TriangleOnGeometricTriangle", 2}, {"SubDomainFromMesh", 4}};

// Reads one 1-based vertex index and returns it 0-based, checked against the vertices read so far.
int vertex_index(TextCursor& in, long long nv, const char* section) {
  const long long i = in.integer("vertex index");
  if (i < 1 || i > nv)
    in.fail(std::string(section) + ": vertex index " + std::to_string(i) + " out of range (" +
            (nv == 0 ? std::string("no Vertices section before it") : "the file has " + std::to_string(nv) + " vertices") +
            ", indexed from 1)");
  return static_cast<int>(i - 1);
}

void check_entries_left(TextCursor& in, long long done, long long total, const char* section) {
  if (!in.more())
    in.fail("file ends after " + std::to_string(done) + " of " + std::to_string(total) + " " + section + " (truncated?)");
}

}  // namespace

MeditTets read_medit_tet_mesh(const std::string& path) {
  return read_medit_tet_mesh_from_bytes(path, read_whole_file(path));
}

MeditTets read_medit_tet_mesh_from_bytes(const std::string& path, const std::string& data) {
  TextCursor in(path, data);
  MeditTets mesh;
  bool have_vertices = false;
  while (in.more()) {
    const std::string_view key = in.token("a section keyword");
    if (iequals(key, "End")) break;
    if (iequals(key, "MeshVersionFormatted")) {
      in.integer("mesh version");
    } else if (iequals(key, "Dimension")) {
      const long long d = in.integer("dimension");
      if (d != 3) in.fail("only 3D meshes are supported (Dimension " + std::to_string(d) + ")");
    } else if (iequals(key, "Vertices")) {
      if (have_vertices) in.fail("second Vertices section");
      const long long n = in.count("vertex count");
      mesh.vertices.reserve(static_cast<size_t>(n));
      for (long long i = 0; i < n; ++i) {
        check_entries_left(in, i, n, "vertices");
        const double x = in.number("x coordinate");
        const double y = in.number("y coordinate");
        const double z = in.number("z coordinate");
        in.integer("vertex reference");
        mesh.vertices.emplace_back(x, y, z);
      }
      have_vertices = true;
    } else if (iequals(key, "Triangles")) {
      const long long n = in.count("triangle count");
      const long long nv = static_cast<long long>(mesh.vertices.size());
      mesh.triangles.reserve(mesh.triangles.size() + static_cast<size_t>(n));
      for (long long i = 0; i < n; ++i) {
        check_entries_left(in, i, n, "triangles");
        Tri t;
        for (int& v : t) v = vertex_index(in, nv, "Triangles");
        in.integer("triangle reference");
        mesh.triangles.push_back(t);
      }
    } else if (iequals(key, "Tetrahedra")) {
      const long long n = in.count("tetrahedron count");
      const long long nv = static_cast<long long>(mesh.vertices.size());
      mesh.tets.reserve(mesh.tets.size() + static_cast<size_t>(n));
      for (long long i = 0; i < n; ++i) {
        check_entries_left(in, i, n, "tetrahedra");
        std::array<int, 4> t;
        for (int& v : t) v = vertex_index(in, nv, "Tetrahedra");
        in.integer("tetrahedron reference");
        mesh.tets.push_back(t);
      }
    } else if (iequals(key, "Identifier") || iequals(key, "Geometry")) {
      in.token("a name");
    } else {
      const SkippedSection* section = nullptr;
      for (const auto& s : kSkipped)
        if (iequals(key, s.name)) section = &s;
      if (!section) in.fail("unknown section " + quoted(key));
      const long long n = in.count("entry count");
      for (long long i = 0; i < n; ++i) {
        check_entries_left(in, i, n, section->name);
        for (int k = 0; k < section->tokens; ++k) in.token("a section entry");
      }
    }
  }
  if (!have_vertices) throw file_error(path, "no Vertices section");
  return mesh;
}

TriMesh tet_boundary(const std::vector<Vec3>& vertices, const std::vector<std::array<int, 4>>& tets) {
  // Every tet face keyed by its sorted corners; a key seen once is a boundary face.
  struct Face {
    std::array<int, 3> key;
    long long slot;  // 4 * tet + local face
  };
  std::vector<Face> all;
  all.reserve(4 * tets.size());
  for (size_t t = 0; t < tets.size(); ++t)
    for (int l = 0; l < 4; ++l) {
      std::array<int, 3> k = {tets[t][kTetFace[l][0]], tets[t][kTetFace[l][1]], tets[t][kTetFace[l][2]]};
      std::sort(k.begin(), k.end());
      all.push_back({k, static_cast<long long>(4 * t + l)});
    }
  std::sort(all.begin(), all.end(), [](const Face& a, const Face& b) { return a.key != b.key ? a.key < b.key : a.slot < b.slot; });
  std::vector<long long> once;
  for (size_t i = 0; i < all.size();) {
    size_t j = i + 1;
    while (j < all.size() && all[j].key == all[i].key) ++j;
    if (j == i + 1) once.push_back(all[i].slot);
    i = j;
  }
  std::sort(once.begin(), once.end());

  TriMesh surface;
  std::vector<int> new_index(vertices.size(), -1);
  std::vector<Tri> faces;
  faces.reserve(once.size());
  for (long long slot : once) {
    const auto& t = tets[static_cast<size_t>(slot / 4)];
    const int l = static_cast<int>(slot % 4);
    Tri f = {t[kTetFace[l][0]], t[kTetFace[l][1]], t[kTetFace[l][2]]};
    // kTetFace faces point out of a positively oriented tet; a negative tet's faces point in.
    if (orient3d(vertices[t[0]], vertices[t[1]], vertices[t[2]], vertices[t[3]]) < 0) std::swap(f[1], f[2]);
    for (int v : f) new_index[v] = 0;
    faces.push_back(f);
  }
  for (size_t v = 0; v < vertices.size(); ++v)
    if (new_index[v] == 0) {
      new_index[v] = static_cast<int>(surface.vertices.size());
      surface.vertices.push_back(vertices[v]);
    }
  for (Tri& f : faces)
    for (int& v : f) v = new_index[v];
  surface.faces = std::move(faces);
  return surface;
}

TriMesh read_medit_surface(const std::string& path) {
  return read_medit_surface_from_bytes(path, read_whole_file(path));
}

TriMesh read_medit_surface_from_bytes(const std::string& path, const std::string& bytes) {
  MeditTets mesh = read_medit_tet_mesh_from_bytes(path, bytes);
  TriMesh surface;
  if (!mesh.tets.empty()) {
    surface = tet_boundary(mesh.vertices, mesh.tets);
    if (surface.faces.empty()) throw file_error(path, "the tetrahedra have no boundary faces (every face is shared)");
  } else if (!mesh.triangles.empty()) {
    surface.vertices = std::move(mesh.vertices);
    surface.faces = std::move(mesh.triangles);
  } else {
    throw file_error(path, "no Tetrahedra or Triangles section (no faces)");
  }
  check_read_surface(path, surface);
  return surface;
}

}  // namespace advol
