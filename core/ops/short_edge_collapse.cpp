#include "core/ops/short_edge_collapse.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include <tbb/parallel_sort.h>

#include "core/ops/edge_collapse.h"
#include "core/ops/tet_scan.h"
#include "core/ops/touch_clock.h"
#include "core/quality/tet_quality.h"

namespace advol {
namespace {

struct ShortEdge {
  double squared_length;
  std::array<int, 2> edge;  // sorted ids
  bool operator<(const ShortEdge& o) const {
    if (squared_length != o.squared_length) return squared_length < o.squared_length;
    return edge < o.edge;
  }
};

double mean_ratio(const TetMesh& m, const Tet& t) {
  return tet_mean_ratio(m.positions[t[0]], m.positions[t[1]], m.positions[t[2]], m.positions[t[3]]);
}

// The worst mean ratio a plan leaves.
double planned_worst(const TetMesh& m, const CollapsePlan& plan) {
  double worst = 1;
  for (const Tet& t : plan.new_tets) worst = std::min(worst, mean_ratio(m, t));
  return worst;
}

// Whether collapsing `remove` into `keep` would leave an edge longer than its bound (the edges from
// keep to the vertices of remove's star outside the edge's shell: those of the new tets). Checked
// before the plan, whose orientation tests cost more: most candidates fail it (sphere, l = 2%: two
// thirds of the refusals).
// `star` is m.vertex_star(remove).
bool collapse_too_long(const TetMesh& m, int keep, int remove, const EdgeSizing& max_length, const std::vector<int>& star) {
  for (int t : star) {
    const Tet& q = m.tets[t];
    if (std::find(q.begin(), q.end(), keep) != q.end()) continue;  // in the shell: vanishes
    for (int u : q) {
      if (u == remove) continue;
      const double bound = max_length.at(u, keep);
      if ((m.positions[u] - m.positions[keep]).squaredNorm() > bound * bound) return true;
    }
  }
  return false;
}

double replaced_worst(const TetMesh& m, const CollapsePlan& plan) {
  double worst = 1;
  for (int t : plan.old_tets) worst = std::min(worst, mean_ratio(m, m.tets[t]));
  return worst;
}

bool is_short(const TetMesh& mesh, int a, int b, const EdgeSizing& min_length, double* squared = nullptr) {
  const double sq = (mesh.positions[a] - mesh.positions[b]).squaredNorm();
  if (squared) *squared = sq;
  const double bound = min_length.at(a, b);
  return sq < bound * bound;
}

// The scan finds each edge once per tet around it (about five times), the copies equal in every
// field. Dropping them before the sort, bucketed by lower end (a counting sort, linear), leaves the
// sort a fifth of the items: it was 5% of a run.
std::vector<ShortEdge> without_copies(const std::vector<ShortEdge>& found, int num_vertices) {
  std::vector<int> first(num_vertices + 1, 0);
  for (const ShortEdge& e : found) ++first[e.edge[0] + 1];
  for (int v = 0; v < num_vertices; ++v) first[v + 1] += first[v];
  std::vector<ShortEdge> by_lower_end(found.size());
  std::vector<int> next(first.begin(), first.end() - 1);
  for (const ShortEdge& e : found) by_lower_end[next[e.edge[0]]++] = e;
  std::vector<ShortEdge> distinct;
  distinct.reserve(found.size() / 4 + 1);
  for (int v = 0; v < num_vertices; ++v) {
    const size_t bucket = distinct.size();  // a vertex has a handful of short edges: search linearly
    for (int k = first[v]; k < first[v + 1]; ++k) {
      const int other = by_lower_end[k].edge[1];
      if (std::none_of(distinct.begin() + bucket, distinct.end(), [&](const ShortEdge& e) { return e.edge[1] == other; }))
        distinct.push_back(by_lower_end[k]);
    }
  }
  return distinct;
}

// The short edges of the tets that hold a flagged vertex (of every tet without flags), each once,
// in collapse order.
std::vector<ShortEdge> short_edges(const TetMesh& mesh, const EdgeSizing& min_length, const std::vector<char>* flagged = nullptr) {
  std::vector<ShortEdge> out = scan_live_tets<ShortEdge>(mesh, [&](int t, std::vector<ShortEdge>& found) {
    const Tet& v = mesh.tets[t];
    if (flagged && !any_flagged(v, *flagged)) return;
    for (const auto& e : kTetEdge) {
      double sq;
      if (is_short(mesh, v[e[0]], v[e[1]], min_length, &sq))
        found.push_back({sq, {std::min(v[e[0]], v[e[1]]), std::max(v[e[0]], v[e[1]])}});
    }
  });
  std::vector<ShortEdge> distinct = without_copies(out, mesh.num_vertices());
  tbb::parallel_sort(distinct.begin(), distinct.end());
  return distinct;
}

// The short edges now, from those of an earlier moment (`known`, in collapse order) and the
// vertices changed since: the known ones with two unchanged ends stand as they were (a lost edge
// changed the tets around both its ends), and any other short edge has a changed end, so it is in a
// tet around a changed vertex. The same list as short_edges() over every tet.
std::vector<ShortEdge> short_edges_since(const TetMesh& mesh, const EdgeSizing& min_length,
                                         const std::vector<ShortEdge>& known, const std::vector<char>& changed) {
  std::vector<ShortEdge> kept;
  kept.reserve(known.size());
  for (const ShortEdge& e : known)
    if (!changed[e.edge[0]] && !changed[e.edge[1]]) kept.push_back(e);
  const std::vector<ShortEdge> fresh = short_edges(mesh, min_length, &changed);
  std::vector<ShortEdge> all;
  all.reserve(kept.size() + fresh.size());
  std::merge(kept.begin(), kept.end(), fresh.begin(), fresh.end(), std::back_inserter(all));
  // A kept edge found again (a changed vertex elsewhere in its tet) sits next to its copy.
  all.erase(std::unique(all.begin(), all.end(), [](const ShortEdge& x, const ShortEdge& y) { return x.edge == y.edge; }), all.end());
  return all;
}

// A refused collapse: when it was tried and which counter its refusal went to. Keyed by
// lower id << 32 | higher id.
struct Refused {
  std::uint64_t when;
  long long ShortEdgeCollapseStats::*counter;
};
using RefusedEdges = std::unordered_map<std::uint64_t, Refused>;

std::uint64_t edge_key(int a, int b) { return static_cast<std::uint64_t>(a) << 32 | static_cast<std::uint32_t>(b); }

// What a ShortEdgeCollapseMemory tells a new call.
struct Recalled {
  bool have_known = false;  // the short edges as of the last scan are `known`
  std::vector<ShortEdge> known;
  std::vector<char> changed_since_known;
  RefusedEdges refused;
};

Recalled recall(ShortEdgeCollapseMemory* memory, const TetMesh& mesh, double min_edge_length,
                double max_edge_length, double min_quality) {
  Recalled r;
  if (!memory) return r;
  if (memory->min_length != min_edge_length || memory->max_length != max_edge_length ||
      memory->min_quality != min_quality) {
    memory->snapshot.forget();  // made with other bounds: nothing it remembers holds
    memory->refusals.clear();
    memory->knows_short_edges = false;
  }
  if (!memory->snapshot.taken()) return r;
  // Refusals of the last call whose two stars are as they were then stand from the start (time 0:
  // any touch in this call is later).
  r.changed_since_known = memory->snapshot.changed_vertices(mesh);
  const std::vector<char> stale = ChangeSnapshot::stale_stars(mesh, r.changed_since_known);
  if (memory->knows_short_edges) {
    r.have_known = true;
    r.known.reserve(memory->short_edges.size());
    for (const auto& e : memory->short_edges) {
      const int a = memory->snapshot.vertex_now(mesh, e.ends[0]), b = memory->snapshot.vertex_now(mesh, e.ends[1]);
      if (a >= 0 && b >= 0) r.known.push_back({e.squared_length, {a, b}});
    }
  }
  for (const auto& refusal : memory->refusals) {
    // Ids as they are now (compact() keeps their order, so the lower end stays the lower).
    const int a = memory->snapshot.vertex_now(mesh, static_cast<int>(refusal.edge >> 32));
    const int b = memory->snapshot.vertex_now(mesh, static_cast<int>(refusal.edge & 0xffffffffULL));
    if (a < 0 || b < 0 || stale[a] || stale[b]) continue;
    r.refused[edge_key(a, b)] = {0, refusal.counter};
  }
  return r;
}

// Collapses a-b (a < b) in the direction whose worst new tet is best, if any keeps the boundary,
// the bounds and the manifold. Returns nullptr when it collapsed, else the counter of the refusal.
long long ShortEdgeCollapseStats::*try_collapse(TetMesh& mesh, int a, int b, const std::vector<char>& on_boundary,
                                                const EdgeSizing& max_length, double min_quality, TouchClock& clock,
                                                std::vector<int>& star) {
  const bool a_boundary = on_boundary[a], b_boundary = on_boundary[b];
  // (keep, remove) directions that leave the boundary alone: only an interior vertex goes.
  std::vector<std::array<int, 2>> directions;
  if (!b_boundary) directions.push_back({a, b});
  if (!a_boundary) directions.push_back({b, a});
  // Geometry first (cheap), then the link condition (costly) for the best plan only.
  struct Ranked { double worst; std::array<int, 2> direction; CollapsePlan plan; };
  std::vector<Ranked> acceptable;
  OpRefusal last_refusal = OpRefusal::kNone;
  bool too_long = false;
  for (const auto& d : directions) {
    mesh.vertex_star(d[1], star);
    if (collapse_too_long(mesh, d[0], d[1], max_length, star)) { too_long = true; continue; }
    CollapsePlan plan = plan_edge_collapse_geometry(mesh, d[0], d[1], {on_boundary[d[0]] != 0, on_boundary[d[1]] != 0}, star);
    if (!plan.feasible()) { last_refusal = plan.refusal; continue; }
    const double worst = planned_worst(mesh, plan);
    if (worst < std::min(replaced_worst(mesh, plan), min_quality)) continue;
    acceptable.push_back({worst, d, std::move(plan)});
  }
  // Best first; on a tie the first direction, as before the split into two phases.
  std::stable_sort(acceptable.begin(), acceptable.end(),
                   [](const Ranked& x, const Ranked& y) { return x.worst > y.worst; });
  const auto winner = std::find_if(acceptable.begin(), acceptable.end(), [&](const Ranked& r) {
    return collapse_keeps_manifold(mesh, r.direction[0], r.direction[1], r.plan);
  });
  if (winner != acceptable.end()) {
    clock.touch(mesh, winner->plan.old_tets);
    apply_edge_collapse(mesh, winner->plan);
    return nullptr;
  }
  if (!acceptable.empty()) return &ShortEdgeCollapseStats::refused_topology;
  if (too_long) return &ShortEdgeCollapseStats::refused_length;
  if (last_refusal == OpRefusal::kWouldInvert) return &ShortEdgeCollapseStats::refused_inversion;
  if (last_refusal != OpRefusal::kNone) return &ShortEdgeCollapseStats::refused_topology;
  return &ShortEdgeCollapseStats::refused_quality;
}

// Keeps, for the next call, the bounds, the refusals that still stand and the short edges at the end.
void remember(ShortEdgeCollapseMemory& memory, const TetMesh& mesh, double min_edge_length, double max_edge_length,
              double min_quality, const RefusedEdges& refused, const TouchClock& clock, bool knows_short_edges,
              const std::vector<ShortEdge>& short_edges) {
  memory.min_length = min_edge_length;
  memory.max_length = max_edge_length;
  memory.min_quality = min_quality;
  memory.refusals.clear();
  for (const auto& [key, r] : refused) {
    const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffULL);
    if (clock.untouched_since({a, b}, r.when)) memory.refusals.push_back({key, r.counter});
  }
  memory.knows_short_edges = knows_short_edges;
  memory.short_edges.clear();
  for (const ShortEdge& e : short_edges) memory.short_edges.push_back({e.squared_length, e.edge});
  memory.snapshot.take(mesh);
}

}  // namespace

