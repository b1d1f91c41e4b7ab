#pragma once
// Which vertices a run of local operators has touched, and when: each applied operator advances the
// clock and stamps every vertex of the tets it replaced. An operator's verdict on a tet or an edge
// depends only on the stars of its vertices (positions do not change during a run of flips or
// collapses), so a try that failed at time T fails again while none of those vertices is stamped
// after T: the passes after the first retry only what changed around it (bit-identical outcome).
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "core/mesh/tet_mesh.h"

namespace advol {

class TouchClock {
 public:
  static constexpr std::uint64_t kNever = UINT64_MAX;  // "no failed try to remember"

  explicit TouchClock(int vertices) : stamp_(vertices, 0) {}
  std::uint64_t now() const { return now_; }
  // Call with the tets an operator is about to replace (or the ones it made: a flip keeps the vertex set).
  void touch(const TetMesh& mesh, const std::vector<int>& tets) {
    ++now_;
    for (int t : tets)
      for (int u : mesh.tets[t]) stamp(u);
  }
  // True if the try made at `when` still stands: none of these vertices was touched after it.
  bool untouched_since(std::initializer_list<int> vertices, std::uint64_t when) const {
    if (when == kNever) return false;
    for (int u : vertices)
      if (u >= static_cast<int>(stamp_.size()) || stamp_[u] > when) return false;  // unknown vertex: retry
    return true;
  }
  bool untouched_since(const Tet& t, std::uint64_t when) const { return untouched_since({t[0], t[1], t[2], t[3]}, when); }
  // Per vertex (0 .. vertices - 1), 1 where it was touched after `when` or is one the clock never saw.
  std::vector<char> touched_after(std::uint64_t when, int vertices) const {
    std::vector<char> out(vertices, 1);
    for (int u = 0; u < vertices && u < static_cast<int>(stamp_.size()); ++u) out[u] = stamp_[u] > when;
    return out;
  }

 private:
  void stamp(int u) {
    if (u >= static_cast<int>(stamp_.size())) stamp_.resize(u + 1, 0);
    stamp_[u] = now_;
  }
  std::uint64_t now_ = 0;
  std::vector<std::uint64_t> stamp_;
};

}  // namespace advol
