#include "core/ops/red_subdivision.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry/predicates.h"
#include "core/quality/tet_quality.h"

namespace advol {
namespace {

std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return static_cast<std::uint64_t>(a) << 32 | static_cast<std::uint32_t>(b);
}

// The midpoints of a tet's edges, by the tet's local vertices: mid[i][j] for i != j.
struct Midpoints {
  int mid[4][4];
};

// Orients (a, b, c, d) positively by the exact sign; false if it is flat.
bool orient_positively(const std::vector<Vec3>& p, Tet& t) {
  const int s = orient3d(p[t[0]], p[t[1]], p[t[2]], p[t[3]]);
  if (s == 0) return false;
  if (s < 0) std::swap(t[2], t[3]);
  return true;
}

double worst_sj(const std::vector<Vec3>& p, const Tet* tets, int n) {
  double worst = 1e300;
  for (int k = 0; k < n; ++k)
    worst = std::min(worst, tet_scaled_jacobian(p[tets[k][0]], p[tets[k][1]], p[tets[k][2]], p[tets[k][3]]));
  return worst;
}

// The 8 children of tet v (local midpoints m), positively oriented; false if one is flat.
bool children_of(const Tet& v, const Midpoints& m, const std::vector<Vec3>& p, Tet out[8]) {
  const auto& M = m.mid;
  // Corner tets: the parent scaled by 1/2 about each vertex keeps its orientation.
  out[0] = {v[0], M[0][1], M[0][2], M[0][3]};
  out[1] = {M[0][1], v[1], M[1][2], M[1][3]};
  out[2] = {M[0][2], M[1][2], v[2], M[2][3]};
  out[3] = {M[0][3], M[1][3], M[2][3], v[3]};
  // The octahedron's three diagonals join midpoints of opposite edges; around each, the other four
  // midpoints form a cycle (consecutive ones share a parent vertex).
  const int diagonal[3][2] = {{M[0][1], M[2][3]}, {M[0][2], M[1][3]}, {M[0][3], M[1][2]}};
  const int ring[3][4] = {{M[0][2], M[0][3], M[1][3], M[1][2]},
                          {M[0][1], M[0][3], M[2][3], M[1][2]},
                          {M[0][1], M[0][2], M[2][3], M[1][3]}};
  Tet best[4];
  double best_quality = -1e300;
  for (int k = 0; k < 3; ++k) {
    Tet inner[4];
    bool ok = true;
    for (int i = 0; i < 4 && ok; ++i) {
      inner[i] = {diagonal[k][0], diagonal[k][1], ring[k][i], ring[k][(i + 1) % 4]};
      ok = orient_positively(p, inner[i]);
    }
    if (!ok) continue;
    const double q = worst_sj(p, inner, 4);
    if (q > best_quality) {
      best_quality = q;
      std::copy(inner, inner + 4, best);
    }
  }
  if (best_quality == -1e300) return false;
  std::copy(best, best + 4, out + 4);
  for (int i = 0; i < 4; ++i)
    if (orient3d(p[out[i][0]], p[out[i][1]], p[out[i][2]], p[out[i][3]]) <= 0) return false;
  return true;
}

}  // namespace

RedSubdivisionStats red_subdivide_all(TetMesh& mesh) {
  RedSubdivisionStats stats;
  const int n = mesh.num_vertices();
  const std::vector<int> live = mesh.live_tets();
  // Every edge once, sorted: the midpoint of edges[k] becomes vertex n + k.
  std::vector<std::uint64_t> edges;
  edges.reserve(6 * live.size());
  for (int t : live)
    for (const auto& e : kTetEdge) edges.push_back(edge_key(mesh.tets[t][e[0]], mesh.tets[t][e[1]]));
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  auto ends = [](std::uint64_t key) { return std::pair<int, int>(static_cast<int>(key >> 32), static_cast<int>(key & 0xffffffffu)); };

  std::vector<Vec3> positions = mesh.positions;
  positions.reserve(n + edges.size());
  for (std::uint64_t key : edges) {
    const auto [a, b] = ends(key);
    positions.push_back(0.5 * (mesh.positions[a] + mesh.positions[b]));
  }
  std::vector<Tet> children(8 * live.size());
  for (size_t k = 0; k < live.size(); ++k) {
    const Tet& v = mesh.tets[live[k]];
    Midpoints m;
    for (const auto& e : kTetEdge) {
      const int id = n + static_cast<int>(std::lower_bound(edges.begin(), edges.end(), edge_key(v[e[0]], v[e[1]])) - edges.begin());
      m.mid[e[0]][e[1]] = m.mid[e[1]][e[0]] = id;
    }
    if (!children_of(v, m, positions, &children[8 * k])) return stats;
  }

  // Commit: positions and vertex attributes, then tets, their attributes and adjacency.
  const std::map<std::string, std::vector<double>> old_tet_values = mesh.tet_attributes.all();
  mesh.positions = std::move(positions);
  mesh.vertex_tet.resize(mesh.positions.size());
  mesh.vertex_attributes.resize(mesh.positions.size());
  for (const auto& entry : mesh.vertex_attributes.all()) {
    std::vector<double>& values = mesh.vertex_attributes.get_or_add(entry.first);
    for (size_t k = 0; k < edges.size(); ++k) {
      const auto [a, b] = ends(edges[k]);
      values[n + k] = 0.5 * (values[a] + values[b]);
    }
  }
  mesh.tets = std::move(children);
  mesh.neighbours.assign(mesh.tets.size(), Tet{kNoTet, kNoTet, kNoTet, kNoTet});
  mesh.tet_alive.assign(mesh.tets.size(), 1);
  mesh.tet_attributes.resize(mesh.tets.size());
  for (const auto& [name, old_values] : old_tet_values) {
    std::vector<double>& values = mesh.tet_attributes.get_or_add(name);
    for (size_t k = 0; k < live.size(); ++k) std::fill_n(values.begin() + 8 * k, 8, old_values[live[k]]);
  }
  mesh.rebuild_adjacency();
  stats.applied = true;
  stats.new_vertices = static_cast<long long>(edges.size());
  stats.new_tets = static_cast<long long>(mesh.tets.size());
  return stats;
}

}  // namespace advol