ShortEdgeCollapseStats collapse_short_edges(TetMesh& mesh, double min_edge_length, double max_edge_length,
                                            const ShortEdgeCollapseOptions& o) {
  return collapse_short_edges(mesh, EdgeSizing(min_edge_length), EdgeSizing(max_edge_length), o);
}

ShortEdgeCollapseStats collapse_short_edges(TetMesh& mesh, const EdgeSizing& min_length,
                                            const EdgeSizing& max_length, const ShortEdgeCollapseOptions& o,
                                            ShortEdgeCollapseMemory* memory) {
  const double min_edge_length = min_length.global(), max_edge_length = max_length.global();
  if (!(min_edge_length > 0) || !(max_edge_length > min_edge_length) || !std::isfinite(max_edge_length))
    throw std::invalid_argument("collapse_short_edges: need 0 < min_edge_length < max_edge_length, finite");
  ShortEdgeCollapseStats s;
  // An edge whose collapse was refused is tried again only once a collapse touched one of its ends
  // (the verdict depends on the two stars alone); until then the same refusal is counted again.
  TouchClock clock(mesh.num_vertices());
  // The short edges as of the last scan and what changed since, when known (else: scan every tet).
  Recalled r = recall(memory, mesh, min_edge_length, max_edge_length, o.min_quality);
  if (memory && memory->snapshot.taken()) s.remembered = static_cast<long long>(r.refused.size());
  std::vector<int> star;  // the removed end's star, one buffer for every candidate
  bool ended_known = false;  // the short edges at the end are `known`, with nothing changed since
  for (int pass = 0; pass < o.max_passes; ++pass) {
    const std::vector<ShortEdge> candidates = r.have_known ? short_edges_since(mesh, min_length, r.known, r.changed_since_known)
                                                           : short_edges(mesh, min_length);
    const std::uint64_t scanned_at = clock.now();
    r.known = candidates;
    r.have_known = true;
    if (candidates.empty()) {
      ended_known = true;
      break;
    }
    ++s.passes;
    s.short_edges += static_cast<long long>(candidates.size());
    const long long before = s.collapses;
    // Only interior vertices are removed, so the boundary's vertex set holds for the whole pass.
    const std::vector<char> on_boundary = mesh.boundary_vertex_flags();
    for (const ShortEdge& c : candidates) {
      const int a = c.edge[0], b = c.edge[1];
      if (mesh.vertex_tet[a] == kNoTet || mesh.vertex_tet[b] == kNoTet) continue;  // removed this pass
      if (!is_short(mesh, a, b, min_length)) continue;
      if (on_boundary[a] && on_boundary[b]) { ++s.skipped_boundary; continue; }
      const std::uint64_t key = edge_key(a, b);
      if (const auto it = r.refused.find(key); it != r.refused.end() && clock.untouched_since({a, b}, it->second.when)) {
        ++(s.*(it->second.counter));
        continue;
      }
      const std::uint64_t when = clock.now();
      const auto refusal = try_collapse(mesh, a, b, on_boundary, max_length, o.min_quality, clock, star);
      if (!refusal) {
        ++s.collapses;
        continue;
      }
      ++(s.*refusal);
      r.refused[key] = {when, refusal};
    }
    if (s.collapses == before) {
      ended_known = true;
      break;
    }
    r.changed_since_known = clock.touched_after(scanned_at, mesh.num_vertices());
  }
  if (memory) {
    // The short edges at the end: the last scan's, or (after collapses in the last pass allowed)
    // brought up to date around the vertices they touched.
    if (r.have_known && !ended_known) r.known = short_edges_since(mesh, min_length, r.known, r.changed_since_known);
    remember(*memory, mesh, min_edge_length, max_edge_length, o.min_quality, r.refused, clock, r.have_known, r.known);
  }
  return s;
}

}  // namespace advol
