#include "core/mesh/change_snapshot.h"

#include <cstring>

#include <tbb/parallel_for.h>

namespace advol {
namespace {

// splitmix64's finaliser over a running combination: every input bit reaches every output bit.
std::uint64_t fingerprint_mix(std::uint64_t h, std::uint64_t x) {
  h ^= x + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebULL;
  return h ^ (h >> 31);
}

// The exact bits of a double (so -0.0 and 0.0 differ, as positions that differ must).
std::uint64_t fingerprint_bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// The fingerprints are taken of every slot and vertex several times per iteration, so each is one
// multiply-add per word and one mix at the end (words in different lanes get different odd factors,
// so no reordering of the same words collides).
constexpr std::uint64_t kLane[3] = {0x9e3779b97f4a7c15ULL, 0xc2b2ae3d27d4eb4fULL, 0x165667b19e3779f9ULL};

}  // namespace

std::uint64_t ChangeSnapshot::tet_fingerprint(const Tet& v, const Tet& neighbours) {
  // Its vertices and which of its faces are on M's boundary. Which tet is across an interior face
  // does not enter: a new tet there is a changed slot itself, and holds the three vertices of that face.
  const std::uint64_t boundary = (neighbours[0] == kNoTet) | (neighbours[1] == kNoTet) << 1 |
                                 (neighbours[2] == kNoTet) << 2 | (neighbours[3] == kNoTet) << 3;
  auto pair = [](int x, int y) { return static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32 | static_cast<std::uint32_t>(y); };
  return fingerprint_mix(0, kLane[0] * pair(v[0], v[1]) + kLane[1] * pair(v[2], v[3]) + kLane[2] * (boundary + 1)) | 1;
}

std::vector<const std::vector<double>*> ChangeSnapshot::attribute_arrays(const TetMesh& mesh) const {
  std::vector<const std::vector<double>*> values;
  for (const std::string& name : attributes_) values.push_back(mesh.vertex_attributes.find(name));
  return values;
}

std::vector<std::uint64_t> ChangeSnapshot::vertex_fingerprints(const TetMesh& mesh) const {
  const auto values = attribute_arrays(mesh);
  std::vector<std::uint64_t> prints(mesh.num_vertices());
  tbb::parallel_for(0, mesh.num_vertices(), [&](int v) {
    if (mesh.vertex_tet[v] == kNoTet) {
      prints[v] = 0;
      return;
    }
    const Vec3& p = mesh.positions[v];
    std::uint64_t h = kLane[0] * fingerprint_bits(p.x()) + kLane[1] * fingerprint_bits(p.y()) + kLane[2] * fingerprint_bits(p.z());
    for (const std::vector<double>* a : values) {
      // An absent array (or one shorter than the vertices) reads as its own marker, not as a value.
      const bool has = a && v < static_cast<int>(a->size());
      h = fingerprint_mix(h, has ? fingerprint_bits((*a)[v]) : 0x5bd1e995ULL);
    }
    prints[v] = fingerprint_mix(1, h) | 1;  // never 0, the mark of "no such vertex"
  });
  return prints;
}

void ChangeSnapshot::take(const TetMesh& mesh) {
  vertex_prints_ = vertex_fingerprints(mesh);
  tet_prints_.resize(mesh.tet_slots());
  tbb::parallel_for(0, mesh.tet_slots(), [&](int t) {
    tet_prints_[t] = mesh.alive(t) ? tet_fingerprint(mesh.tets[t], mesh.neighbours[t]) : 0;  // a dead slot's content does not matter
  });
  compactions_ = mesh.last_renumbering().count;
  taken_ = true;
}

int ChangeSnapshot::id_now(const TetMesh& mesh, int then, const std::vector<int>& map, int size) const {
  const std::uint64_t compactions = mesh.last_renumbering().count;
  int now = -1;
  if (!taken_ || then < 0) return -1;
  if (compactions == compactions_) now = then;
  else if (compactions == compactions_ + 1 && then < static_cast<int>(map.size())) now = map[then];
  return now < size ? now : -1;
}

void ChangeSnapshot::forget() {
  taken_ = false;
  tet_prints_.clear();
  vertex_prints_.clear();
}

std::vector<char> ChangeSnapshot::changed_vertices(const TetMesh& mesh) const {
  const int n = mesh.num_vertices(), slots = mesh.tet_slots();
  const std::uint64_t compactions = mesh.last_renumbering().count;
  if (!taken_ || compactions > compactions_ + 1 || compactions < compactions_) return std::vector<char>(n, 1);
  // Across one compact(), the fingerprints move to the new ids (they hold no ids themselves).
  const bool follow = compactions == compactions_ + 1;
  // Fingerprints by old id moved to the new ids; ids nothing maps to get 0, which no live element has.
  const std::vector<std::uint64_t> then_vertices =
      follow ? renumbered(vertex_prints_, mesh.last_renumbering().vertices, n, std::uint64_t{0}) : std::vector<std::uint64_t>();
  const std::vector<std::uint64_t> then_tets =
      follow ? renumbered(tet_prints_, mesh.last_renumbering().tets, slots, std::uint64_t{0}) : std::vector<std::uint64_t>();
  const std::vector<std::uint64_t>& old_vertices = follow ? then_vertices : vertex_prints_;
  const std::vector<std::uint64_t>& old_tets = follow ? then_tets : tet_prints_;

  // A slot's fingerprint holds vertex ids: take it of the slot's vertices under their ids at take().
  std::vector<int> id_then;
  if (follow) {
    const std::vector<int>& map = mesh.last_renumbering().vertices;
    id_then.assign(n, -1);  // vertices made since compact(): not in the snapshot
    for (size_t old = 0; old < map.size(); ++old)
      if (map[old] >= 0 && map[old] < n) id_then[map[old]] = static_cast<int>(old);
  }
  const std::vector<std::uint64_t> now = vertex_fingerprints(mesh);
  std::vector<char> changed(n, 0);
  tbb::parallel_for(0, n, [&](int v) { changed[v] = v >= static_cast<int>(old_vertices.size()) || old_vertices[v] != now[v]; });
  std::vector<char> slot_changed(slots, 0);
  tbb::parallel_for(0, slots, [&](int t) {
    if (!mesh.alive(t)) return;
    if (t >= static_cast<int>(old_tets.size()) || old_tets[t] == 0) {
      slot_changed[t] = 1;
      return;
    }
    Tet then = mesh.tets[t];
    if (follow)
      for (int& u : then)
        if ((u = id_then[u]) < 0) {
          slot_changed[t] = 1;
          return;
        }
    slot_changed[t] = old_tets[t] != tet_fingerprint(then, mesh.neighbours[t]);
  });
  // Marked on one thread: neighbouring slots share vertices.
  for (int t = 0; t < slots; ++t)
    if (slot_changed[t])
      for (int u : mesh.tets[t]) changed[u] = 1;
  return changed;
}
std::vector<char> ChangeSnapshot::stale_stars(const TetMesh& mesh) const { return stale_stars(mesh, changed_vertices(mesh)); }

std::vector<char> ChangeSnapshot::stale_stars(const TetMesh& mesh, const std::vector<char>& changed) {
  std::vector<char> stale = changed;
  for (int t = 0; t < mesh.tet_slots(); ++t) {
    if (!mesh.alive(t)) continue;
    const Tet& v = mesh.tets[t];
    if (any_flagged(v, changed))
      for (int u : v) stale[u] = 1;
  }
  return stale;
}

}  // namespace advol
