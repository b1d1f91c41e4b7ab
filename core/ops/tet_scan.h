#pragma once
// A scan over every live tet that operators run before each pass (edges too long or too short,
// tets to flip), in parallel: blocks of tet slots are scanned concurrently and their findings joined
// in slot order, so the result is the sequential scan's for any number of threads.
#include <algorithm>
#include <vector>

#include <tbb/parallel_for.h>

#include "core/mesh/tet_mesh.h"

namespace advol {

// pick(t, found) appends what live tet t contributes; returns all of it in slot order.
template <class Item, class Pick>
std::vector<Item> scan_live_tets(const TetMesh& mesh, Pick pick) {
  constexpr int kBlock = 2048;
  const int slots = mesh.tet_slots();
  const int blocks = (slots + kBlock - 1) / kBlock;
  std::vector<std::vector<Item>> parts(blocks);
  tbb::parallel_for(0, blocks, [&](int b) {
    const int end = std::min(slots, (b + 1) * kBlock);
    for (int t = b * kBlock; t < end; ++t)
      if (mesh.alive(t)) pick(t, parts[b]);
  });
  size_t total = 0;
  for (const auto& p : parts) total += p.size();
  std::vector<Item> found;
  found.reserve(total);
  for (const auto& p : parts) found.insert(found.end(), p.begin(), p.end());
  return found;
}

// The same over the listed slots only (dead ones skipped), in list order.
template <class Item, class Pick>
std::vector<Item> scan_listed_tets(const TetMesh& mesh, const std::vector<int>& slots, Pick pick) {
  constexpr int kBlock = 2048;
  const int n = static_cast<int>(slots.size());
  const int blocks = (n + kBlock - 1) / kBlock;
  std::vector<std::vector<Item>> parts(blocks);
  tbb::parallel_for(0, blocks, [&](int b) {
    const int end = std::min(n, (b + 1) * kBlock);
    for (int k = b * kBlock; k < end; ++k)
      if (mesh.alive(slots[k])) pick(slots[k], parts[b]);
  });
  std::vector<Item> found;
  for (const auto& p : parts) found.insert(found.end(), p.begin(), p.end());
  return found;
}

}  // namespace advol
