#include "core/ops/red_refinement.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <vector>

#include "core/ops/edge_split.h"
#include "core/ops/flips.h"
#include "core/ops/local_topology.h"
#include "core/quality/tet_quality.h"

namespace advol {
namespace {

using Edge = std::array<int, 2>;
using Face = std::array<int, 3>;

Edge edge_key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

// A corner-to-midpoint edge to flip to the midpoint edge cd.
struct PendingFlip {
  int corner, mid, c, d;
  int last_count = -1;  // tets around the edge at the previous attempt
};

double squared_length(const TetMesh& mesh, int a, int b) {
  return (mesh.positions[a] - mesh.positions[b]).squaredNorm();
}

class RedPass {
 public:
  RedPass(TetMesh& mesh, const RedRefineOptions& options, RedRefineStats& stats)
      : mesh_(mesh), options_(options), stats_(stats) {}

  // Returns false when no edge was long (nothing to do).
  bool run(double max_edge_length) {
    if (!find_refined_tets(max_edge_length * max_edge_length)) return false;
    split_all_edges();
    repair_faces();
    if (options_.shortest_octahedron_diagonal) shorten_diagonals();
    return true;
  }

 private:
  bool find_refined_tets(double max_squared) {
    std::vector<Edge> long_edges;
    std::vector<int> others;  // live tets with no long edge
    const std::vector<double>* active = mesh_.vertex_attributes.find("active");
    const auto is_active = [&](int v) { return active && (*active)[v] > 0; };
    for (int t = 0; t < mesh_.tet_slots(); ++t) {
      if (!mesh_.alive(t)) continue;
      const Tet& v = mesh_.tets[t];
      bool refined = false;
      if (options_.scope == RedScope::kAllLongEdges) {
        for (const auto& e : kTetEdge) {
          if (squared_length(mesh_, v[e[0]], v[e[1]]) > max_squared) {
            long_edges.push_back(edge_key(v[e[0]], v[e[1]]));
            refined = true;
          }
        }
      } else {
        // The edges of this tet's boundary faces: long, with an active end.
        for (int f = 0; f < 4; ++f) {
          if (!mesh_.is_boundary_face(t, f)) continue;
          for (int k = 0; k < 3; ++k) {
            const int a = v[kTetFace[f][k]], b = v[kTetFace[f][(k + 1) % 3]];
            if ((is_active(a) || is_active(b)) && squared_length(mesh_, a, b) > max_squared) {
              long_edges.push_back(edge_key(a, b));
              refined = true;
            }
          }
        }
      }
      if (refined) corners_.push_back(v); else others.push_back(t);
    }
    std::sort(long_edges.begin(), long_edges.end());
    long_edges.erase(std::unique(long_edges.begin(), long_edges.end()), long_edges.end());
    stats_.long_edges += static_cast<long long>(long_edges.size());
    if (long_edges.empty()) return false;

    for (const Tet& v : corners_) add_edges(v);
    sort_split_edges();
    if (options_.closure_min_split_edges > 0) close_pattern(others);
    stats_.refined_tets += static_cast<long long>(corners_.size());
    return true;
  }

  void add_edges(const Tet& v) {
    for (const auto& e : kTetEdge) split_edges_.push_back(edge_key(v[e[0]], v[e[1]]));
  }
  void sort_split_edges() {
    std::sort(split_edges_.begin(), split_edges_.end());
    split_edges_.erase(std::unique(split_edges_.begin(), split_edges_.end()), split_edges_.end());
  }

  // A tet that would get at least closure_min_split_edges of its edges split is refined red too,
  // until no more tets qualify.
  void close_pattern(std::vector<int> others) {
    bool changed = true;
    while (changed) {
      changed = false;
      std::vector<int> still;
      for (int t : others) {
        const Tet& v = mesh_.tets[t];
        int split = 0;
        for (const auto& e : kTetEdge)
          split += std::binary_search(split_edges_.begin(), split_edges_.end(), edge_key(v[e[0]], v[e[1]]));
        if (split >= options_.closure_min_split_edges) {
          corners_.push_back(v);
          add_edges(v);
          changed = true;
        } else {
          still.push_back(t);
        }
      }
      if (changed) sort_split_edges();
      others.swap(still);
    }
  }

  void split_all_edges() {
    for (const Edge& e : split_edges_) {
      const OpResult r = split_edge(mesh_, e[0], e[1]);
      if (!r) { ++stats_.refused_splits; continue; }
      ++stats_.splits;
      ++stats_.new_vertices;
      midpoint_[e] = r.new_vertex;
    }
  }

