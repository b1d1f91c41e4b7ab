#pragma once
// The guard's boundary index, rebuilt lazily while an operator changes M's boundary in place, one
// local replacement at a time and without moving a vertex (the needle collapse, the boundary flips).
// Each change replaces boundary faces by faces inside the box of the old ones' corners. A later query
// whose box lies clear of every such box gets, from the index as it was, the same faces, umbrellas
// and clash verdicts as from a fresh one (disjoint closed boxes hold no touching triangles; a vertex
// whose umbrella changed is a corner of a changed face, so it lies in a changed box). So the index is
// rebuilt only before a query that meets a changed box, and once at the end: the same outcomes as a
// rebuild after each change, which cost a twentieth of a thin model's run (needles, session 33).
#include <vector>

#include "core/advance/move_guard.h"
#include "core/geometry/vec3.h"

namespace advol {

class LazyIndexRebuild {
 public:
  explicit LazyIndexRebuild(MoveGuard& guard) : guard_(guard) {}
  LazyIndexRebuild(const LazyIndexRebuild&) = delete;
  LazyIndexRebuild& operator=(const LazyIndexRebuild&) = delete;
  // Call on every return path (or let the destructor do it).
  ~LazyIndexRebuild() { finish(); }

  // Before looking at the index within `box`: rebuilds it if a change touched the box.
  void refresh_if_meets(const Box3& box) {
    if (!overlaps_any(changed_, box)) return;
    guard_.rebuild();
    changed_.clear();
  }
  // After a change whose old and new faces all lie in `box`.
  void record_change(const Box3& box) { changed_.push_back(box); }
  // Leaves the index up to date.
  void finish() {
    if (!changed_.empty()) guard_.rebuild();
    changed_.clear();
  }

 private:
  MoveGuard& guard_;
  std::vector<Box3> changed_;
};

}  // namespace advol
