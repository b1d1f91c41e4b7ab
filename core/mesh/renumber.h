#pragma once
// Per-id values carried through a renumbering such as TetMesh::compact()'s (old id -> new id, -1
// where dropped): the one way attributes, change snapshots and the smoother's settle times follow it.
#include <cstddef>
#include <vector>

namespace advol {

// values[i] moves to position map[i]; positions nothing maps to (and ids beyond either array, or
// mapped outside new_size) get fill.
template <class T>
std::vector<T> renumbered(const std::vector<T>& values, const std::vector<int>& map, std::size_t new_size, T fill) {
  std::vector<T> out(new_size, fill);
  for (std::size_t i = 0; i < values.size() && i < map.size(); ++i)
    if (map[i] >= 0 && static_cast<std::size_t>(map[i]) < new_size) out[map[i]] = values[i];
  return out;
}

}  // namespace advol
