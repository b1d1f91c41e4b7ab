#include "core/ops/local_signature.h"

#include <cstring>

namespace advol {
namespace {

// splitmix64's finaliser over a running combination: every input bit reaches every output bit.
std::uint64_t mix(std::uint64_t h, std::uint64_t x) {
  h ^= x + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebULL;
  return h ^ (h >> 31);
}

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

}  // namespace

std::uint64_t star_signature(const TetMesh& mesh, int centre, const std::vector<int>& star, std::uint64_t seed) {
  std::uint64_t h = mix(seed, star.size());
  for (int t : star) {
    const Tet& v = mesh.tets[t];
    std::uint64_t flags = 0;
    for (int i = 0; i < 4; ++i) {
      flags |= static_cast<std::uint64_t>(mesh.neighbours[t][i] == kNoTet) << i;
      flags |= static_cast<std::uint64_t>(v[i] == centre) << (4 + i);
    }
    h = mix(h, flags);
    for (int u : v) {
      const Vec3& p = mesh.positions[u];
      h = mix(mix(mix(h, bits(p.x())), bits(p.y())), bits(p.z()));
    }
  }
  return h;
}

}  // namespace advol
