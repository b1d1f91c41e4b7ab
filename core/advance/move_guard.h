#pragma once
// The one function every vertex move goes through (advance, smoothing, projection). A move is accepted
// only if every incident tet stays positively oriented (exact), the moved boundary faces of M do not
// intersect other boundary faces of M (exact), and, when asked, they do not cross the target T (exact).
// Positive tets plus an embedded boundary mean M stays a valid embedding. A refused move is halved up to
// max_bisections times, then undone.
#include <vector>

#include "core/advance/boundary_index.h"
#include "core/geometry/aabb_tree.h"
#include "core/interfaces/mesh_strategies.h"
#include "core/mesh/tet_mesh.h"
#include "core/mesh/tri_mesh.h"

namespace advol {

struct GuardOptions {
  int max_bisections = 5;
};

enum class MoveOutcome { kAccepted, kBisected, kUndone };

enum class TargetCheck { kNone, kNoCrossing };

class MoveGuard {
 public:
  // `target` and `target_tree` (boxes of target faces) must outlive the guard.
  MoveGuard(TetMesh& mesh, const TriMesh& target, const AabbTree& target_tree, double cell_size,
            GuardOptions options);

  // Call after any change of M's connectivity (refinement, compaction).
  void rebuild();

  // Moves v toward `destination`, halving the step until the position is valid; commits it.
  MoveOutcome move(int v, const Vec3& destination, TargetCheck check);
  // Applies move() and records its outcome in `stats`.
  MoveOutcome move(int v, const Vec3& destination, TargetCheck check, MoveStats& stats);

  // Moves v to exactly p if p is valid (no bisection); returns whether it did. For callers that pick
  // their own fallback positions (the smoother halves along a surface, not along the segment).
  bool place(int v, const Vec3& p, TargetCheck check);

  // Would v be valid at p? Does not change the mesh.
  bool position_is_valid(int v, const Vec3& p, TargetCheck check) const;

  // For topological changes of the boundary (a collapse of a boundary edge): would M's boundary stay
  // free of self-intersections if its faces `removed` (ids in boundary()) were replaced by `added`
  // (vertex triples at the current positions)? Counts a refusal as a self-intersection.
  bool replacement_keeps_boundary_embedded(const std::vector<int>& removed, const std::vector<Tri>& added) const;
  // Would these triangles (vertex triples at the current positions) stay clear of T? Counts a refusal
  // as a target crossing. For faces a topological change adds (core/advance/ear_closing.h).
  bool triangles_avoid_target(const std::vector<Tri>& triangles) const;

  const BoundaryIndex& boundary() const { return boundary_; }
  const TetMesh& mesh() const { return mesh_; }
  const GuardOptions& options() const { return options_; }

  // Counters of why moves were refused (first failing check per attempt).
  struct Refusals {
    long long inverted = 0, self_intersection = 0, target_crossing = 0;
    Refusals operator-(const Refusals& o) const {
      return {inverted - o.inverted, self_intersection - o.self_intersection, target_crossing - o.target_crossing};
    }
  };
  const Refusals& refusals() const { return refusals_; }
  // Wall time spent inside the validity checks so far.
  double check_seconds() const { return check_seconds_; }

 private:
  MoveOutcome move_halving(int v, const Vec3& destination, TargetCheck check, int max_bisections);
  bool star_stays_positive(int v, const Vec3& p, const std::vector<int>& star) const;
  bool triangle_avoids_target(const Vec3& a, const Vec3& b, const Vec3& c) const;
  bool umbrella_avoids_target(int v, const Vec3& p) const;
  bool umbrella_avoids_boundary(int v, const Vec3& p) const;
  // Fills the scratch below for v's umbrella with v at p; returns the box of the whole umbrella.
  Box3 umbrella_at(int v, const Vec3& p) const;

  TetMesh& mesh_;
  const TriMesh& target_;
  const AabbTree& target_tree_;
  double cell_size_;
  GuardOptions options_;
  BoundaryIndex boundary_;
  mutable Refusals refusals_;
  mutable double check_seconds_ = 0;
  // Scratch of the umbrella checks (no allocation per call): each umbrella face's box and corners.
  mutable std::vector<Box3> umbrella_boxes_;
  mutable std::vector<Vec3> umbrella_corners_;
  std::vector<int> star_scratch_;  // move_halving's star of the vertex it moves
};

// Boxes of a triangle mesh's faces, for an AabbTree over them.
std::vector<Box3> face_boxes(const TriMesh& mesh);

}  // namespace advol
