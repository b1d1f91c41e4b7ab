#pragma once
// Longest-edge bisection: the simpler, flip-free alternative to red refinement (later the
// refinement policy "longest_edge"). Each pass takes the longest edge of every tet whose longest
// edge exceeds l and splits those edges at their midpoints, longest first; passes repeat until no
// tet has an edge longer than l. Splits never create an edge longer than the longest one they cut
// across, so the longest edge of the mesh never grows.
//
// Deterministic: ties in length are broken by the sorted vertex ids of the edge; candidates are
// split in (length descending, ids ascending) order.
#include "core/mesh/tet_mesh.h"
#include "core/mesh/change_snapshot.h"
#include "core/ops/edge_sizing.h"

namespace advol {

struct LongestEdgeOptions {
  int max_passes = 1000;  // a safety cap; each pass at least halves every current longest edge
};

struct LongestEdgeStats {
  long long passes = 0;
  long long long_edges = 0;      // candidate edges (longest of some tet and > l), summed over passes
  long long splits = 0;
  long long refused_splits = 0;
  long long new_vertices = 0;
  long long scanned_tets = 0;    // tets looked at, summed over passes (fewer with a LongestEdgeMemory)
};

// What a call leaves for the next one on the same mesh (the loop refines after every advance): whether
// it ended with no long edge left, and a snapshot of the mesh then. If it did, the next call's first
// scan looks only at tets with a vertex changed since (every other tet is as it was, with no long
// edge), and each later pass at the tets the last one made; the outcome is that of full scans.
struct LongestEdgeMemory {
  ChangeSnapshot snapshot{{kSizeScaleAttribute}};
  double max_length = 0;  // the bound it was made with
  bool none_left = false;
};

// Throws std::invalid_argument if max_edge_length is not a positive finite number.
LongestEdgeStats longest_edge_bisection(TetMesh& mesh, double max_edge_length,
                                        const LongestEdgeOptions& options = {});
// The same with a length per edge: a tet's candidate is the edge longest relative to its own bound.
LongestEdgeStats longest_edge_bisection(TetMesh& mesh, const EdgeSizing& max_edge_length,
                                        const LongestEdgeOptions& options = {}, LongestEdgeMemory* memory = nullptr);

}  // namespace advol
