#include "core/ops/longest_edge_bisection.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <tbb/parallel_sort.h>

#include "core/ops/edge_split.h"
#include "core/ops/tet_scan.h"

namespace advol {
namespace {

struct Candidate {
  double squared_length;
  std::array<int, 2> edge;  // sorted ids
  bool operator<(const Candidate& o) const {
    if (squared_length != o.squared_length) return squared_length > o.squared_length;
    return edge < o.edge;
  }
  bool operator==(const Candidate& o) const { return edge == o.edge; }
};

}  // namespace

LongestEdgeStats longest_edge_bisection(TetMesh& mesh, double max_edge_length, const LongestEdgeOptions& options) {
  return longest_edge_bisection(mesh, EdgeSizing(max_edge_length), options);
}

LongestEdgeStats longest_edge_bisection(TetMesh& mesh, const EdgeSizing& sizing, const LongestEdgeOptions& options,
                                        LongestEdgeMemory* memory) {
  const double max_edge_length = sizing.global();
  if (!(max_edge_length > 0) || !std::isfinite(max_edge_length))
    throw std::invalid_argument("longest_edge_bisection: max_edge_length must be positive and finite");
  LongestEdgeStats stats;
  // The edge most over its own bound (with one global bound: the longest edge), if over it.
  auto candidate_of = [&](int t, std::vector<Candidate>& found) {
    const Tet& v = mesh.tets[t];
    Candidate best{-1.0, {0, 0}};
    double best_excess = 0;
    for (const auto& e : kTetEdge) {
      Candidate c{(mesh.positions[v[e[0]]] - mesh.positions[v[e[1]]]).squaredNorm(),
                  {std::min(v[e[0]], v[e[1]]), std::max(v[e[0]], v[e[1]])}};
      const double bound = sizing.at(v[e[0]], v[e[1]]);
      const double excess = c.squared_length / (bound * bound);
      if (best.squared_length < 0 || excess > best_excess || (excess == best_excess && c < best)) {
        best = c;
        best_excess = excess;
      }
    }
    if (best_excess > 1) found.push_back(best);
  };
  // Tets that may hold a long edge: every live one, or (scan_all false) only those listed.
  bool scan_all = true;
  std::vector<int> listed;
  if (memory && memory->snapshot.taken() && memory->none_left && memory->max_length == max_edge_length) {
    const std::vector<char> changed = memory->snapshot.changed_vertices(mesh);
    listed = scan_live_tets<int>(mesh, [&](int t, std::vector<int>& found) {
      if (any_flagged(mesh.tets[t], changed)) found.push_back(t);
    });
    scan_all = false;
  }
  bool none_left = false;
  for (int pass = 0; pass < options.max_passes; ++pass) {
    std::vector<Candidate> candidates =
        scan_all ? scan_live_tets<Candidate>(mesh, candidate_of) : scan_listed_tets<Candidate>(mesh, listed, candidate_of);
    stats.scanned_tets += scan_all ? mesh.num_live_tets() : static_cast<long long>(listed.size());
    if (candidates.empty()) {
      none_left = true;
      break;
    }
    // Copies of one edge are equal in every field, so any sort orders the distinct ones alike.
    tbb::parallel_sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    stats.long_edges += static_cast<long long>(candidates.size());
    ++stats.passes;
    long long split_this_pass = 0;
    // A split replaces the tets around its edge and no others, so after a pass without refusals
    // only the tets it made can hold a long edge (a refused edge keeps its tets: scan them all).
    std::vector<int> made;
    bool refused = false;
    for (const Candidate& c : candidates) {
      // Earlier splits of this pass never remove another candidate edge: only the split edge goes.
      const OpResult r = split_edge(mesh, c.edge[0], c.edge[1]);
      if (!r) { ++stats.refused_splits; refused = true; continue; }
      ++split_this_pass;
      made.insert(made.end(), r.new_tets.begin(), r.new_tets.end());
    }
    stats.splits += split_this_pass;
    stats.new_vertices += split_this_pass;
    if (split_this_pass == 0) break;  // everything left is refused: stop rather than spin
    scan_all = refused;
    std::sort(made.begin(), made.end());  // a slot made twice (made, then split again) is scanned once
    made.erase(std::unique(made.begin(), made.end()), made.end());
    listed.swap(made);
  }
  if (memory) {
    memory->max_length = max_edge_length;
    memory->none_left = none_left;
    memory->snapshot.take(mesh);
  }
  return stats;
}

}  // namespace advol
