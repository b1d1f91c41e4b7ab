#include "core/advance/reach_target.h"

#include <algorithm>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "core/advance/boundary_edge_splits.h"
#include "core/advance/worst_tet_relaxation.h"
#include "core/ops/edge_sizing.h"
#include "core/ops/edge_split.h"

namespace advol {

std::vector<int> faces_away(const TetMesh& mesh, const BoundaryIndex& boundary, const ClosestPointQuery& closest,
                            double distance) {
  std::vector<int> away;
  for (int f = 0; f < boundary.num_faces(); ++f) {
    const Tri& t = boundary.face(f);
    if (closest.closest(centroid(mesh.positions, t)).distance > distance) away.push_back(f);
  }
  return away;
}

namespace {

// The longest edge of every boundary face whose centroid is farther than `distance` from T; with
// corner_reach > 0, only of those whose corners are all within corner_reach (times the local size)
// of T.
std::set<std::pair<int, int>> edges_of_far_faces(const TetMesh& mesh, const BoundaryIndex& boundary,
                                                 const ClosestPointQuery& closest, double distance,
                                                 double corner_reach = 0) {
  const EdgeSizing local(1.0, mesh);
  std::set<std::pair<int, int>> edges;
  for (int f : faces_away(mesh, boundary, closest, distance)) {
    const Tri& t = boundary.face(f);
    if (corner_reach > 0 && std::any_of(t.begin(), t.end(), [&](int u) {
          return closest.closest(mesh.positions[u]).distance > corner_reach * local.at_vertex(u);
        }))
      continue;
    int longest = 0;
    double length = -1;
    for (int k = 0; k < 3; ++k) {
      const double len = (mesh.positions[t[k]] - mesh.positions[t[(k + 1) % 3]]).squaredNorm();
      if (len > length) { length = len; longest = k; }
    }
    const int a = t[longest], b = t[(longest + 1) % 3];
    edges.insert({std::min(a, b), std::max(a, b)});
  }
  return edges;
}

// Splits each edge at the point of T closest to its midpoint (core/advance/boundary_edge_splits.h).
long long split_edges_onto_target(TetMesh& mesh, const MoveGuard& guard, const ClosestPointQuery& closest,
                                  const std::set<std::pair<int, int>>& edges, const BoundaryProjection& floor) {
  return split_boundary_edges(mesh, guard, edges, floor, [&](int a, int b) {
    return std::optional<Vec3>(closest.closest(0.5 * (mesh.positions[a] + mesh.positions[b])).point);
  });
}

// A smoother pass under the pull's rule: no tet may fall under the floors, or under its own shape
// where it was under them already. Why: the smoother lowers a star's energy, not its worst tet, and
// unchecked it undid the floors here (bird, l = 2%: min SJ 0.238 -> 0.186; mouse 0.174 -> 0.129).
// The vertices of an offending tet go back where they were (guarded); if some tet still offends, the
// whole pass is undone, which is always valid: the tets are the same and the positions are those of
// the valid mesh before the pass.
void smooth_keeping_floor(TetMesh& mesh, MoveGuard& guard, Smoother& smoother, const BoundaryProjection& floors) {
  const std::vector<Vec3> before = mesh.positions;
  std::vector<FloorShape> was(mesh.tet_slots());
  for (int t = 0; t < mesh.tet_slots(); ++t)
    if (mesh.alive(t)) was[t] = floor_shape(mesh, t, -1, Vec3::Zero(), floors);
  smoother.smooth(mesh, guard);
  auto offending = [&] {
    std::vector<int> out;
    for (int t = 0; t < mesh.tet_slots(); ++t)
      if (mesh.alive(t) && !keeps_floor(was[t], floor_shape(mesh, t, -1, Vec3::Zero(), floors), floors)) out.push_back(t);
    return out;
  };
  for (int attempt = 0; attempt < 3; ++attempt) {
    const std::vector<int> bad = offending();
    if (bad.empty()) return;
    for (int t : bad)
      for (int u : mesh.tets[t])
        if (mesh.positions[u] != before[u]) guard.place(u, before[u], TargetCheck::kNone);
  }
  if (offending().empty()) return;
  mesh.positions = before;
  guard.rebuild();
}

// The step both second tries share: v goes to `target` as far as the guard alone allows, then the
// tets around it (those touching its star) are relaxed (core/advance/worst_tet_relaxation.h). True if
// v ends within `reach` of T and every tet the relaxed vertices touch keeps the floor rule, against
// its shape before the move or, with absolute_floors, outright. The caller puts the mesh back if not.
bool pull_and_relax(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest, int v, const Vec3& target,
                    double reach, const WorstTetRelaxation& relaxation, bool absolute_floors) {
  const BoundaryProjection& floors = relaxation.floors;
  const std::vector<int> around = tets_touching(mesh, mesh.vertex_star(v));
  const std::vector<int> checked = tets_touching(mesh, around);
  std::vector<FloorShape> before(checked.size());  // a default shape makes the floors absolute
  if (!absolute_floors)
    for (size_t i = 0; i < checked.size(); ++i) before[i] = floor_shape(mesh, checked[i], -1, Vec3::Zero(), floors);
  if (guard.move(v, target, TargetCheck::kNone) == MoveOutcome::kUndone) return false;
  if (closest.closest(mesh.positions[v]).distance > reach) return false;
  relax_worst_tets_among(mesh, guard, closest, around, relaxation);
  for (size_t i = 0; i < checked.size(); ++i)
    if (!keeps_floor(before[i], floor_shape(mesh, checked[i], -1, Vec3::Zero(), floors), floors)) return false;
  return true;
}

// pull_and_relax with floors against the tets' shapes before; the mesh is put back if it fails.
bool pull_or_put_back(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest, int v, const Vec3& target,
                      double reach, const WorstTetRelaxation& relaxation) {
  const TetMesh snapshot = mesh;
  if (pull_and_relax(mesh, guard, closest, v, target, reach, relaxation, false)) return true;
  mesh = snapshot;
  guard.rebuild();
  return false;
}

WorstTetRelaxation relaxation_for(const ReachTargetOptions& o) {
  WorstTetRelaxation relaxation;
  relaxation.floors = o.pull;
  relaxation.max_face_distance = o.relax_face_distance;
  return relaxation;
}

// A vertex the floored pull left away from T gets a second try (pull_and_relax, floors against the
// tets' shapes before); otherwise the mesh is put back.
long long pull_with_relaxation(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest,
                               const ReachTargetOptions& o) {
  const EdgeSizing local(1.0, mesh);  // still valid after a put-back (AttributeStore's assignment)
  const WorstTetRelaxation relaxation = relaxation_for(o);
  long long kept = 0;
  const std::vector<int> boundary_vertices = guard.boundary().boundary_vertices();  // a copy: rebuilds below
  for (int v : boundary_vertices) {
    const ClosestPoint c = closest.closest(mesh.positions[v]);
    const double reach = o.pull.min_distance * local.at_vertex(v);
    if (c.distance <= reach || c.distance > o.pull.max_distance * local.at_vertex(v)) continue;
    kept += pull_or_put_back(mesh, guard, closest, v, c.point, reach, relaxation);
  }
  return kept;
}

// The corners of the faces still away from T that are off T themselves (farther than corner_distance
// times their local length scale, but too near for the pull, which leaves alone what is within its
// min_distance) are pulled onto T by pull_and_relax, floors against the tets' shapes before, each
// kept if it ends at no more than half its distance; otherwise the mesh is put back. The split below
// cannot bring a face's middle onto T while its corners are off it (femur, l = 2%: its one face away
// from T, 0.36 l, had corners 0.16 and 0.21 l from T).
long long pull_corners_of_far_faces(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest,
                                    const ReachTargetOptions& o) {
  const EdgeSizing local(1.0, mesh);  // still valid after a put-back (AttributeStore's assignment)
  const WorstTetRelaxation relaxation = relaxation_for(o);
  const BoundaryIndex& boundary = guard.boundary();
  std::set<int> corners;
  for (int f : faces_away(mesh, boundary, closest, o.face_distance))
    for (int u : boundary.face(f))
      if (closest.closest(mesh.positions[u]).distance > o.corner_distance * local.at_vertex(u)) corners.insert(u);
  long long kept = 0;
  for (int v : corners) {  // ids hold: pulls and put-backs move vertices, never renumber them
    const ClosestPoint c = closest.closest(mesh.positions[v]);
    // An earlier pull's relaxation may have brought it there.
    if (c.distance <= o.corner_distance * local.at_vertex(v)) continue;
    kept += pull_or_put_back(mesh, guard, closest, v, c.point, 0.5 * c.distance, relaxation);
  }
  return kept;
}

// A face still away from T after the rounds, whose edge's split onto T failed the floors (T curves
// tighter than l under it: the new vertex flattens the tets below), gets a second try like a
// straggler: its longest edge is split at the midpoint and the new vertex goes onto T by
// pull_and_relax, with absolute floors (most of the tets are new); otherwise the mesh is put back.
// Only faces with every corner on T: beside a vertex frozen away from T the splits only add vertices
// (tables at l = 2%: 220-300 kept each, mean SJ 0.60 -> 0.58, none of those faces brought to T).
long long split_with_relaxation(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest,
                                const ReachTargetOptions& o) {
  const WorstTetRelaxation relaxation = relaxation_for(o);
  long long kept = 0;
  const std::set<std::pair<int, int>> edges =
      edges_of_far_faces(mesh, guard.boundary(), closest, o.face_distance, o.pull.min_distance);
  for (const auto& [a, b] : edges) {
    if (mesh.edge_shell(a, b).empty()) continue;  // no longer an edge: an earlier split here cut it
    const Vec3 target = closest.closest(0.5 * (mesh.positions[a] + mesh.positions[b])).point;
    const TetMesh snapshot = mesh;
    const OpResult split = split_edge(mesh, a, b);
    if (!split.applied) continue;
    const int v = split.new_vertex;
    guard.rebuild();
    const double reach = o.pull.min_distance * EdgeSizing(1.0, mesh).at_vertex(v);
    if (pull_and_relax(mesh, guard, closest, v, target, reach, relaxation, true)) { ++kept; continue; }
    mesh = snapshot;
    guard.rebuild();
  }
  return kept;
}

}  // namespace

ReachTargetStats reach_target(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest, Smoother& smoother,
                              const ReachTargetOptions& o) {
  ReachTargetStats stats;
  for (int round = 0; round < o.rounds; ++round) {
    MoveStats moved = project_boundary_onto_target(mesh, guard, closest, o.pull);
    long long splits = 0;
    if (o.face_distance > 0) {
      const double distance = o.chord_split_distance > 0 ? std::min(o.face_distance, o.chord_split_distance) : o.face_distance;
      splits = split_edges_onto_target(mesh, guard, closest,
                                       edges_of_far_faces(mesh, guard.boundary(), closest, distance), o.pull);
      mesh.compact();  // drops the probe vertex too
      guard.rebuild();
    }
    stats.pulls += moved;
    stats.face_splits += splits;
    if (moved.accepted + moved.bisected == 0 && splits == 0) break;
    smooth_keeping_floor(mesh, guard, smoother, o.pull);
  }
  if (o.relax_stragglers) stats.relaxed_pulls = pull_with_relaxation(mesh, guard, closest, o);
  if (o.relax_stragglers && o.face_distance > 0 && o.corner_distance > 0)
    stats.relaxed_pulls += pull_corners_of_far_faces(mesh, guard, closest, o);
  // The halves of a split face may still be away from T: split again while splits are kept.
  for (int round = 0; round < o.rounds && o.relax_stragglers && o.face_distance > 0; ++round) {
    const long long kept = split_with_relaxation(mesh, guard, closest, o);
    stats.relaxed_splits += kept;
    if (kept == 0) break;
  }
  return stats;
}

}  // namespace advol
