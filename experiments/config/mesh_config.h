#pragma once
// The configuration of one meshing run: every parameter of the pipeline, read strictly from JSON
// (unknown keys, wrong types, out-of-range values and unknown strategy names are InputErrors before
// anything runs). Lengths are relative to T's bounding-box diagonal and resolved once per surface.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace advol {

struct MeshConfig {
  double target_edge_length = 0.02;  // l, relative to the bbox diagonal
  double inactive_threshold = 0.1;   // d, relative to l
  nlohmann::json distance_field = {{"name", "openvdb_level_set"}};
  nlohmann::json target_queries = {{"name", "embree"}};
  nlohmann::json start_shape = {{"name", "icosphere"}};
  nlohmann::json smoother = {{"name", "laplacian"}};
  nlohmann::json refinement = {{"name", "thesis_red"}};
  nlohmann::json sizing = {{"name", "uniform"}};
  // advance
  double speed_factor = 0.5;    // step = speed_factor * distance to T ...
  double max_step = 1.0;        // ... at most this many l
  double max_step_local = 0;    // ... and at most this fraction of the local boundary edge length (0: off)
  double coarse_factor = 1;     // the loop runs at this x l, then M is refined to l (1: off, thesis)
  double coarse_max_thin_fraction = 1;  // ... unless the sizing refines more of T's volume than this
  double coarse_start_max_thin_fraction = 1;  // above 2 l, only where the sizing for k l / 2 refines at most this of T (else k / 2)
  bool coarse_lengths_scaled = false;   // the coarse loop's lengths are k times those at l (else the same where below k l)
  bool coarse_subdivision = false;      // at the switch to l, halve every edge by red subdivision first ...
  double coarse_subdivision_max_thin_fraction = 1;  // ... unless the coarse sizing refines more of T than this
  int max_bisections = 5;
  double advance_min_sj = 0;     // advance moves keep stars at this SJ, or no worse; 0: off (thesis)
  int freeze_after_stalled_iterations = 0;  // 0: never (thesis)
  int toward_target_after_stalled = 0;      // stalled this many iterations: move toward T's closest point; 0: never (thesis)
  double reactivation_factor = 1.0;         // an inactive vertex turns active again beyond this x d (1: thesis)
  int blocked_refinement_levels = 0;        // halve l at fronts blocked by T, this many times at most (0: thesis)
  int smoothing_after_advance = 1;
  int smoothing_after_refine = 1;
  bool project_at_end = true;
  int final_quality_passes = 0;
  double final_rounds_min_gain = 0;  // stop the final rounds after one that changes mean SJ less; 0: all rounds
  double needle_collapse_angle = 0;  // degrees; 0: off (thesis)
  double boundary_flip_angle = 0;    // degrees between the faces' normals; 0: off (thesis)
  double boundary_flip_accept_mean_ratio = 0;  // flips kept without a gain at this worst tet; 0: never
  double crease_angle = 0;           // degrees; 0: off (thesis)
  double crease_reach = 1.0, corner_reach = 1.0;  // x l
  int reflex_snap_after_stalled = 0;  // 0: off
  double reflex_snap_reach = 1.0;     // x l
  double reflex_snap_min_line = 4.0;  // x l
  double frozen_pull_min_sj = 0;        // pull vertices frozen short of T onto it, stars kept at this SJ; 0: off (thesis)
  double frozen_pull_min_dihedral = 0;  // ... and at this dihedral angle, degrees
  bool split_far_faces = false;         // with the pull: split faces whose middle stays away from T
  double projection_min_sj = 0;         // the projection of vertices near T keeps stars at this SJ; 0: off (thesis)
  double final_peel_below_sj = 0;       // last: peel flat two- and three-face boundary tets near T; 0: off (thesis)
  bool relax_worst_tets = false;        // very last: max-min moves for the vertices of tets under the pull's floors
  bool split_worst_tets = false;        // then interior edges of the tets still under them split, the tets around relaxed
  bool collapse_stragglers = false;     // then: vertices still away from T merge into a neighbour on T, under the pull's floors
  bool final_edge_removal = false;      // last: flips with edge removal, kept if the worst tet is no worse
  double chord_split_fraction = 0;      // with split_far_faces: also split where a face's middle strays more than this x l; 0: off
  double fit_boundary_share = 0;        // very last: vertices off T so that faces straddle it (share of the faces' stray); 0: off (thesis)
  bool relax_stragglers = false;        // with the frozen pull: a second try with the tets around relaxed (vertices and far faces)
  double ear_closing_angle = 0;         // after each advance: close concave boundary edges under this exterior angle, degrees; 0: off (thesis)
  double ear_closing_min_sj = 0.1;      // ... with tets of at least this scaled Jacobian
  double ear_merge_min_sj = 0;          // ... and ears flatter than that merged where the new tets reach this; 0: off
  bool ear_fill_pits = false;           // ... and ears whose tet also covers a pit's third face closed (core/advance/ear_closing.h)
  // limits
  int max_iterations = 1000;
  double timeout_seconds = 0;  // 0: none
  long long max_tets = 0;      // 0: none
  int threads = 0;             // 0: all cores

  // A run that stalls (vertices frozen short of T) is run again from the start with each of these
  // patches in turn (JSON merge patches of the config; only the advance, start_shape, smoother and
  // refinement sections, which do not change T's distance field, queries, seed or sizing), until one
  // converges. Why: where the front stalls depends chaotically on every setting (each variant stalls
  // on a different ~15% of the models), so a second path usually gets through. Empty: no retry.
  std::vector<nlohmann::json> retry_on_stall;
  // Also retried with those patches: a run that converges with its worst tet under the end stages'
  // floors (advance.frozen_pull_min_sj and frozen_pull_min_dihedral); of the converged attempts the
  // one least under them is kept (experiments/run/retry_policy.h).
  bool retry_under_floors = false;
  // The config with every default filled in, as written beside the output.
  nlohmann::json resolved() const;
};

// Strict parse; `source` names the config in messages.
MeshConfig parse_mesh_config(const nlohmann::json& json);
// The config a retry runs: `base` with the JSON merge patch applied, except that a strategy section
// naming another strategy replaces the base's section (patches are checked at parse).
MeshConfig patched_mesh_config(const MeshConfig& base, const nlohmann::json& patch);

// Reads a JSON file (InputError naming the file on a parse error).
nlohmann::json load_json_file(const std::string& path);
// Parses JSON text (InputError "name: invalid JSON: ..." on a parse error); load_json_file's core.
nlohmann::json parse_json_text(const std::string& name, const std::string& text);

// Applies "a.b.c=value" to a JSON object: value is parsed as JSON if it is valid JSON, else taken as a
// string. Creates intermediate objects.
void apply_override(nlohmann::json& config, const std::string& assignment);

}  // namespace advol