  int mid(int a, int b) const {
    auto it = midpoint_.find(edge_key(a, b));
    return it == midpoint_.end() ? -1 : it->second;
  }

  void repair_faces() {
    std::vector<Face> faces;
    for (const Tet& v : corners_)
      for (int i = 0; i < 4; ++i) {
        Face f{v[kTetFace[i][0]], v[kTetFace[i][1]], v[kTetFace[i][2]]};
        std::sort(f.begin(), f.end());
        faces.push_back(f);
      }
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());

    std::vector<PendingFlip> pending;
    for (const Face& f : faces) {
      const int x = f[0], p = f[1], q = f[2];
      const int m_xp = mid(x, p), m_xq = mid(x, q), m_pq = mid(p, q);
      if (m_xp < 0 || m_xq < 0 || m_pq < 0) continue;  // a split was refused
      const PendingFlip candidates[3] = {{x, m_pq, m_xp, m_xq}, {p, m_xq, m_xp, m_pq}, {q, m_xp, m_xq, m_pq}};
      for (const PendingFlip& c : candidates)
        if (edge_exists(mesh_, c.mid, c.corner)) { pending.push_back(c); break; }
    }

    // Rounds over the postponed flips. Each round tries the edges with the fewest tets first (ties
    // in sorted-face order), so an edge that a flip of the previous round made flippable goes
    // before the edges waiting for it, and those see their count drop on this attempt.
    while (!pending.empty()) {
      std::vector<std::pair<size_t, size_t>> by_count;  // (tets around the edge now, index)
      by_count.reserve(pending.size());
      for (size_t i = 0; i < pending.size(); ++i)
        by_count.push_back({mesh_.edge_shell(pending[i].mid, pending[i].corner).size(), i});
      std::sort(by_count.begin(), by_count.end());
      std::vector<PendingFlip> ordered;
      ordered.reserve(pending.size());
      for (const auto& entry : by_count) ordered.push_back(pending[entry.second]);
      pending.swap(ordered);
      std::vector<PendingFlip> later;
      bool flipped_any = false;
      for (PendingFlip p : pending) {
        const EdgeRing er = edge_ring(mesh_, p.mid, p.corner);
        if (!er.ok) {
          if (edge_exists(mesh_, p.mid, p.corner)) ++stats_.unflippable;  // not a manifold fan
          continue;  // otherwise the edge is gone already
        }
        const int count = static_cast<int>(er.tets.size());
        if (er.closed ? count == 4 : count == 2) {
          const OpResult r = er.closed ? flip_44(mesh_, p.corner, p.mid, p.c, p.d)
                                       : flip_22(mesh_, p.corner, p.mid, p.c, p.d, options_.coplanarity_tolerance);
          if (r) {
            ++(er.closed ? stats_.flips_44 : stats_.flips_22);
            flipped_any = true;
            continue;
          }
        }
        if (options_.retry_while_progress || p.last_count < 0 || count < p.last_count) {
          p.last_count = count;
          ++stats_.postponed;
          later.push_back(p);
        } else {
          ++stats_.unflippable;
        }
      }
      if (options_.retry_while_progress && !flipped_any) {
        // A whole round without a flip: nothing will change any more.
        stats_.unflippable += static_cast<long long>(later.size());
        stats_.postponed -= static_cast<long long>(later.size());
        later.clear();
      }
      pending.swap(later);
    }
  }

  void shorten_diagonals() {
    for (const Tet& v : corners_) {
      // The three diagonals of the inner octahedron join midpoints of opposite edges.
      const int pairs[3][4] = {{v[0], v[1], v[2], v[3]}, {v[0], v[2], v[1], v[3]}, {v[0], v[3], v[1], v[2]}};
      Edge diag[3];
      bool complete = true;
      for (int k = 0; k < 3; ++k) {
        diag[k] = {mid(pairs[k][0], pairs[k][1]), mid(pairs[k][2], pairs[k][3])};
        if (diag[k][0] < 0 || diag[k][1] < 0) complete = false;
      }
      if (!complete) continue;
      int current = -1;
      for (int k = 0; k < 3 && current < 0; ++k)
        if (edge_exists(mesh_, diag[k][0], diag[k][1])) current = k;
      if (current < 0) continue;  // the pattern was not completed (unflippable faces)
      // Shortest diagonal; lengths equal up to rounding are ties, broken by the better worst
      // shape of the four octahedron tets (the octahedron's edges are the same for every
      // diagonal, only the volumes tell them apart), then by keeping the current one.
      double length[3];
      for (int k = 0; k < 3; ++k) length[k] = squared_length(mesh_, diag[k][0], diag[k][1]);
      const double shortest = *std::min_element(length, length + 3);
      int best = -1;
      double best_quality = 0;
      for (int k : {current, (current + 1) % 3, (current + 2) % 3}) {
        if (length[k] > shortest * (1 + 1e-12)) continue;
        const double q = octahedron_quality(diag[k], diag[(k + 1) % 3], diag[(k + 2) % 3]);
        if (best < 0 || q > best_quality) { best = k; best_quality = q; }
      }
      if (best == current) continue;
      if (flip_44(mesh_, diag[current][0], diag[current][1], diag[best][0], diag[best][1]))
        ++stats_.diagonal_flips;
    }
  }

