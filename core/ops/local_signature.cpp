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

// A bijection of h for a fixed x and of x for a fixed h (xor, odd multiply, xorshift), so two
// sequences that differ in one word always end in different lanes.
std::uint64_t lane_step(std::uint64_t h, std::uint64_t x) {
  h = (h ^ x) * 0x9e3779b97f4a7c15ULL;
  return h ^ (h >> 29);
}

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

}  // namespace

std::uint64_t star_signature(const TetMesh& mesh, int centre, const std::vector<int>& star, std::uint64_t seed) {
  // Three running lanes, one per coordinate, each advanced by lane_step (cheaper than mix, and
  // independent, so they overlap in the pipeline: the fingerprint is taken for every vertex in every
  // smoothing pass); mix joins them at the end so every bit reaches the result.
  std::uint64_t hx = star.size(), hy = 0, hz = 0;
  for (int t : star) {
    const Tet& v = mesh.tets[t];
    std::uint64_t flags = 0;
    for (int i = 0; i < 4; ++i) {
      flags |= static_cast<std::uint64_t>(mesh.neighbours[t][i] == kNoTet) << i;
      flags |= static_cast<std::uint64_t>(v[i] == centre) << (4 + i);
    }
    hx = lane_step(hx, flags);
    for (int u : v) {
      const Vec3& p = mesh.positions[u];
      hx = lane_step(hx, bits(p.x()));
      hy = lane_step(hy, bits(p.y()));
      hz = lane_step(hz, bits(p.z()));
    }
  }
  return mix(mix(mix(seed, hx), hy), hz);
}

}  // namespace advol
