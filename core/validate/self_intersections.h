#pragma once
// Counts the pairs of faces of a triangle mesh that intersect, other than where they are meant to
// meet. Candidates come from an AABB tree over face boxes; each candidate pair is decided by the exact
// predicate that fits how many vertex indices the two faces share:
//   none  -> triangles_intersect (touching counts)
//   one   -> triangles_sharing_vertex_intersect (meeting anywhere but the shared vertex)
//   two   -> triangles_sharing_edge_overlap (folding onto each other across the shared edge)
//   three -> always (the same face twice)
// Faces with a repeated index are skipped (they are reported as degenerate elsewhere).
#include <array>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace advol {

struct SelfIntersections {
  long long pairs = 0;
  std::vector<std::array<int, 2>> sample;  // the first pairs in (i, j) order, i < j
};

// `usable[f]` false leaves face f out (e.g. a non-finite corner). Runs in parallel (TBB); the result
// does not depend on the thread count.
SelfIntersections find_self_intersections(const std::vector<Vec3>& vertices, const std::vector<Tri>& faces,
                                          const std::vector<char>& usable, int sample_size);

}  // namespace advol