  // Worst scaled Jacobian of the four tets around diagonal d, whose link is the 4-cycle
  // (e0, f0, e1, f1) made of the two other diagonals' ends. Orientation does not matter here.
  double octahedron_quality(const Edge& d, const Edge& e, const Edge& f) const {
    const int ring[4] = {e[0], f[0], e[1], f[1]};
    double worst = 1e300;
    for (int k = 0; k < 4; ++k) {
      const Vec3& p0 = mesh_.positions[d[0]];
      const Vec3& p1 = mesh_.positions[d[1]];
      const Vec3& p2 = mesh_.positions[ring[k]];
      const Vec3& p3 = mesh_.positions[ring[(k + 1) % 4]];
      worst = std::min(worst, std::abs(tet_scaled_jacobian(p0, p1, p2, p3)));
    }
    return worst;
  }

  TetMesh& mesh_;
  const RedRefineOptions& options_;
  RedRefineStats& stats_;
  std::vector<Tet> corners_;       // vertices of the refined tets, before the splits
  std::vector<Edge> split_edges_;  // sorted: every edge of every refined tet
  std::map<Edge, int> midpoint_;   // split edge -> its new vertex
};

// kActiveFront's second step: interior edges longer than l with at least one boundary end, split
// at their midpoints in sorted order (a split removes only its own edge, so the list stays valid).
long long split_long_interior_edges_at_boundary(TetMesh& mesh, double max_edge_length) {
  const std::vector<char> on_boundary = mesh.boundary_vertex_flags();
  const double max_squared = max_edge_length * max_edge_length;
  std::vector<Edge> long_edges;
  for (int t = 0; t < mesh.tet_slots(); ++t) {
    if (!mesh.alive(t)) continue;
    const Tet& v = mesh.tets[t];
    for (const auto& e : kTetEdge)
      if ((on_boundary[v[e[0]]] || on_boundary[v[e[1]]]) && squared_length(mesh, v[e[0]], v[e[1]]) > max_squared)
        long_edges.push_back(edge_key(v[e[0]], v[e[1]]));
  }
  std::sort(long_edges.begin(), long_edges.end());
  long_edges.erase(std::unique(long_edges.begin(), long_edges.end()), long_edges.end());
  long long splits = 0;
  for (const Edge& e : long_edges) {
    const EdgeRing ring = edge_ring(mesh, e[0], e[1]);
    if (!ring.ok || !ring.closed) continue;  // a boundary edge: the red pass's business
    if (split_edge(mesh, e[0], e[1])) ++splits;
  }
  return splits;
}

}  // namespace

RedRefineStats red_refine_long_edges(TetMesh& mesh, double max_edge_length, const RedRefineOptions& options) {
  if (!(max_edge_length > 0) || !std::isfinite(max_edge_length))
    throw std::invalid_argument("red_refine_long_edges: max_edge_length must be positive and finite");
  if (options.max_passes < 0) throw std::invalid_argument("red_refine_long_edges: max_passes must be >= 0");
  if (options.closure_min_split_edges < 0 || options.closure_min_split_edges > 6)
    throw std::invalid_argument("red_refine_long_edges: closure_min_split_edges must be in 0..6");
  RedRefineStats stats;
  for (int pass = 0; pass < options.max_passes; ++pass) {
    RedPass red(mesh, options, stats);
    const bool refined = red.run(max_edge_length);
    long long interior = 0;
    if (options.scope == RedScope::kActiveFront) interior = split_long_interior_edges_at_boundary(mesh, max_edge_length);
    stats.interior_splits += interior;
    stats.splits += interior;
    if (!refined && interior == 0) break;
    ++stats.passes;
  }
  return stats;
}

}  // namespace advol
