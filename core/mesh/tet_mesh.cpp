#include "core/mesh/tet_mesh.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <unordered_map>

#include "core/geometry/predicates.h"

namespace advol {
namespace {

using FaceKey = std::array<int, 3>;

FaceKey sorted_key(std::array<int, 3> f) {
  std::sort(f.begin(), f.end());
  return f;
}

}  // namespace

void InvariantReport::fail(std::string what) {
  ok = false;
  if (problems.size() < 20) problems.push_back(std::move(what));
}

int TetMesh::num_live_tets() const {
  return static_cast<int>(std::count(tet_alive.begin(), tet_alive.end(), 1));
}

std::vector<int> TetMesh::live_tets() const {
  std::vector<int> live;
  live.reserve(tets.size());
  for (int t = 0; t < tet_slots(); ++t)
    if (alive(t)) live.push_back(t);
  return live;
}

int TetMesh::add_vertex(const Vec3& p) {
  positions.push_back(p);
  vertex_tet.push_back(kNoTet);
  vertex_attributes.resize(positions.size());
  return num_vertices() - 1;
}

int TetMesh::add_tet(const Tet& t) {
  tets.push_back(t);
  neighbours.push_back({kNoTet, kNoTet, kNoTet, kNoTet});
  tet_alive.push_back(1);
  tet_attributes.resize(tets.size());
  const int id = tet_slots() - 1;
  for (int v : t) vertex_tet[v] = id;
  return id;
}

void TetMesh::rebuild_adjacency() {
  // Sort all faces by their vertex set; equal neighbours in the order are glued.
  struct Entry { FaceKey key; int tet; int local; };
  std::vector<Entry> faces;
  faces.reserve(tets.size() * 4);
  std::fill(vertex_tet.begin(), vertex_tet.end(), kNoTet);
  for (int t = 0; t < tet_slots(); ++t) {
    neighbours[t] = {kNoTet, kNoTet, kNoTet, kNoTet};
    if (!alive(t)) continue;
    for (int i = 0; i < 4; ++i) faces.push_back({sorted_key(face_vertices(t, i)), t, i});
    for (int v : tets[t]) vertex_tet[v] = t;
  }
  std::sort(faces.begin(), faces.end(), [](const Entry& a, const Entry& b) {
    return a.key != b.key ? a.key < b.key : a.tet < b.tet;
  });
  for (size_t i = 0; i + 1 < faces.size(); ++i) {
    if (faces[i].key != faces[i + 1].key) continue;
    neighbours[faces[i].tet][faces[i].local] = faces[i + 1].tet;
    neighbours[faces[i + 1].tet][faces[i + 1].local] = faces[i].tet;
    ++i;  // a third copy of the face (non-manifold) is left unglued and caught by check_invariants
  }
}

std::vector<int> TetMesh::replace_tets(const std::vector<int>& old_tets,
                                       const std::vector<Tet>& new_tets) {
  // Outer faces of the cavity: key -> (outside tet, its local face index) or (kNoTet, -1).
  struct Outer { FaceKey key; int tet; int local; bool used; };
  std::vector<Outer> outer;
  auto in_old = [&](int t) { return std::find(old_tets.begin(), old_tets.end(), t) != old_tets.end(); };
  for (int t : old_tets) {
    for (int i = 0; i < 4; ++i) {
      const int n = neighbours[t][i];
      if (n != kNoTet && in_old(n)) continue;
      int back = -1;
      if (n != kNoTet)
        for (int j = 0; j < 4; ++j) if (neighbours[n][j] == t) back = j;
      outer.push_back({sorted_key(face_vertices(t, i)), n, back, false});
    }
  }
  std::vector<int> removed_vertices;
  for (int t : old_tets) {
    tet_alive[t] = 0;
    for (int v : tets[t]) removed_vertices.push_back(v);
  }
  // Place the new tets: reuse old slots first, then append.
  std::vector<int> slots;
  slots.reserve(new_tets.size());
  for (size_t k = 0; k < new_tets.size(); ++k) {
    int s;
    if (k < old_tets.size()) {
      s = old_tets[k];
      tets[s] = new_tets[k];
      tet_alive[s] = 1;
    } else {
      s = add_tet(new_tets[k]);
    }
    neighbours[s] = {kNoTet, kNoTet, kNoTet, kNoTet};
    slots.push_back(s);
  }
  // Glue faces among the new tets, then to the outside.
  std::vector<std::array<FaceKey, 4>> keys(slots.size());
  for (size_t a = 0; a < slots.size(); ++a)
    for (int i = 0; i < 4; ++i) keys[a][i] = sorted_key(face_vertices(slots[a], i));
  for (size_t a = 0; a < slots.size(); ++a) {
    for (int i = 0; i < 4; ++i) {
      if (neighbours[slots[a]][i] != kNoTet) continue;
      bool glued = false;
      for (size_t b = a + 1; b < slots.size() && !glued; ++b)
        for (int j = 0; j < 4 && !glued; ++j)
          if (keys[a][i] == keys[b][j]) {
            neighbours[slots[a]][i] = slots[b];
            neighbours[slots[b]][j] = slots[a];
            glued = true;
          }
      if (glued) continue;
      for (auto& o : outer) {
        if (o.used || o.key != keys[a][i]) continue;
        o.used = true;
        glued = true;
        neighbours[slots[a]][i] = o.tet;
        if (o.tet != kNoTet) neighbours[o.tet][o.local] = slots[a];
        break;
      }
      // Unmatched: a new boundary face (boundary faces of the cavity may be re-triangulated, as by a
      // split of a boundary edge or a 2-2 flip). It stays kNoTet.
    }
  }
  // Faces shared with the rest of the mesh must be matched exactly, or the mesh would not conform.
  for (const auto& o : outer)
    if (!o.used && o.tet != kNoTet) throw std::logic_error("replace_tets: the new tets leave an interior cavity face uncovered");
  for (int v : removed_vertices) vertex_tet[v] = kNoTet;
  for (size_t a = 0; a < slots.size(); ++a)
    for (int v : tets[slots[a]]) vertex_tet[v] = slots[a];
  return slots;
}

int TetMesh::local_index(int t, int v) const {
  for (int i = 0; i < 4; ++i) if (tets[t][i] == v) return i;
  return -1;
}

std::vector<BoundaryFace> TetMesh::boundary_faces() const {
  std::vector<BoundaryFace> out;
  for (int t = 0; t < tet_slots(); ++t) {
    if (!alive(t)) continue;
    for (int i = 0; i < 4; ++i) if (neighbours[t][i] == kNoTet) out.push_back({t, i});
  }
  return out;
}

std::vector<char> TetMesh::boundary_vertex_flags() const {
  std::vector<char> flags(num_vertices(), 0);
  for (const BoundaryFace& f : boundary_faces())
    for (int u : face_vertices(f.tet, f.local)) flags[u] = 1;
  return flags;
}

std::vector<int> TetMesh::vertex_star(int v) const {
  std::vector<int> star;
  star.reserve(32);
  vertex_star(v, star);
  return star;
}

void TetMesh::vertex_star(int v, std::vector<int>& star) const {
  // Membership of the growing star by stamp: the hottest query of the refinement and smoothing loops,
  // where a linear search of the star per neighbour cost a fifth of a run. One stamp array per thread
  // (sized to the largest mesh seen), so concurrent queries on one mesh are safe.
  thread_local std::vector<unsigned> seen;
  thread_local unsigned stamp = 0;
  star.clear();
  const int start = vertex_tet[v];
  if (start == kNoTet) return;
  if (seen.size() < tets.size()) seen.resize(tets.size() + tets.size() / 2, 0);
  if (++stamp == 0) {  // wrapped: old stamps could collide
    std::fill(seen.begin(), seen.end(), 0);
    stamp = 1;
  }
  star.push_back(start);
  seen[start] = stamp;
  for (size_t k = 0; k < star.size(); ++k) {
    const int t = star[k];
    const int li = local_index(t, v);
    for (int i = 0; i < 4; ++i) {
      if (i == li) continue;  // the face opposite v does not contain v
      const int n = neighbours[t][i];
      if (n != kNoTet && seen[n] != stamp) {
        seen[n] = stamp;
        star.push_back(n);
      }
    }
  }
}

std::vector<int> TetMesh::edge_shell(int a, int b) const {
  std::vector<int> shell;
  for (int t : vertex_star(a))
    if (local_index(t, b) >= 0) shell.push_back(t);
  return shell;
}

bool TetMesh::is_boundary_vertex(int v) const {
  for (int t : vertex_star(v)) {
    const int li = local_index(t, v);
    for (int i = 0; i < 4; ++i)
      if (i != li && neighbours[t][i] == kNoTet) return true;
  }
  return false;
}

TriMesh TetMesh::boundary_surface() const {
  TriMesh s;
  s.vertices = positions;
  for (const auto& f : boundary_faces()) s.faces.push_back(face_vertices(f.tet, f.local));
  return s;
}

double TetMesh::signed_volume(int t) const {
  const Vec3& a = positions[tets[t][0]];
  return (positions[tets[t][1]] - a).dot((positions[tets[t][2]] - a).cross(positions[tets[t][3]] - a)) / 6.0;
}

double TetMesh::total_volume() const {
  double v = 0;
  for (int t = 0; t < tet_slots(); ++t) if (alive(t)) v += signed_volume(t);
  return v;
}

std::vector<int> TetMesh::compact() {
  std::vector<int> tet_map(tets.size(), -1), vertex_map(positions.size(), -1);
  int nt = 0, nv = 0;
  for (int t = 0; t < tet_slots(); ++t) if (alive(t)) tet_map[t] = nt++;
  for (int t = 0; t < tet_slots(); ++t)
    if (alive(t)) for (int v : tets[t]) vertex_map[v] = 0;
  for (int v = 0; v < num_vertices(); ++v) if (vertex_map[v] == 0) vertex_map[v] = nv++;

  std::vector<Vec3> new_positions(nv);
  std::vector<int> new_vertex_tet(nv, kNoTet);
  for (int v = 0; v < num_vertices(); ++v)
    if (vertex_map[v] >= 0) {
      new_positions[vertex_map[v]] = positions[v];
      if (vertex_tet[v] != kNoTet) new_vertex_tet[vertex_map[v]] = tet_map[vertex_tet[v]];
    }
  std::vector<Tet> new_tets(nt), new_neighbours(nt);
  for (int t = 0; t < tet_slots(); ++t) {
    if (!alive(t)) continue;
    for (int i = 0; i < 4; ++i) {
      new_tets[tet_map[t]][i] = vertex_map[tets[t][i]];
      const int n = neighbours[t][i];
      new_neighbours[tet_map[t]][i] = n == kNoTet ? kNoTet : tet_map[n];
    }
  }
  positions.swap(new_positions);
  vertex_tet.swap(new_vertex_tet);
  tets.swap(new_tets);
  neighbours.swap(new_neighbours);
  tet_alive.assign(nt, 1);
  vertex_attributes.remap(vertex_map, nv);
  tet_attributes.remap(tet_map, nt);
  ++renumbering_.count;
  renumbering_.vertices = vertex_map;
  renumbering_.tets = std::move(tet_map);
  return vertex_map;
}

InvariantReport TetMesh::check_invariants(long expected_boundary_euler) const {
  InvariantReport r;
  const int nv = num_vertices();
  if (static_cast<int>(vertex_tet.size()) != nv) r.fail("vertex_tet has the wrong size");
  std::vector<char> referenced(nv, 0);
  // Sorted vectors, not maps: this runs on every final mesh, and a map of 600k edges was 3% of a run.
  std::vector<std::array<int, 2>> edges;
  long faces = 0, live = 0;
  for (int t = 0; t < tet_slots(); ++t) {
    if (!alive(t)) continue;
    ++live;
    const Tet& v = tets[t];
    bool ids_ok = true;
    for (int i = 0; i < 4; ++i) {
      if (v[i] < 0 || v[i] >= nv) ids_ok = false;
      for (int j = i + 1; j < 4; ++j) if (v[i] == v[j]) ids_ok = false;
    }
    if (!ids_ok) { r.fail("tet " + std::to_string(t) + " has invalid or repeated vertex ids"); continue; }
    for (int x : v) referenced[x] = 1;
    if (orient3d(positions[v[0]], positions[v[1]], positions[v[2]], positions[v[3]]) <= 0)
      r.fail("tet " + std::to_string(t) + " is not positively oriented");
    for (const auto& e : kTetEdge) {
      std::array<int, 2> key{std::min(v[e[0]], v[e[1]]), std::max(v[e[0]], v[e[1]])};
      edges.push_back(key);
    }
    for (int i = 0; i < 4; ++i) {
      const int n = neighbours[t][i];
      if (n == kNoTet) { ++faces; continue; }
      if (n < 0 || n >= tet_slots() || !alive(n)) {
        r.fail("tet " + std::to_string(t) + " has a dead or invalid neighbour");
        continue;
      }
      if (n > t) ++faces;
      int back = -1;
      for (int j = 0; j < 4; ++j) if (neighbours[n][j] == t) back = j;
      if (back < 0 || sorted_key(face_vertices(n, back)) != sorted_key(face_vertices(t, i)))
        r.fail("adjacency of tets " + std::to_string(t) + " and " + std::to_string(n) + " is not symmetric");
    }
  }
  // Every face appears in at most two tets, and exactly the glued ones twice.
  {
    std::vector<FaceKey> all_faces;
    all_faces.reserve(4 * static_cast<size_t>(live));
    for (int t = 0; t < tet_slots(); ++t)
      if (alive(t)) for (int i = 0; i < 4; ++i) all_faces.push_back(sorted_key(face_vertices(t, i)));
    std::sort(all_faces.begin(), all_faces.end());
    long distinct = 0;
    bool shared_thrice = false;
    for (size_t i = 0; i < all_faces.size();) {
      size_t j = i;
      while (j < all_faces.size() && all_faces[j] == all_faces[i]) ++j;
      if (j - i > 2) shared_thrice = true;
      ++distinct;
      i = j;
    }
    if (shared_thrice) r.fail("a face is shared by more than two tets");
    if (distinct != faces) r.fail("neighbour table misses glued faces");
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  long nref = 0;
  for (int v = 0; v < nv; ++v) {
    if (!referenced[v]) continue;
    ++nref;
    const int t = vertex_tet[v];
    if (t == kNoTet || t >= tet_slots() || !alive(t) || local_index(t, v) < 0)
      r.fail("vertex_tet of vertex " + std::to_string(v) + " is stale");
  }
  r.euler_volume = nref - static_cast<long>(edges.size()) + faces - live;

  // Boundary: closed (every edge in two faces, opposite directions) and vertex-manifold.
  std::vector<std::array<int, 2>> directed;
  std::vector<std::vector<std::array<int, 2>>> fan(nv);  // per vertex: (next, prev) around it
  long bfaces = 0;
  for (const auto& bf : boundary_faces()) {
    auto f = face_vertices(bf.tet, bf.local);
    ++bfaces;
    for (int k = 0; k < 3; ++k) {
      directed.push_back({f[k], f[(k + 1) % 3]});
      fan[f[k]].push_back({f[(k + 1) % 3], f[(k + 2) % 3]});
    }
  }
  long bedges = 0;
  std::sort(directed.begin(), directed.end());
  for (size_t i = 0; i < directed.size(); ++i) {
    const auto& e = directed[i];
    if (i + 1 < directed.size() && directed[i + 1] == e) { r.fail("boundary edge used twice in one direction (non-manifold)"); break; }
    if (!std::binary_search(directed.begin(), directed.end(), std::array<int, 2>{e[1], e[0]})) { r.fail("boundary is not closed"); break; }
    if (e[0] < e[1]) ++bedges;
  }
  long bverts = 0;
  for (int v = 0; v < nv; ++v) {
    if (fan[v].empty()) continue;
    ++bverts;
    // Walk next->prev links: one cycle through all incident faces means a single fan.
    std::map<int, int> next_of;
    for (const auto& np : fan[v]) next_of[np[0]] = np[1];
    int start = fan[v][0][0], cur = start;
    size_t steps = 0;
    do {
      auto it = next_of.find(cur);
      if (it == next_of.end()) break;
      cur = it->second;
      ++steps;
    } while (cur != start && steps <= fan[v].size());
    if (cur != start || steps != fan[v].size()) {
      r.fail("boundary vertex " + std::to_string(v) + " is not manifold");
      break;
    }
  }
  r.euler_boundary = bverts - bedges + bfaces;
  if (expected_boundary_euler > -1000 && r.euler_boundary != expected_boundary_euler)
    r.fail("boundary Euler characteristic " + std::to_string(r.euler_boundary) + ", expected " +
           std::to_string(expected_boundary_euler));
  return r;
}

}  // namespace advol
