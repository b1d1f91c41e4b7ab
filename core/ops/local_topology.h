#pragma once
// Small local queries and the one replacement step shared by the operators in core/ops.
// Everything here walks vertex stars only: cost grows with the size of a star, never the mesh.
#include <vector>

#include "core/mesh/tet_mesh.h"

namespace advol {

// The tets around edge ab in cyclic order. tets[i] holds a, b, ring[i] and ring[i+1] (indices mod
// ring.size() when closed), and (a, b, ring[i], ring[i+1]) is an even permutation of the tet's own
// vertex order, so it is positively oriented exactly when the tet is.
// Interior edge: closed, ring.size() == tets.size(). Boundary edge: open path, ring.size() ==
// tets.size() + 1, and ring.front(), ring.back() are the third vertices of the two boundary faces.
struct EdgeRing {
  bool ok = false;      // the shell exists and is a single manifold fan
  bool closed = false;  // interior edge
  std::vector<int> tets;
  std::vector<int> ring;
};
EdgeRing edge_ring(const TetMesh& mesh, int a, int b);

// Edge ab's ring found by walking face neighbours from tet t (which holds a and b) instead of
// searching a's star: the same cycle, in the same direction, as edge_ring's, but starting at t
// (edge_ring starts where the star search first meets the edge). ok and closed only if the walk
// comes back to t within `limit` tets (it stops there, or at the boundary); no manifold check. A
// cheap filter before edge_ring for callers that need only small closed rings. Writes into `out`
// (cleared first) so that a caller trying many edges reuses its buffers: allocating two vectors per
// walk was a fifth of the quality flips' time (table8, l = 2%).
void walk_edge_ring(const TetMesh& mesh, int t, int a, int b, int limit, EdgeRing& out);

// Mean length of the edges from v to the other vertices of its star's tets (each counted once per
// tet): the local size that scales a vertex's trial steps.
double mean_star_edge_length(const TetMesh& mesh, const std::vector<int>& star, int v);

bool valid_vertex(const TetMesh& mesh, int v);
bool edge_exists(const TetMesh& mesh, int a, int b);
bool face_exists(const TetMesh& mesh, int a, int b, int c);

// True if every tet, with vertex `extra_id` (which need not exist yet) at `extra_position`, has
// orient3d > 0. Pass extra_id = -1 when all vertices already exist.
bool all_positive(const TetMesh& mesh, const std::vector<Tet>& tets, int extra_id = -1,
                  const Vec3* extra_position = nullptr);

// TetMesh::replace_tets, then new tet k takes every per-tet attribute value of old_tets[parent[k]]
// (the slots are reused, so the values are read before the replacement).
std::vector<int> replace_keeping_attributes(TetMesh& mesh, const std::vector<int>& old_tets,
                                            const std::vector<Tet>& new_tets,
                                            const std::vector<int>& parent);

}  // namespace advol
