#include "core/ops/local_topology.h"

#include <algorithm>

#include "core/geometry/predicates.h"

namespace advol {
namespace {

// Parity of the sequence as a permutation of 0..3: true if even.
bool is_even(const std::array<int, 4>& p) {
  int inversions = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) inversions += p[i] > p[j];
  return inversions % 2 == 0;
}

}  // namespace

double mean_star_edge_length(const TetMesh& mesh, const std::vector<int>& star, int v) {
  double sum = 0;
  int n = 0;
  for (int t : star)
    for (int u : mesh.tets[t])
      if (u != v) { sum += (mesh.positions[u] - mesh.positions[v]).norm(); ++n; }
  return n ? sum / n : 0.0;
}

bool valid_vertex(const TetMesh& mesh, int v) { return v >= 0 && v < mesh.num_vertices(); }

bool edge_exists(const TetMesh& mesh, int a, int b) {
  for (int t : mesh.vertex_star(a))
    if (mesh.local_index(t, b) >= 0) return true;
  return false;
}

bool face_exists(const TetMesh& mesh, int a, int b, int c) {
  for (int t : mesh.vertex_star(a))
    if (mesh.local_index(t, b) >= 0 && mesh.local_index(t, c) >= 0) return true;
  return false;
}

void walk_edge_ring(const TetMesh& mesh, int t, int a, int b, int limit, EdgeRing& r) {
  r.ok = r.closed = false;
  r.tets.clear();
  r.ring.clear();
  int current = t;
  while (true) {
    // The directed link edge from -> to with (a, b, from, to) keeping the tet's orientation, as in
    // edge_ring; the next tet is across the face (a, b, to), opposite `from`.
    const int ia = mesh.local_index(current, a), ib = mesh.local_index(current, b);
    int rest[2], n = 0;
    for (int i = 0; i < 4; ++i) if (i != ia && i != ib) rest[n++] = i;
    if (!is_even({ia, ib, rest[0], rest[1]})) std::swap(rest[0], rest[1]);
    r.tets.push_back(current);
    r.ring.push_back(mesh.tets[current][rest[0]]);
    if (static_cast<int>(r.tets.size()) > limit) return;
    const int next = mesh.neighbours[current][rest[0]];
    if (next == kNoTet) return;
    if (next == t) break;
    current = next;
  }
  r.ok = r.closed = true;
}

EdgeRing edge_ring(const TetMesh& mesh, int a, int b) {
  EdgeRing r;
  if (!valid_vertex(mesh, a) || !valid_vertex(mesh, b) || a == b) return r;
  const std::vector<int> shell = mesh.edge_shell(a, b);
  if (shell.empty()) return r;
  // Directed link edge x -> y of every tet, so that (a, b, x, y) keeps the tet's orientation.
  std::vector<int> from(shell.size()), to(shell.size());
  for (size_t k = 0; k < shell.size(); ++k) {
    const int t = shell[k];
    const int ia = mesh.local_index(t, a), ib = mesh.local_index(t, b);
    int rest[2], n = 0;
    for (int i = 0; i < 4; ++i) if (i != ia && i != ib) rest[n++] = i;
    if (!is_even({ia, ib, rest[0], rest[1]})) std::swap(rest[0], rest[1]);
    from[k] = mesh.tets[t][rest[0]];
    to[k] = mesh.tets[t][rest[1]];
  }
  auto count = [](const std::vector<int>& v, int x) { return std::count(v.begin(), v.end(), x); };
  // A manifold fan: every link vertex starts at most one link edge and ends at most one.
  int start_k = 0, open_starts = 0;
  for (size_t k = 0; k < shell.size(); ++k) {
    if (count(from, from[k]) != 1 || count(to, to[k]) != 1) return r;
    if (count(to, from[k]) == 0) { start_k = static_cast<int>(k); ++open_starts; }
  }
  if (open_starts > 1) return r;
  r.closed = open_starts == 0;
  std::vector<char> used(shell.size(), 0);
  int k = start_k;
  for (size_t step = 0; step < shell.size(); ++step) {
    if (k < 0 || used[k]) return r;
    used[k] = 1;
    r.tets.push_back(shell[k]);
    r.ring.push_back(from[k]);
    const int next_vertex = to[k];
    k = -1;
    for (size_t j = 0; j < shell.size(); ++j) if (from[j] == next_vertex) k = static_cast<int>(j);
    if (step + 1 == shell.size()) {
      if (r.closed && next_vertex != r.ring.front()) return r;  // two separate cycles
      if (!r.closed) r.ring.push_back(next_vertex);
    }
  }
  r.ok = true;
  return r;
}

bool all_positive(const TetMesh& mesh, const std::vector<Tet>& tets, int extra_id,
                  const Vec3* extra_position) {
  auto pos = [&](int v) -> const Vec3& {
    return v == extra_id ? *extra_position : mesh.positions[v];
  };
  for (const Tet& t : tets)
    if (orient3d(pos(t[0]), pos(t[1]), pos(t[2]), pos(t[3])) <= 0) return false;
  return true;
}

std::vector<int> replace_keeping_attributes(TetMesh& mesh, const std::vector<int>& old_tets,
                                            const std::vector<Tet>& new_tets,
                                            const std::vector<int>& parent) {
  // Snapshot the parents' values: replace_tets reuses their slots for the first new tets.
  const auto& arrays = mesh.tet_attributes.all();
  std::vector<std::vector<double>> saved;
  saved.reserve(arrays.size());
  for (const auto& [name, values] : arrays) {
    std::vector<double> v(old_tets.size());
    for (size_t k = 0; k < old_tets.size(); ++k) v[k] = values[old_tets[k]];
    saved.push_back(std::move(v));
  }
  std::vector<int> slots = mesh.replace_tets(old_tets, new_tets);
  size_t i = 0;
  for (const auto& entry : arrays) {
    std::vector<double>& values = mesh.tet_attributes.get_or_add(entry.first);
    for (size_t k = 0; k < slots.size(); ++k) values[slots[k]] = saved[i][parent[k]];
    ++i;
  }
  return slots;
}

}  // namespace advol
