#include "core/validate/surface_check.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

#include "core/geometry/predicates.h"
#include "core/validate/self_intersections.h"

namespace advol {
namespace {

class DisjointSets {
 public:
  explicit DisjointSets(int n) : parent_(static_cast<size_t>(n)) { std::iota(parent_.begin(), parent_.end(), 0); }
  int find(int x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(int a, int b) { a = find(a); b = find(b); if (a != b) parent_[a] = b; }
 private:
  std::vector<int> parent_;
};

bool repeats_index(const Tri& f) { return f[0] == f[1] || f[1] == f[2] || f[0] == f[2]; }

// One face's use of an undirected edge.
struct EdgeUse {
  std::uint64_t key;  // (min vertex << 32) | max vertex
  int face;
  bool forward;       // traversed from the smaller to the larger vertex
};

// Edges: counts, orientation agreement, components and lengths, from the sorted edge uses.
void analyse_edges(const TriMesh& mesh, const std::vector<char>& in_range, SurfaceReport& r) {
  std::vector<EdgeUse> uses;
  uses.reserve(3 * mesh.faces.size());
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    if (!in_range[f]) continue;
    const Tri& t = mesh.faces[f];
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (a == b) continue;
      const std::uint64_t lo = static_cast<std::uint32_t>(std::min(a, b)), hi = static_cast<std::uint32_t>(std::max(a, b));
      uses.push_back({lo << 32 | hi, static_cast<int>(f), a < b});
    }
  }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return x.key != y.key ? x.key < y.key : x.face < y.face;
  });

  DisjointSets components(static_cast<int>(mesh.faces.size()));
  double length_sum = 0;
  r.edge_length_min = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < uses.size();) {
    size_t j = i + 1;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    const size_t n = j - i;
    ++r.edges;
    if (n == 1) ++r.boundary_edges;
    if (n > 2) ++r.nonmanifold_edges;
    if (n == 2 && uses[i].forward == uses[i + 1].forward) ++r.misoriented_edges;
    for (size_t k = i + 1; k < j; ++k) components.unite(uses[i].face, uses[k].face);
    const double length = (mesh.vertices[uses[i].key >> 32] - mesh.vertices[uses[i].key & 0xffffffffu]).norm();
    length_sum += length;
    r.edge_length_min = std::min(r.edge_length_min, length);
    r.edge_length_max = std::max(r.edge_length_max, length);
    i = j;
  }
  if (r.edges == 0) r.edge_length_min = 0;
  r.edge_length_mean = r.edges ? length_sum / r.edges : 0.0;
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    if (in_range[f] && components.find(static_cast<int>(f)) == static_cast<int>(f)) ++r.components;
}

// A vertex is manifold when the link edges of its faces (the edge opposite it in each face) form
// one connected chain: one fan. Faces with a repeated index have no proper link edge and are skipped.
int count_nonmanifold_vertices(const TriMesh& mesh, const std::vector<char>& in_range) {
  const int nv = static_cast<int>(mesh.vertices.size());
  std::vector<int> start(static_cast<size_t>(nv) + 1, 0);
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    if (in_range[f] && !repeats_index(mesh.faces[f]))
      for (int v : mesh.faces[f]) ++start[v + 1];
  for (int v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<int> incident(static_cast<size_t>(start[nv]));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    if (in_range[f] && !repeats_index(mesh.faces[f]))
      for (int v : mesh.faces[f]) incident[fill[v]++] = static_cast<int>(f);

  int bad = 0;
  std::vector<int> ends, parent;
  auto root = [&](int x) { while (parent[x] != x) x = parent[x] = parent[parent[x]]; return x; };
  for (int v = 0; v < nv; ++v) {
    if (start[v + 1] - start[v] < 2) continue;  // zero or one face: a single fan
    ends.clear();
    for (int i = start[v]; i < start[v + 1]; ++i) {
      const Tri& t = mesh.faces[incident[i]];
      const int j = t[0] == v ? 0 : t[1] == v ? 1 : 2;
      ends.push_back(t[(j + 1) % 3]);
      ends.push_back(t[(j + 2) % 3]);
    }
    std::vector<int> link = ends;
    std::sort(link.begin(), link.end());
    link.erase(std::unique(link.begin(), link.end()), link.end());
    parent.resize(link.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto local = [&](int x) { return static_cast<int>(std::lower_bound(link.begin(), link.end(), x) - link.begin()); };
    int pieces = static_cast<int>(link.size());
    for (size_t e = 0; e < ends.size(); e += 2) {
      const int a = root(local(ends[e])), b = root(local(ends[e + 1]));
      if (a != b) { parent[a] = b; --pieces; }
    }
    if (pieces > 1) ++bad;
  }
  return bad;
}

// The shared checker's area test: 2*area <= 1e-12 * longest_edge^2, plus exact collinearity.
bool degenerate_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  if (collinear(a, b, c)) return true;
  const double twice_area = (b - a).cross(c - a).norm();
  const double longest2 = std::max({(b - a).squaredNorm(), (c - a).squaredNorm(), (c - b).squaredNorm()});
  return longest2 == 0.0 || twice_area <= 1e-12 * longest2;
}

std::string format_genus(double g) {
  if (g == std::floor(g)) return std::to_string(static_cast<long long>(g));
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", g);
  return buffer;
}

void give_verdict(SurfaceReport& r, const SurfaceCheckOptions& options) {
  auto reason = [&](bool bad, const std::string& text) { if (bad) r.reasons.push_back(text); };
  reason(r.invalid_faces > 0, std::to_string(r.invalid_faces) + " faces with out-of-range vertex indices");
  reason(r.nonfinite_vertices > 0, std::to_string(r.nonfinite_vertices) + " vertices with non-finite coordinates");
  reason(r.boundary_edges > 0, "open (" + std::to_string(r.boundary_edges) + " boundary edges)");
  reason(r.nonmanifold_edges > 0, std::to_string(r.nonmanifold_edges) + " non-manifold edges");
  reason(r.nonmanifold_vertices > 0, std::to_string(r.nonmanifold_vertices) + " non-manifold vertices");
  reason(r.misoriented_edges > 0, std::to_string(r.misoriented_edges) + " misoriented edges");
  reason(r.components != 1, std::to_string(r.components) + " components");
  reason(r.genus && *r.genus != 0, "genus " + (r.genus ? format_genus(*r.genus) : std::string()));
  reason(r.degenerate_faces > 0, std::to_string(r.degenerate_faces) + " degenerate faces");
  reason(r.outward && !*r.outward, kInsideOutReason);
  reason(r.self_intersecting_pairs > 0, "self-intersecting (" + std::to_string(r.self_intersecting_pairs) + " pairs)");
  // Distinct referenced vertices at one position always make the surface touch itself there (or
  // make a face degenerate), which the tests above reject; on their own they are only a warning.
  if (r.duplicate_vertices > 0)
    r.warnings.push_back(std::to_string(r.duplicate_vertices) + " duplicate vertices (exactly equal coordinates)");
  if (r.unreferenced_vertices > 0)
    r.warnings.push_back(std::to_string(r.unreferenced_vertices) + " unreferenced vertices");
  if (!options.self_intersections) r.warnings.push_back("self-intersection not tested");
  r.valid = r.reasons.empty();
}

}  // namespace

