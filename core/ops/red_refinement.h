#pragma once
// Red refinement as in the thesis (section 3.4): every edge longer than l is found; every tet
// incident to one gets all six edges split (so its neighbours get the splits that make the mesh
// conforming), and the pattern the splits leave is repaired with flips so that each refined tet
// ends as the standard 1-to-8 red subdivision: 4 corner tets and 4 tets of the inner octahedron.
//
// After the splits each face XPQ of a refined tet is cut into 4 triangles, three joining midpoints
// and one "bad" edge from a corner to the midpoint of the opposite side, e.g. X-mPQ. That edge is
// flipped to mXP-mXQ (the only two vertices adjacent to both the original edge's ends X, P / X, Q
// and the bad edge's ends): a 2-2 flip when the face is on the boundary, a 4-4 flip when it is
// interior. A flip that is not possible yet (a boundary edge with more than 2 tets, an interior edge
// with more than 4) is postponed and retried while its tet count keeps decreasing; when the count is
// the same on two consecutive attempts the edge is declared unflippable (its face keeps the bad
// edge; the mesh stays valid). Each round of retries tries the edges with the fewest tets first, so
// an edge unblocked by the previous round is flipped before the edges that wait for it.
//
// Measured on the unit cube of 6 Kuhn tets refined until every edge is <= 1/8 (tests/test_ops.cpp):
// thesis settings (octahedron diagonal left to the split order) degrade quickly (min scaled
// Jacobian 0.58 -> 0.001 over 7 passes, 680k tets); with the shortest diagonal 4 passes, 24576
// tets, 3 unflippable, min SJ 0.41; adding retry_while_progress and the closure gives a clean
// 1-to-8 every pass (0 unflippable, min SJ 1/sqrt3, the Kuhn shape).
//
// New vertices sit at edge midpoints, so boundary splits stay on M's (piecewise flat) boundary.
// Vertex and tet attributes follow split_edge / the flips (means of the ends, parent's values).
// Deterministic: edges and faces are visited in sorted vertex-id order, never hash or pointer order.
#include "core/mesh/tet_mesh.h"

namespace advol {

// Which tets are refined red.
//   kAllLongEdges: every tet incident to an edge longer than l (the thesis's text, section 3.4).
//   kActiveFront: what the thesis's public code does (search_split + split_int): only boundary edges
//     longer than l with an active end (vertex attribute "active" > 0, set by the advancing loop)
//     count, and only the boundary tet under each of their two boundary faces is refined red; then
//     every interior edge longer than l with a boundary end is split plainly (no repair). Interior
//     edges between interior vertices are left alone. Without an "active" attribute no vertex is
//     active and only the interior splits happen.
enum class RedScope { kAllLongEdges, kActiveFront };

struct RedRefineOptions {
  RedScope scope = RedScope::kAllLongEdges;
  // Each pass finds the long edges of the mesh as it is, splits and repairs. The function stops
  // early when no edge is longer than l, so a large value means "until every edge is <= l".
  int max_passes = 1;
  // For the 2-2 repairs (see flip_22): the pieces of one boundary face are coplanar only up to
  // the rounding of the midpoints unless the coordinates are dyadic.
  double coplanarity_tolerance = 1e-9;
  // The thesis leaves the octahedron's diagonal to the split order. When true, each red tet's
  // octahedron is 4-4 flipped to its shortest diagonal, the classic choice against degeneration
  // over repeated refinement. Lengths equal up to rounding are ties, broken by the best worst
  // scaled Jacobian of the four tets (for a Kuhn tet this picks the Freudenthal diagonal, whose
  // children are Kuhn tets again), then by keeping the current diagonal.
  bool shortest_octahedron_diagonal = true;
  // The thesis's rule (false): a postponed flip whose tet count did not decrease since its last
  // attempt is declared unflippable. When true, postponed flips are retried as long as the previous
  // round flipped anything, which also resolves chains (A waits for B, which waits for C).
  bool retry_while_progress = false;
  // Closure (not in the thesis; 0 = off). A tet without a long edge that would still get at least
  // this many of its six edges split is refined red too, repeatedly until no tet qualifies. With 4
  // or 5, only tets with few split edges keep the bare split pattern; their bad edges are what
  // blocks flips at the border of a partial refinement. 1 to 3 spread the refinement far.
  int closure_min_split_edges = 0;
};

struct RedRefineStats {
  long long passes = 0;
  long long long_edges = 0;      // edges longer than l found, summed over passes
  long long refined_tets = 0;    // tets incident to a long edge, plus the closure's (each into 8)
  long long splits = 0;
  long long refused_splits = 0;  // split_edge refused (a rounded midpoint in a degenerate tet)
  long long flips_22 = 0;
  long long flips_44 = 0;        // pattern repairs
  long long diagonal_flips = 0;  // octahedron diagonal changes (also 4-4 flips)
  long long postponed = 0;       // flip attempts put off for a later round
  long long unflippable = 0;     // bad edges left in place
  long long interior_splits = 0; // kActiveFront: plain splits of long interior edges at the boundary
  long long new_vertices = 0;
};

// Throws std::invalid_argument if max_edge_length is not a positive finite number, or
// options.max_passes < 0, or options.closure_min_split_edges is outside 0..6.
RedRefineStats red_refine_long_edges(TetMesh& mesh, double max_edge_length,
                                     const RedRefineOptions& options = {});

}  // namespace advol
