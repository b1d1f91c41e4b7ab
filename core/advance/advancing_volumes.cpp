#include "core/advance/advancing_volumes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "core/ops/quality_flips.h"
#include "core/ops/red_subdivision.h"
#include "core/quality/mesh_quality.h"

namespace advol {
namespace {

using Clock = std::chrono::steady_clock;

// Per vertex: iterations in a row without progress (the freeze rule below; advance_direction reads it).
constexpr const char* kStalledIterations = "stalled_iterations";
// Per vertex: 1 if T refused its last advance (advance_fronts; the reflex crease snap reads it).
constexpr const char* kHeldByTarget = "held_by_target";
// Per vertex: 1 once it has been snapped onto a reflex crease (each vertex is, at most once: the
// snap point may lie just over d from T where a third face is near, and a vertex snapped back there
// every time the smoothing drew it off, a little nearer T each time, would never freeze).
constexpr const char* kReflexSnapped = "reflex_snapped";
// A converged mesh fills at least this fraction of T's volume (see the verdict at the end).
constexpr double kMinFillFraction = 0.5;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Mean length of the boundary edges at v: the local size that bounds a safe step.
double mean_boundary_edge(const TetMesh& mesh, const BoundaryIndex& boundary, int v) {
  const std::vector<int> ring = boundary.boundary_neighbours(v);
  double sum = 0;
  for (int u : ring) sum += (mesh.positions[u] - mesh.positions[v]).norm();
  return ring.empty() ? 0.0 : sum / static_cast<double>(ring.size());
}

// T's reflex creases, for the advance's snap (AdvanceOptions::reflex_snap_after_stalled_iterations).
struct ReflexCreases {
  const SurfaceFeatures& features;
  const CreaseQuery& query;
};

// Moves every vertex of every front one after another along its normal (thesis 3.3), toward T where
// it has stalled (advance_direction), or onto a reflex crease's inward offset where T has held it
// back next to one (reflex_crease_destination; those moves are also summed in `snap_stats`).
MoveStats advance_fronts(TetMesh& mesh, MoveGuard& guard, const std::vector<std::vector<int>>& fronts,
                         const std::vector<VertexActivity>& activity, const ClosestPointQuery& closest,
                         const ReflexCreases& reflex, const AdvanceOptions& o, MoveStats& snap_stats) {
  MoveStats stats;
  const EdgeSizing local(1.0, mesh);  // where the local target length is shorter, so is the longest step
  const std::vector<double>* stalled = mesh.vertex_attributes.find(kStalledIterations);
  const bool snaps = o.reflex_snap_after_stalled_iterations > 0 && !reflex.query.empty();
  std::vector<double>* held_by_target = snaps ? &mesh.vertex_attributes.get_or_add(kHeldByTarget) : nullptr;
  std::vector<double>* snapped = snaps ? &mesh.vertex_attributes.get_or_add(kReflexSnapped) : nullptr;
  BoundaryProjection floors;
  floors.min_scaled_jacobian = o.advance_min_scaled_jacobian;
  floors.max_halvings = o.guard.max_bisections;
  for (const auto& front : fronts) {
    // Directions and steps are taken from the front as it stands before any of its vertices moves:
    // normals recomputed after each neighbour's move would feed back and wrinkle the front.
    std::vector<Vec3> destination(front.size());
    std::vector<char> snap(front.size(), 0);
    for (size_t k = 0; k < front.size(); ++k) {
      const int v = front[k];
      const double stalls = stalled ? (*stalled)[v] : 0.0;
      if (snaps && stalls >= o.reflex_snap_after_stalled_iterations && (*held_by_target)[v] != 0 && (*snapped)[v] == 0) {
        const double scale = local.at_vertex(v);
        if (const std::optional<Vec3> to = reflex_crease_destination(mesh.positions[v], reflex.features, reflex.query,
                                                                     o.reflex_snap_reach * o.target_edge_length * scale,
                                                                     o.inactive_threshold * scale)) {
          destination[k] = *to;
          snap[k] = 1;
          continue;
        }
      }
      const Vec3 n = advance_direction(mesh, guard.boundary(), closest, v, stalls, o.toward_target_after_stalled_iterations);
      double step = o.speed_factor * activity[v].distance;
      if (o.max_step > 0) step = std::min(step, o.max_step * local.at_vertex(v));
      if (o.max_step_local > 0) step = std::min(step, o.max_step_local * mean_boundary_edge(mesh, guard.boundary(), v));
      destination[k] = mesh.positions[v] + step * n;
    }
    for (size_t k = 0; k < front.size(); ++k) {
      const int v = front[k];
      if (destination[k] == mesh.positions[v]) { ++stats.undone; continue; }
      const long long crossings_before = guard.refusals().target_crossing;
      MoveStats move;
      const MoveOutcome outcome = move_keeping_floor(mesh, guard, v, destination[k], floors, TargetCheck::kNoCrossing, move);
      stats += move;
      if (snap[k]) snap_stats += move;
      const bool held = outcome != MoveOutcome::kAccepted && guard.refusals().target_crossing > crossings_before;
      if (held_by_target) (*held_by_target)[v] = held;
      if (snap[k]) (*snapped)[v] = 1;
      // Held back by T itself (a crease or a narrow passage of T over the umbrella): the front needs
      // smaller faces here to follow T, so halve the local size, down to 2^-levels of l.
      if (o.blocked_refinement_levels > 0 && held) {
        std::vector<double>& scale = mesh.vertex_attributes.get_or_add(kSizeScaleAttribute, 1.0);
        scale[v] = std::max(std::ldexp(1.0, -o.blocked_refinement_levels), 0.5 * scale[v]);
      }
    }
  }
  return stats;
}

// The loop's options under coarse to fine: every length the advance is judged by, k times l.
AdvanceOptions coarse_loop_options(const AdvanceOptions& o, double k) {
  AdvanceOptions loop = o;
  loop.target_edge_length *= k;
  loop.inactive_threshold *= k;
  loop.max_step *= k;
  return loop;
}

// The boundary flips' options from the run's, with the bound on the new faces' distance to T.
BoundaryFlipOptions boundary_flip_options(const AdvanceOptions& o, double max_face_distance) {
  BoundaryFlipOptions f;
  f.max_normal_angle_deg = o.boundary_flip_angle_deg;
  f.accept_mean_ratio = o.boundary_flip_accept_mean_ratio;
  f.max_face_distance = max_face_distance;
  return f;
}

// Lowers every vertex's local length to the sizing field's value where the vertex now is.
void apply_sizing(TetMesh& mesh, const SizingField& sizing) {
  std::vector<double>& scale = mesh.vertex_attributes.get_or_add(kSizeScaleAttribute, 1.0);
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (mesh.vertex_tet[v] != kNoTet) scale[v] = std::min(scale[v], sizing.scale_at(mesh.positions[v]));
}

// `since` is when the previous stage's record was taken; it moves to now (after this record's own pass).
void record_stage(AdvanceResult& result, Clock::time_point& since_previous, const char* stage) {
  const MeshQualityBrief q = mesh_quality_brief(result.mesh);
  result.end_stages.push_back({stage, q.min_sj, q.min_dihedral_deg, since(since_previous)});
  since_previous = Clock::now();
}

}  // namespace

bool final_round_settled(const std::vector<RoundQuality>& rounds, double min_gain) {
  if (rounds.size() < 2) return false;
  const RoundQuality& before = rounds[rounds.size() - 2];
  const RoundQuality& after = rounds.back();
  return std::abs(after.mean_scaled_jacobian - before.mean_scaled_jacobian) < min_gain &&
         std::abs(after.min_scaled_jacobian - before.min_scaled_jacobian) < 1e-3 &&
         std::abs(after.min_dihedral_deg - before.min_dihedral_deg) < 0.1;
}

AdvanceResult advance_volumes(const AdvanceInputs& in, const AdvanceOptions& o, IterationObserver* observer) {
  double level = std::max(1.0, o.coarse_factor);  // the loop's lengths are level x l, now
  auto sizing_at = [&](double k) { return k > 1 ? (in.coarse_sizing ? in.coarse_sizing(k) : nullptr) : in.sizing; };
  AdvanceOptions loop = coarse_loop_options(o, level);  // o itself at level 1 (lengths times 1, exactly)
  const SizingField* loop_sizing = sizing_at(level);
  const auto t_start = Clock::now();
  AdvanceResult result;
  result.mesh = in.start.build(in.seed, in.start_diagonal);
  TetMesh& mesh = result.mesh;
  MoveGuard guard(mesh, in.target, in.target_tree, o.target_edge_length, o.guard);
  ActivityOptions activity_options{loop.inactive_threshold, loop.field_tolerance};
  in.smoother.attach_target(&in.queries.closest);
  // T's sharp features, for the snap onto reflex creases (in the loop) and the crease fit (at the end).
  const SurfaceFeatures features =
      o.crease_angle_deg > 0 ? find_surface_features(in.target, o.crease_angle_deg) : SurfaceFeatures{};
  // The snap's creases; none (an empty query) where it is off.
  const std::vector<char> reflex_lines =
      o.reflex_snap_after_stalled_iterations > 0
          ? long_reflex_lines(in.target, features, o.reflex_snap_min_line * o.target_edge_length)
          : std::vector<char>(features.creases.size(), 0);
  const CreaseQuery reflex_query(in.target, features, &reflex_lines);
  const ReflexCreases reflex{features, reflex_query};

  auto smooth = [&](int passes, MoveStats& stats) {
    for (int k = 0; k < passes; ++k) stats += in.smoother.smooth(mesh, guard);
  };

  // Coarse to fine: when the coarse loop has no front left, M is refined to half the loop's length
  // (l at the last level) and the loop goes on there, so the vertices the coarse d left short of T
  // advance the rest of the way under the guard.
  double switch_seconds = 0;  // that refinement's time, reported with the next iteration's
  auto switch_to_finer = [&] {
    const auto t0 = Clock::now();
    const double from = level;
    level = level > 2 ? level / 2 : 1;
    loop = coarse_loop_options(o, level);
    loop_sizing = sizing_at(level);
    activity_options = ActivityOptions{loop.inactive_threshold, loop.field_tolerance};
    // The local lengths start again from the new level's (apply_sizing only ever lowers them).
    mesh.vertex_attributes.erase(kSizeScaleAttribute);
    if (o.coarse_subdivision)
      for (double k = from; k >= 2 * level && red_subdivide_all(mesh).applied; k /= 2) {}
    if (loop_sizing) apply_sizing(mesh, *loop_sizing);
    in.refinement.refine(mesh, loop.target_edge_length);
    mesh.compact();
    guard.rebuild();
    MoveStats spread;  // the new vertices spread; not an iteration's moves
    smooth(o.smoothing_after_refine, spread);
    // Stalls counted at k l say nothing about l: every vertex gets its chance again (the freeze rule
    // recreates both at 0).
    mesh.vertex_attributes.erase(kStalledIterations);
    mesh.vertex_attributes.erase("best_distance");
    mesh.vertex_attributes.erase(kHeldByTarget);
    mesh.vertex_attributes.erase(kReflexSnapped);  // a snap at k d is not one at d
    switch_seconds = since(t0);
  };

  ActivityMemo activity_memo;  // T's answers at the boundary vertices, from one iteration to the next
  result.stop_reason = "iteration cap";
  for (int it = 1; it <= o.max_iterations; ++it) {
    IterationReport rep;
    rep.iteration = it;
    const double checks_before = guard.check_seconds();

    auto t = Clock::now();
    auto activity = classify_activity(mesh, guard.boundary(), in.queries, activity_options, &activity_memo);
    if (const std::vector<double>* was_active = mesh.vertex_attributes.find("active");
        was_active && o.reactivation_factor > 1) {
      const double reactivation_distance = loop.reactivation_factor * loop.inactive_threshold;
      const EdgeSizing local(1.0, mesh);  // d is scaled by the local length (classify_activity)
      for (int v : guard.boundary().boundary_vertices())
        if (activity[v].active && (*was_active)[v] == 0 &&
            activity[v].distance <= reactivation_distance * local.at_vertex(v))
          activity[v].active = activity[v].by_ray = false;
    }
    if (o.freeze_after_stalled_iterations > 0) {
      // Progress = the vertex's distance to T shrinking by 1% of its best so far, or the vertex getting
      // l/4 away from where it last made progress. Distance alone is blind to a front travelling
      // along a tube (a leg, a finger), where the distance to the walls stays the tube's radius;
      // displacement alone is blind to the last approach to T, where steps shrink with the distance.
      // Both are net measures: smoothing can undo an advance, so a vertex may move every iteration
      // and still make no progress.
      std::vector<double>& stalled = mesh.vertex_attributes.get_or_add(kStalledIterations);
      std::vector<double>& best = mesh.vertex_attributes.get_or_add("best_distance", 0.0);
      std::vector<double>* anchor[3] = {&mesh.vertex_attributes.get_or_add("progress_anchor_x"),
                                        &mesh.vertex_attributes.get_or_add("progress_anchor_y"),
                                        &mesh.vertex_attributes.get_or_add("progress_anchor_z")};
      const double travel = 0.25 * loop.target_edge_length;
      for (int v = 0; v < mesh.num_vertices(); ++v) {
        if (!activity[v].active) continue;
        const Vec3 at((*anchor[0])[v], (*anchor[1])[v], (*anchor[2])[v]);
        if (best[v] <= 0 || activity[v].distance < 0.99 * best[v] ||
            (mesh.positions[v] - at).norm() > travel) {
          best[v] = activity[v].distance;
          for (int k = 0; k < 3; ++k) (*anchor[k])[v] = mesh.positions[v][k];
          stalled[v] = 0;
        } else if (++stalled[v] >= o.freeze_after_stalled_iterations) {
          activity[v].active = false;
          ++rep.frozen_vertices;
        }
      }
    }
    const auto fronts = find_fronts(guard.boundary(), activity);
    rep.boundary_vertices = static_cast<int>(guard.boundary().boundary_vertices().size());
    for (int v : guard.boundary().boundary_vertices()) {
      rep.active_vertices += activity[v].active;
      rep.active_by_ray += activity[v].by_ray;
    }
    rep.fronts = static_cast<int>(fronts.size());
    // Published for the smoother (front fairing) and the VTU output.
    std::vector<double>& active = mesh.vertex_attributes.get_or_add("active");
    std::vector<double>& distance = mesh.vertex_attributes.get_or_add("distance_to_target");
    for (int v = 0; v < mesh.num_vertices(); ++v) {
      active[v] = activity[v].active ? 1.0 : 0.0;
      distance[v] = activity[v].distance;
    }
    if (fronts.empty() && level > 1) {
      switch_to_finer();
      --it;  // the iteration starts again at the finer length
      continue;
    }
    if (fronts.empty()) {
      result.converged = true;
      result.stop_reason = "converged";
      result.iterations = it - 1;
      break;
    }
    const MoveGuard::Refusals refused_before = guard.refusals();
    rep.advance_moves = advance_fronts(mesh, guard, fronts, activity, in.queries.closest, reflex, loop, result.reflex_snaps);
    rep.advance_refusals = guard.refusals() - refused_before;
    rep.seconds.advance = since(t);

    t = Clock::now();
    smooth(o.smoothing_after_advance, rep.smooth_moves);
    rep.seconds.smooth = since(t);

    t = Clock::now();
    rep.ears = close_boundary_ears(mesh, guard, o.ear_closing);
    result.ears_closed += rep.ears.closed;
    result.ears_merged += rep.ears.merged;
    result.ears_pits += rep.ears.pits;
    rep.seconds.advance += since(t);

    t = Clock::now();
    if (loop_sizing) apply_sizing(mesh, *loop_sizing);
    rep.refine = in.refinement.refine(mesh, loop.target_edge_length);
    mesh.compact();
    guard.rebuild();
    if (o.boundary_flip_angle_deg > 0) {
      // New faces within the loop's length of T: most of the loop's flips are on the moving front,
      // whose faces are far from T anyway, and the final rounds' tighter bound (chord_distance, below)
      // refused 40-50% of the candidates there (session 34, all 35 models at l = 2%: with l instead
      // of l/4 here, mean SJ median 0.7354 -> 0.7372, no retries instead of one, Hausdorff median
      // 0.607 -> 0.619%).
      BoundaryFlipOptions flips = boundary_flip_options(o, loop.target_edge_length);
      flips.avoid_target = true;  // the front moves on from these faces
      rep.boundary_flips = flip_boundary_edges(mesh, guard, in.queries.closest, flips);
      result.boundary_flips += rep.boundary_flips;
    }
    rep.seconds.refine = since(t) + switch_seconds;
    switch_seconds = 0;

    t = Clock::now();
    smooth(o.smoothing_after_refine, rep.smooth_moves);
    rep.seconds.smooth += since(t);
    rep.seconds.checks = guard.check_seconds() - checks_before;
    rep.elapsed_seconds = since(t_start);
    result.iterations = it;

#ifndef NDEBUG
    // Debug builds check the whole mesh after every iteration; release builds check the final mesh.
    if (const InvariantReport inv = mesh.check_invariants(); !inv.ok)
      throw std::logic_error("iteration " + std::to_string(it) + " broke the mesh: " + inv.problems.front());
#endif
    if (observer && !observer->on_iteration(rep, mesh)) { result.stop_reason = "stopped by observer"; break; }
    if (o.timeout_seconds > 0 && rep.elapsed_seconds > o.timeout_seconds) { result.stop_reason = "timeout"; break; }
    if (o.max_tets > 0 && mesh.num_live_tets() > o.max_tets) { result.stop_reason = "tet cap"; break; }
  }
  Clock::time_point stage_clock = Clock::now();  // the end's steps are timed from here
  // Boundary vertices near T go onto it (thesis 3.6; inactive ones sit up to reactivation_factor * d
  // away). Vertices frozen farther away are pulled only if asked, and only after the last refinement
  // (see below).
  const double projection_reach = std::max(1.0, o.reactivation_factor) * o.inactive_threshold;
  BoundaryProjection near_target, frozen;
  near_target.max_distance = frozen.min_distance = projection_reach;
  near_target.min_scaled_jacobian = o.projection_min_scaled_jacobian;
  near_target.max_halvings = o.guard.max_bisections;
  frozen.min_scaled_jacobian = o.frozen_pull_min_scaled_jacobian;
  frozen.min_dihedral_deg = o.frozen_pull_min_dihedral_deg;
  frozen.max_halvings = o.guard.max_bisections;
  auto project = [&] {
    if (o.project_at_end) result.projection_moves += project_boundary_onto_target(mesh, guard, in.queries.closest, near_target);
  };
  record_stage(result, stage_clock, "loop");
  project();
  record_stage(result, stage_clock, "projection");
  // Final quality pass: no vertex is active any more, so the smoother keeps the boundary on the
  // projected surface and refinement only splits and flips.
  std::vector<double>& active = mesh.vertex_attributes.get_or_add("active");
  std::fill(active.begin(), active.end(), 0.0);
  // Each round ends with the boundary back on T (the smoother keeps inactive vertices at their
  // distance from T, refinement splits boundary edges at chord midpoints); a last refinement removes
  // what that final projection flattened.
  // How far a boundary face may stray from T: a chord of T strays by its sagitta, l^2 / 8R, under l/4
  // wherever T's radius of curvature R is at least l/2. Bounds the needle collapse's new faces and
  // the "faces away from T" test below.
  const double chord_distance = std::max(projection_reach, 0.25 * o.target_edge_length);
  const NeedleCollapseOptions needles{o.needle_collapse_angle_deg, chord_distance};
  const BoundaryFlipOptions boundary_flips = boundary_flip_options(o, chord_distance);
  auto round_quality = [&] {
    const MeshQualityBrief q = mesh_quality_brief(mesh);
    result.final_round_quality.push_back({q.mean_sj, q.min_sj, q.min_dihedral_deg});
  };
  if (o.final_rounds_min_gain > 0 && o.final_quality_passes > 0) round_quality();
  for (int k = 0; k < o.final_quality_passes; ++k) {
    if (o.needle_collapse_angle_deg > 0) {
      const NeedleCollapseStats s = collapse_boundary_needles(mesh, guard, in.queries.closest, needles);
      result.needle_collapses += s;
      if (s.applied > 0) {
        mesh.compact();  // collapsed vertices are left without tets
        guard.rebuild();
      }
    }
    if (o.boundary_flip_angle_deg > 0) {
      result.boundary_flips += flip_boundary_edges(mesh, guard, in.queries.closest, boundary_flips);
    }
    in.smoother.smooth(mesh, guard);
    in.refinement.refine(mesh, o.target_edge_length);
    mesh.compact();
    guard.rebuild();
    project();
    ++result.final_rounds;
    if (o.final_rounds_min_gain > 0) {
      round_quality();
      if (final_round_settled(result.final_round_quality, o.final_rounds_min_gain)) break;
    }
  }
  if (o.final_quality_passes > 0) in.refinement.refine(mesh, o.target_edge_length);
  mesh.compact();
  if (o.final_quality_passes > 0) record_stage(result, stage_clock, "final rounds");
  // What the advance left short of T is pulled onto it, after the last refinement (reach_target.h).
  if (o.frozen_pull_min_scaled_jacobian > 0 && o.project_at_end) {
    guard.rebuild();
    ReachTargetOptions reach;
    reach.pull = frozen;
    reach.face_distance = o.split_far_faces ? chord_distance : 0;
    reach.chord_split_distance = o.chord_split_fraction * o.target_edge_length;
    reach.relax_stragglers = o.relax_stragglers;
    reach.relax_face_distance = chord_distance;
    reach.corner_distance = o.inactive_threshold;
    const ReachTargetStats s = reach_target(mesh, guard, in.queries.closest, in.smoother, reach);
    result.frozen_pulls += s.pulls;
    result.far_face_splits += s.face_splits;
    result.relaxed_pulls += s.relaxed_pulls;
    result.relaxed_splits += s.relaxed_splits;
    record_stage(result, stage_clock, "reach");
  }
  auto peel = [&](const char* stage) {
    result.final_peels += peel_flat_tets_near_target(mesh, in.queries.closest, o.final_peel_below_sj, chord_distance).peeled;
    mesh.compact();
    record_stage(result, stage_clock, stage);
  };
  if (o.final_peel_below_sj > 0) peel("peel");
  if (o.relax_worst_tets) {
    guard.rebuild();
    WorstTetRelaxation relax;
    relax.floors = frozen;
    relax.max_face_distance = chord_distance;
    result.worst_tet_relaxation = relax_worst_tets(mesh, guard, in.queries.closest, relax);
    record_stage(result, stage_clock, "relaxation");
    if (o.split_worst_tets && result.worst_tet_relaxation.tets_under_floors_after > 0) {
      result.worst_tet_splits = split_worst_tets(mesh, guard, in.queries.closest, relax);
      record_stage(result, stage_clock, "worst splits");
      // A tet with three faces on M's boundary has no interior edge to split, and the relaxation
      // may have left one flat after the peel above (bone, l = 0.5%: scaled Jacobian 0.11): peel again.
      if (result.worst_tet_splits.tets_under_floors_after > 0 && o.final_peel_below_sj > 0) peel("second peel");
    }
  }
  if (o.collapse_stragglers && result.converged) {
    guard.rebuild();
    StragglerCollapse stragglers;
    stragglers.reach = projection_reach;
    stragglers.relaxation.floors = frozen;
    stragglers.relaxation.max_face_distance = chord_distance;
    result.straggler_collapses = collapse_stragglers(mesh, guard, in.queries.closest, stragglers);
    mesh.compact();
    record_stage(result, stage_clock, "stragglers");
  }
  if (o.final_edge_removal) {
    // Flips move no vertex and never touch M's boundary, so T's fit and the stall verdict stay. Each
    // flip's new tets keep the mesh's worst scaled Jacobian and dihedral angle (until session 25 the
    // whole pass was undone when one flip lowered either: 9 of the 35 models at l = 2%); the pass is
    // still undone if, by rounding, either got worse.
    const MeshQualityBrief before = mesh_quality_brief(mesh);
    TetMesh snapshot = mesh;
    QualityFlipOptions flips;
    flips.threshold = o.final_edge_removal_threshold;
    flips.edge_removal = true;
    flips.min_scaled_jacobian = before.min_sj;
    flips.min_dihedral_deg = before.min_dihedral_deg;
    result.final_edge_removals = improve_by_flips(mesh, flips).edge_removals;
    mesh.compact();
    const MeshQualityBrief after = mesh_quality_brief(mesh);
    if (after.min_sj < before.min_sj || after.min_dihedral_deg < before.min_dihedral_deg) {
      mesh = std::move(snapshot);
      result.final_edge_removals = 0;
    }
    record_stage(result, stage_clock, "edge removal");
  }
  if (o.crease_angle_deg > 0 && o.project_at_end) {
    if (!features.empty()) {
      guard.rebuild();
      CreaseFitOptions fit;
      fit.floors = frozen;
      // Fidelity is bought with quality only down to the worst tet of the mesh as it is: this runs
      // after the steps that lift the worst tets (measured before them, at l = 2%, the floors of the
      // tets the peel then removed let the moves take armadillo's min SJ 0.267 -> 0.200).
      const MeshQualityBrief before = mesh_quality_brief(mesh);
      fit.floors.min_scaled_jacobian = std::max(fit.floors.min_scaled_jacobian, before.min_sj);
      fit.floors.min_dihedral_deg = std::max(fit.floors.min_dihedral_deg, before.min_dihedral_deg);
      fit.edge_length = o.target_edge_length;
      fit.crease_reach = o.crease_reach;
      fit.corner_reach = o.corner_reach;
      result.crease_fit = fit_creases(mesh, guard, in.target, in.queries.closest, features, CreaseQuery(in.target, features), fit);
    }
    record_stage(result, stage_clock, "creases");
  }
  // Last, because the steps above put vertices back onto T: the faces, chords of T until now, are
  // moved to straddle it (boundary_fit.h). The verdict below still counts every vertex as on T: none
  // moves farther than d, and its reach is 3 d.
  if (o.fit_boundary_share > 0 && o.project_at_end) {
    guard.rebuild();
    BoundaryFitOptions fit;
    fit.share = o.fit_boundary_share;
    fit.max_offset = o.inactive_threshold;
    fit.floors = frozen;
    result.boundary_fit = fit_boundary_to_target(mesh, guard, in.queries.closest, fit);
    record_stage(result, stage_clock, "boundary fit");
  }
  // No active front left is not success if frozen vertices never reached T, or if M's boundary
  // reached T only around the mouth of a part it never entered (a leg thinner than l): every vertex
  // is then on T but the faces capping the mouth are not. Either way, say so.
  if (result.converged) {
    guard.rebuild();
    const BoundaryIndex& boundary = guard.boundary();
    for (int v : boundary.boundary_vertices())
      if (in.queries.closest.closest(mesh.positions[v]).distance > projection_reach) ++result.left_away_from_target;
    result.faces_away_from_target = static_cast<int>(faces_away(mesh, boundary, in.queries.closest, chord_distance).size());
    if (result.left_away_from_target > 0 || result.faces_away_from_target > 0) {
      result.converged = false;
      result.stop_reason = "stalled: " + std::to_string(result.left_away_from_target) +
                           " boundary vertices frozen away from the target, " +
                           std::to_string(result.faces_away_from_target) + " boundary faces away from it";
    }
  }
  // Nor is a speck: a mesh that shrank (the Laplacian smoother pulls every vertex toward its
  // neighbours) can end with every boundary vertex and face near T and yet fill nothing. A mesh that
  // fits T within the chords loses a few percent of T's volume (thin legs: 6% at l = 2%); half is a
  // margin no fitting mesh comes near.
  if (result.converged && mesh.total_volume() < kMinFillFraction * in.target.signed_volume()) {
    result.converged = false;
    char filled[32];
    std::snprintf(filled, sizeof filled, "%.3g", 100.0 * mesh.total_volume() / in.target.signed_volume());
    result.stop_reason = std::string("stalled: M fills only ") + filled + "% of the target's volume";
  }
  result.seconds = since(t_start);
  return result;
}

}  // namespace advol