SurfaceReport check_surface(const TriMesh& mesh, const SurfaceCheckOptions& options) {
  SurfaceReport r;
  const auto& vertices = mesh.vertices;
  const auto& faces = mesh.faces;
  const long long nv = static_cast<long long>(vertices.size());
  r.vertices = static_cast<int>(nv);

  std::vector<char> in_range(faces.size(), 1), used(vertices.size(), 0);
  for (size_t f = 0; f < faces.size(); ++f) {
    for (int v : faces[f]) if (v < 0 || v >= nv) in_range[f] = 0;
    if (!in_range[f]) { ++r.invalid_faces; continue; }
    for (int v : faces[f]) used[v] = 1;
  }
  r.faces = static_cast<int>(faces.size()) - r.invalid_faces;

  std::vector<int> referenced;
  Box3 box;
  for (int v = 0; v < nv; ++v) {
    if (!used[v]) continue;
    if (!vertices[v].allFinite()) { ++r.nonfinite_vertices; continue; }
    referenced.push_back(v);
    box.extend(vertices[v]);
  }
  r.referenced_vertices = static_cast<int>(referenced.size()) + r.nonfinite_vertices;
  r.unreferenced_vertices = r.vertices - r.referenced_vertices;
  r.bbox_diagonal = box.diagonal();
  std::sort(referenced.begin(), referenced.end(), [&](int a, int b) {
    const Vec3 &p = vertices[a], &q = vertices[b];
    return std::lexicographical_compare(p.data(), p.data() + 3, q.data(), q.data() + 3);
  });
  for (size_t i = 1; i < referenced.size(); ++i)
    if (vertices[referenced[i]] == vertices[referenced[i - 1]]) ++r.duplicate_vertices;

  analyse_edges(mesh, in_range, r);
  r.nonmanifold_vertices = count_nonmanifold_vertices(mesh, in_range);

  // Faces whose corners are all finite take part in the geometric tests.
  std::vector<char> geometric(faces.size(), 0);
  double six_volume = 0;
  for (size_t f = 0; f < faces.size(); ++f) {
    if (!in_range[f]) continue;
    const Tri& t = faces[f];
    if (repeats_index(t)) { ++r.degenerate_index; continue; }
    const Vec3 &a = vertices[t[0]], &b = vertices[t[1]], &c = vertices[t[2]];
    if (!a.allFinite() || !b.allFinite() || !c.allFinite()) continue;
    geometric[f] = 1;
    if (degenerate_area(a, b, c)) ++r.degenerate_area;
    six_volume += a.dot(b.cross(c));
  }
  r.degenerate_faces = r.degenerate_index + r.degenerate_area;
  r.signed_volume = six_volume / 6.0;

  r.edge_manifold = r.nonmanifold_edges == 0;
  r.closed = r.boundary_edges == 0 && r.edge_manifold;
  r.vertex_manifold = r.nonmanifold_vertices == 0;
  r.oriented = r.misoriented_edges == 0;
  r.euler_characteristic = static_cast<long>(r.referenced_vertices) - r.edges + r.faces;
  if (r.closed && r.vertex_manifold) r.genus = (2.0 * r.components - static_cast<double>(r.euler_characteristic)) / 2.0;
  if (r.closed && r.oriented && r.faces > 0) r.outward = six_volume > 0;

  if (options.self_intersections) {
    const SelfIntersections si = find_self_intersections(vertices, faces, geometric, options.pair_sample_size);
    r.self_intersections_tested = true;
    r.self_intersecting_pairs = si.pairs;
    r.intersecting_pairs_sample = si.sample;
  }
  give_verdict(r, options);
  return r;
}

}  // namespace advol
