#pragma once
// Coarsening: collapses edges shorter than a minimum length, shortest first, so that a mesh refined
// more than it needs (a start tet bisected down to l, a boundary layer split as the front passed)
// comes back to the target size. Only interior vertices are removed, so M's boundary, and with it
// the embedding, is unchanged; boundary vertices are kept and may absorb interior neighbours.
//
// A collapse is accepted when the link condition holds, every new tet is positively oriented (exact),
// no new edge is longer than `max_edge_length` (so a later split does not undo it), and the worst
// mean ratio of the new tets is at least min(worst mean ratio of the tets they replace, min_quality).
// When both ends are interior, the direction that leaves the better worst tet is taken.
//
// Deterministic: candidates sorted by (length, sorted ids).
#include <array>
#include <cstdint>
#include <vector>

#include "core/mesh/tet_mesh.h"
#include "core/mesh/change_snapshot.h"
#include "core/ops/edge_sizing.h"

namespace advol {

struct ShortEdgeCollapseOptions {
  double min_quality = 0.2;  // mean ratio a collapse may go down to (never below what it replaces)
  int max_passes = 3;
};

struct ShortEdgeCollapseStats {
  long long passes = 0;
  long long short_edges = 0;  // candidates, summed over passes
  long long collapses = 0;
  long long refused_topology = 0, refused_inversion = 0, refused_quality = 0, refused_length = 0;
  long long skipped_boundary = 0;  // both ends on the boundary
  long long remembered = 0;  // refusals of the last call taken as standing (ShortEdgeCollapseMemory)
};

// What a call leaves for the next one on the same mesh (the loop collapses after every advance): the
// refusals that still stood when it ended and a snapshot of the mesh then. The next call counts a
// remembered refusal again without retrying it while neither end's star has changed (a verdict
// depends on those two stars alone), so its outcome is the same as without the memory.
// It also keeps the short edges as they were at the end, so that the next call finds them by
// looking only at the tets around vertices that changed (every other short edge is as it was).
struct ShortEdgeCollapseMemory {
  struct Refusal {
    std::uint64_t edge;  // lower id << 32 | higher id
    long long ShortEdgeCollapseStats::*counter;
  };
  struct Edge {
    double squared_length;
    std::array<int, 2> ends;  // lower id first
  };
  ChangeSnapshot snapshot{{kSizeScaleAttribute}};
  double min_length = 0, max_length = 0, min_quality = 0;  // what the refusals were made with
  std::vector<Refusal> refusals;
  bool knows_short_edges = false;
  std::vector<Edge> short_edges;  // in collapse order (shortest first, then by ids)
};

// Throws std::invalid_argument unless 0 < min_edge_length < max_edge_length, both finite.
ShortEdgeCollapseStats collapse_short_edges(TetMesh& mesh, double min_edge_length, double max_edge_length,
                                            const ShortEdgeCollapseOptions& options = {});
// The same with bounds per edge (both sizings must scale alike, e.g. from the same "size_scale").
ShortEdgeCollapseStats collapse_short_edges(TetMesh& mesh, const EdgeSizing& min_edge_length,
                                            const EdgeSizing& max_edge_length,
                                            const ShortEdgeCollapseOptions& options = {},
                                            ShortEdgeCollapseMemory* memory = nullptr);

}  // namespace advol
