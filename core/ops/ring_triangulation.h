#pragma once
// The best triangulation of an edge's link polygon: what an edge removal replaces the edge's tets
// with (core/ops/flips.h, flip_edge_removal), for the quality flips (closed rings around interior
// edges) and the boundary flips (open rings around boundary edges, whose polygon the removal closes
// by the new boundary edge between the ring's ends).
#include <array>
#include <limits>
#include <vector>

#include "core/mesh/tet_mesh.h"

namespace advol {

struct RingTriangulation {
  double worst = -std::numeric_limits<double>::infinity();  // signed mean ratio of its worst tet
  std::vector<std::array<int, 3>> triangles;  // ring indices, each i < k < j
};

// The triangulation of edge ab's link polygon (ring, edge_ring order: r_0 .. r_(n-1), closed by the
// side r_(n-1) r_0) whose tets (a, r_i, r_k, r_j) and (b, r_i, r_j, r_k) have the best worst signed
// mean ratio, by Klincsek's dynamic programme over sub-polygons r_i .. r_j: O(n^3) for a ring of n.
RingTriangulation best_ring_triangulation(const TetMesh& m, int a, int b, const std::vector<int>& ring);

}  // namespace advol
