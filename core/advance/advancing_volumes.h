#pragma once
// The advancing-volumes loop (thesis Chapter 3): inflate a start mesh inside T until no front is
// active, refining and smoothing as it goes, then project the boundary onto T. Every step is a
// strategy; every vertex move goes through the MoveGuard.
#include <functional>
#include <string>

#include "core/advance/boundary_flips.h"
#include "core/advance/boundary_needles.h"
#include "core/advance/boundary_projection.h"
#include "core/advance/crease_fit.h"
#include "core/advance/final_peel.h"
#include "core/advance/fronts.h"
#include "core/advance/boundary_fit.h"
#include "core/advance/ear_closing.h"
#include "core/advance/move_guard.h"
#include "core/advance/reach_target.h"
#include "core/advance/straggler_collapse.h"
#include "core/advance/worst_tet_relaxation.h"
#include "core/advance/worst_tet_splits.h"
#include "core/interfaces/mesh_strategies.h"
#include "core/interfaces/target_queries.h"
#include "core/mesh/tet_mesh.h"
#include "core/mesh/tri_mesh.h"
#include "core/ops/edge_sizing.h"

namespace advol {

struct AdvanceOptions {
  double target_edge_length = 0;   // l, absolute
  double inactive_threshold = 0;   // d, absolute
  double field_tolerance = 0;      // error bound of the sampled distance field, absolute
  double speed_factor = 0.5;       // step = speed_factor * distance ...
  double max_step = 0;             // ... capped at this absolute length
  double max_step_local = 0;       // ... and at this fraction of the vertex's mean edge length (0: off)
  // Coarse to fine: the loop advances with target length, d and step cap all coarse_factor times
  // larger (and AdvanceInputs::coarse_sizing) until no front is left; then M is refined to half
  // that (or l, whichever is longer) and the loop goes on there, down to l, and the end-of-run
  // stages all work at l. 1: off (the thesis's single scale).
  double coarse_factor = 1;
  // Above 2 the switch goes one level at a time: from 4 l, the loop goes on at 2 l (with
  // AdvanceInputs::coarse_sizing at 2) until no front is left there, then at l. The fronts that a
  // thin passage held back at 4 l go on at 2 l, where the loop is still cheap, instead of at l.
  // At each switch, M is first red-subdivided (every tet into 8, every edge halved:
  // red_subdivision.h) if halving keeps the loop's length at or above the next level's, then
  // refined as usual: the coarse edges, between the refinement's bounds at k l, land between them
  // at k l / 2 (where the coarse sizing is k times the fine one: AdvanceInputs::coarse_sizing), so
  // little is left to split or collapse.
  bool coarse_subdivision = false;
  // A front vertex that makes no progress (its distance to T does not shrink by 1% and it does not
  // travel l/4) this many iterations in a row is frozen: it stops counting as active, so a few blocked vertices cannot stall the run
  // forever. 0 = never (the thesis's behaviour).
  int freeze_after_stalled_iterations = 0;
  // A front vertex that made no progress this many iterations in a row moves toward its closest point
  // of T instead of along its normal: the vertices the advance left frozen short of T mostly have
  // normals that do not point at T (mouse, l = 2%: of the 12 farthest, 0.46-1.41 l from T, 10 had
  // normals 60-120 degrees off the direction to T; umbrellas of 3-11 faces). Moving every
  // vertex that way wrinkles the fronts (tried and dropped, README). 0 = never (thesis).
  int toward_target_after_stalled_iterations = 0;
  // A front vertex that T held back in its last advance, that made no progress this many iterations
  // in a row and that lies within reflex_snap_reach l of a reflex crease of T (T folds into its
  // inside; edges sharper than crease_angle_deg, on reflex lines at least reflex_snap_min_line l
  // long) moves to the crease point nearest it, offset inward to depth d below both faces, once per
  // vertex and phase (core/advance/fronts.h, reflex_crease_destination). Why: a chord of M's boundary
  // from one face of a reflex crease to the other passes outside T, so the guard holds back every
  // vertex whose umbrella spans the crease until M has vertices along it (fandisk's fronts stall
  // there). 0 = never (the default: measured, README).
  int reflex_snap_after_stalled_iterations = 0;
  double reflex_snap_reach = 1.0;     // x l
  double reflex_snap_min_line = 4.0;  // x l: only reflex creases on lines this long (long_reflex_lines)
  // Hysteresis: a vertex that was inactive stays inactive until its distance to T exceeds
  // reactivation_factor * d. Smoothing slides inactive vertices along M's boundary, a chordal
  // surface slightly inside T; without hysteresis that drift re-activates them over and over and
  // the run never converges. 1 = the thesis's rule (no hysteresis).
  double reactivation_factor = 1.0;
  // A front vertex whose advance T itself refused (its umbrella would cross T) gets its local edge
  // length halved (vertex attribute "size_scale", core/ops/edge_sizing.h), at most this many times,
  // so the front refines where it must bend around a crease or into a narrow part. 0 = off (thesis).
  int blocked_refinement_levels = 0;
  // Every advance move keeps each tet of the vertex's star at this scaled Jacobian, or no worse than
  // it was (the projection's floor rule, core/advance/boundary_projection.h), halving as the guard
  // does. The guard alone keeps tets positive only, and a front pressed against a flat part of T
  // flattens the tets behind it (table4, l = 2%: a tet of scaled Jacobian 0.0003 made by an advance
  // at iteration 87; the loop ends at 0.0000). 0 = off (thesis).
  double advance_min_scaled_jacobian = 0;
  int max_iterations = 1000;
  double timeout_seconds = 0;      // 0 = none
  long long max_tets = 0;          // 0 = none
  int smoothing_after_advance = 1; // smoother passes after each advance
  int smoothing_after_refine = 1;  // smoother passes after each refinement
  bool project_at_end = true;
  // After the projection: rounds of (smoother pass, refinement) with the boundary kept on its surface.
  int final_quality_passes = 0;
  // The final rounds stop early after a round that changed the mean scaled Jacobian by less than this
  // and neither the minimum scaled Jacobian (by 1e-3) nor the minimum dihedral angle (by 0.1 degree):
  // a settled mesh, where each further round costs about as much for ever smaller gains. 0 = all rounds.
  double final_rounds_min_gain = 0;
  // In each final round, boundary triangles with an angle below this many degrees lose their shortest
  // edge (core/advance/boundary_needles.h). 0 = off (thesis).
  double needle_collapse_angle_deg = 0;
  // After every refinement of the loop and in each final round (after the needles): boundary edges
  // that are not Delaunay on M's boundary and whose faces' normals differ by at most this many degrees
  // are flipped where the tets around get better or stay at least boundary_flip_accept_mean_ratio
  // (core/advance/boundary_flips.h). 0 = off (thesis).
  double boundary_flip_angle_deg = 0;
  double boundary_flip_accept_mean_ratio = 0;  // 0: only flips that improve the worst tet
  // After the final edge removal: M's boundary goes onto T's creases (edges whose faces' normals
  // differ by more than this many degrees) and corners, under the pull's floors and the mesh's
  // worst tet (core/advance/crease_fit.h). 0 = off (thesis).
  double crease_angle_deg = 0;
  double crease_reach = 1.0, corner_reach = 1.0;  // x l
  // After the last refinement, boundary vertices farther than the projection reach from T (frozen
  // short of it) are pulled onto T while every tet of their star keeps this scaled Jacobian and
  // dihedral angle, or no worse than it was (core/advance/boundary_projection.h). 0 = off (thesis).
  double frozen_pull_min_scaled_jacobian = 0;
  double frozen_pull_min_dihedral_deg = 0;
  // The projection of the vertices near T (at the loop's end and after every final round) keeps every
  // tet of the star at this scaled Jacobian, or no worse than it was: without a floor a tet whose four
  // vertices all go onto a flat part of T is flattened a little more in every round (table8, l = 2%:
  // scaled Jacobian 0.143 at the loop's end, then 0.026, 0.081, 0.033, ... halving to 0.0002 over
  // the ten rounds). A floor that binds leaves the vertex a little short of T, and later rounds
  // keep it there: at 0.1, airplane, armadillo, fandisk and octa_flower lost quality (fandisk 0.200 ->
  // 0.184); 0.05 keeps them and still stops table8's collapse (0.085). 0 = off (thesis).
  double projection_min_scaled_jacobian = 0;
  // With the pull: boundary faces whose centroid stays farther than the chord distance from T get
  // their longest edge split at T, under the same floors (core/advance/reach_target.h).
  bool split_far_faces = false;
  // Last of all, flat tets with two or three boundary faces under this scaled Jacobian are peeled
  // where the boundary stays near T (core/advance/final_peel.h). 0 = off (thesis).
  double final_peel_below_sj = 0;
  // Very last: the vertices of tets under the frozen pull's floors are moved where the worst tet of
  // their star is best (core/advance/worst_tet_relaxation.h). Off in the thesis.
  bool relax_worst_tets = false;
  // Then, for the tets it left under those floors, interior edges split and the tets around relaxed
  // (core/advance/worst_tet_splits.h). Off in the thesis.
  bool split_worst_tets = false;
  // After that: boundary vertices still farther than the projection reach from T are merged into a
  // neighbour on T where the new tets keep the frozen pull's floors (core/advance/straggler_collapse.h).
  // Off in the thesis.
  bool collapse_stragglers = false;
  // Very last: quality flips with edge removal around tets of mean ratio below the threshold
  // (core/ops/quality_flips.h), kept only if the worst tet is no worse. Off in the thesis.
  bool final_edge_removal = false;
  double final_edge_removal_threshold = 0.8;
  // After everything, boundary vertices move off T along their normals by this share of the mean
  // distance of their faces' middles from T, so that the faces straddle T (core/advance/boundary_fit.h);
  // at most d, under the frozen pull's floors. 0 = off: every vertex stays on T (thesis).
  double fit_boundary_share = 0;
  // With split_far_faces: the reach rounds also split boundary edges onto T where a face's middle is
  // farther than this fraction of l from T (the far faces are those beyond max(3 d, l/4)); 0 = off.
  double chord_split_fraction = 0;
  // With the frozen pull: vertices it left away from T get a second try, pulled with the guard
  // alone and the tets around them relaxed, kept only if those keep the floors; so do faces whose
  // middle it left away from T (with split_far_faces), split at the midpoint (reach_target.h).
  bool relax_stragglers = false;
  // After each advance: concave creases where fronts meet are zipped shut by tets on their bottom
  // edges (core/advance/ear_closing.h). Off (max_angle_deg 0) in the thesis.
  EarClosing ear_closing;
  GuardOptions guard;
};

struct PhaseSeconds {
  double advance = 0, refine = 0, smooth = 0, project = 0, checks = 0;
};

struct IterationReport {
  int iteration = 0;
  double elapsed_seconds = 0;
  PhaseSeconds seconds;
  int boundary_vertices = 0;
  int active_vertices = 0;
  int active_by_ray = 0;
  int frozen_vertices = 0;
  int fronts = 0;
  MoveStats advance_moves, smooth_moves;
  MoveGuard::Refusals advance_refusals;  // why advance attempts were refused (each halving counts)
  RefineStats refine;
  EarClosingStats ears;
  BoundaryFlipStats boundary_flips;  // after the refinement
};

// Receives every iteration; returns false from on_iteration to stop the run (timeout, SIGINT, ...).
class IterationObserver {
 public:
  virtual ~IterationObserver() = default;
  virtual bool on_iteration(const IterationReport& report, const TetMesh& mesh) = 0;
};

// The worst tet after one step of the run's end, so that a loss of quality can be traced to the step
// that made it (each is one parallel pass over the tets), and the step's time, so that its cost can.
struct StageQuality {
  std::string stage;  // "loop", "projection", "final rounds", "reach", "peel", "relaxation", "stragglers", "edge removal", "boundary fit"
  double min_scaled_jacobian = 0, min_dihedral_deg = 0;
  double seconds = 0;  // since the previous stage's record ("loop": since the last iteration ended)
};

// The mesh's quality as the final rounds see it when final_rounds_min_gain decides when they stop.
struct RoundQuality {
  double mean_scaled_jacobian = 0, min_scaled_jacobian = 0, min_dihedral_deg = 0;
};

// Whether the last final round left the mesh settled (AdvanceOptions::final_rounds_min_gain): it
// changed the mean scaled Jacobian by less than `min_gain`, the worst scaled Jacobian by less than
// 1e-3 and the worst dihedral angle by less than 0.1 degree. `rounds`: the quality before the first
// round, then after each; fewer than two entries are never settled.
bool final_round_settled(const std::vector<RoundQuality>& rounds, double min_gain);

struct AdvanceResult {
  TetMesh mesh;
  bool converged = false;
  // "converged", "iteration cap", "timeout", "tet cap", "stopped by observer", "stalled: ..."
  std::string stop_reason;
  int left_away_from_target = 0;   // boundary vertices farther than the projection reach from T at the end
  int faces_away_from_target = 0;  // boundary faces whose centroid is farther than max(reach, l/4) from T
  int iterations = 0;
  MoveStats projection_moves;
  NeedleCollapseStats needle_collapses;  // summed over the final rounds
  BoundaryFlipStats boundary_flips;      // summed over the loop and the final rounds
  CreaseFitStats crease_fit;
  MoveStats reflex_snaps;  // the advance's moves onto reflex creases, over the loop
  int final_rounds = 0;                  // final rounds run (final_quality_passes, or fewer: final_rounds_min_gain)
  // With final_rounds_min_gain: the quality before the first final round, then after each (else empty).
  std::vector<RoundQuality> final_round_quality;
  MoveStats frozen_pulls;                // summed over the end of the run
  long long far_face_splits = 0;
  long long final_peels = 0;
  WorstTetRelaxationStats worst_tet_relaxation;
  WorstTetSplitStats worst_tet_splits;
  StragglerCollapseStats straggler_collapses;
  long long final_edge_removals = 0;
  MoveStats boundary_fit;  // the moves of fit_boundary_share
  long long relaxed_pulls = 0;
  long long relaxed_splits = 0;          // far faces split onto T with the tets around relaxed
  long long ears_closed = 0;             // summed over the iterations
  long long ears_merged = 0;             // flat ears whose fold was merged, summed over the iterations
  long long ears_pits = 0;               // of ears_closed, those that filled a pit (EarClosing::fill_pits)
  std::vector<StageQuality> end_stages;  // in the order they ran
  double seconds = 0;
};

struct AdvanceInputs {
  const TriMesh& target;
  const AabbTree& target_tree;  // over face_boxes(target)
  TargetQueries queries;
  const StartShape& start;
  RefinementPolicy& refinement;
  Smoother& smoother;
  Vec3 seed;
  double start_diagonal;        // bbox diagonal of the start shape
  // Local target lengths inside T; null: l everywhere. Each iteration every vertex's "size_scale"
  // drops to the field's value at its position (it never grows back: splits interpolate it).
  const SizingField* sizing = nullptr;
  // The loop's sizing at factor k > 1 (AdvanceOptions::coarse_factor, and each halved factor the
  // switch steps through), relative to k l: k times `sizing`'s lengths, or its lengths wherever they are
  // below k l (strategies/registry.h, make_coarse_sizing). Empty, or null for a factor: k l
  // everywhere. `sizing` takes over at l.
  std::function<const SizingField*(double factor)> coarse_sizing;
};

AdvanceResult advance_volumes(const AdvanceInputs& in, const AdvanceOptions& options,
                              IterationObserver* observer);

}  // namespace advol
