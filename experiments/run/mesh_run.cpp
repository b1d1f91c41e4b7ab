#include "experiments/run/mesh_run.h"

#include <tbb/global_control.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "core/advance/advancing_volumes.h"
#include "core/io/atomic_file.h"
#include "core/io/input_error.h"
#include "core/io/tet_writers.h"
#include "core/quality/mesh_quality.h"
#include "core/quality/surface_distance.h"
#include "core/validate/self_intersections.h"
#include "core/geometry/exact_rescale.h"
#include "core/validate/target_surface.h"
#include "experiments/run/iteration_metrics.h"
#include "experiments/run/retry_policy.h"
#include "strategies/registry.h"
#include "strategies/sizing/thickness_sizing.h"
#include "strategies/sizing/thin_fraction.h"
#include "strategies/target/seed.h"

namespace advol {
namespace {

std::atomic<bool> g_interrupted{false};

void on_sigint(int) { g_interrupted = true; }

std::string stem_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  return dot != std::string::npos && (slash == std::string::npos || dot > slash) ? path.substr(0, dot) : path;
}

// Writes one metrics row per iteration (flushed, so a long run can be watched) and the progress line.
class RunObserver : public IterationObserver {
 public:
  RunObserver(const std::string& metrics_path, const TargetFacts& target, const MeshRunOptions& options)
      : out_(metrics_path, std::ios::trunc), target_(target), options_(options), boundary_distance_(target.closest) {
    if (!out_) throw file_error(metrics_path, "cannot open for writing");
  }
  // Rows of a retry carry "attempt" (1, 2, ...); the first attempt's rows have no such key.
  void begin_attempt(int attempt) { attempt_ = attempt; }
  bool on_iteration(const IterationReport& report, const TetMesh& mesh) override {
    nlohmann::json row = iteration_metrics(report, mesh, target_, boundary_distance_);
    if (attempt_ > 0) row["attempt"] = attempt_;
    out_ << row.dump() << '\n';
    out_.flush();
    last_ = row;
    if (!options_.quiet && options_.progress) {
      std::ostream& p = *options_.progress;
      if (attempt_ > 0) p << "retry " << attempt_ << ": ";
      p << "iter " << std::setw(4) << report.iteration << "  active " << report.active_vertices << "/"
        << report.boundary_vertices << "  fronts " << report.fronts << "  fill " << std::fixed
        << std::setprecision(1) << 100.0 * row["fill_fraction"].get<double>() << "%  tets " << row["tets"]
        << "  min SJ " << std::setprecision(3) << row["min_sj"].get<double>() << "  " << std::setprecision(1)
        << report.elapsed_seconds << "s\n" << std::defaultfloat;
      p.flush();
    }
    return !interrupt_requested();
  }
  const nlohmann::json& last() const { return last_; }

 private:
  std::ofstream out_;
  TargetFacts target_;
  MeshRunOptions options_;
  BoundaryDistanceMeter boundary_distance_;
  nlohmann::json last_;
  int attempt_ = 0;
};

// Whether an attempt ran coarse to fine and switched by subdivision (`ran`: its config after the
// thin-fraction gates).
nlohmann::json coarse_flags(const MeshConfig& ran) {
  return {{"coarse_to_fine", ran.coarse_factor > 1}, {"coarse_factor", ran.coarse_factor},
          {"coarse_subdivision", ran.coarse_factor > 1 && ran.coarse_subdivision}};
}

WorstTet worst_tet_of(const MeshQualityBrief& q) { return {q.min_sj, q.min_dihedral_deg}; }

// One attempt of the loop, for the summary: the patch it ran with, coarse_flags, and how it ended.
nlohmann::json attempt_json(const nlohmann::json& patch, const MeshConfig& ran, const AdvanceResult& r,
                            const MeshQualityBrief& q) {
  nlohmann::json j = {{"patch", patch}, {"converged", r.converged}, {"stop_reason", r.stop_reason},
                      {"iterations", r.iterations}, {"loop_seconds", r.seconds},
                      {"min_scaled_jacobian", q.min_sj}, {"mean_scaled_jacobian", q.mean_sj},
                      {"min_dihedral_deg", q.min_dihedral_deg}};
  j.update(coarse_flags(ran));
  return j;
}

nlohmann::json end_stages_json(const std::vector<StageQuality>& stages) {
  nlohmann::json out = nlohmann::json::array();
  for (const StageQuality& s : stages)
    out.push_back({{"stage", s.stage}, {"min_sj", s.min_scaled_jacobian}, {"min_dihedral_deg", s.min_dihedral_deg},
                    {"seconds", s.seconds}});
  return out;
}

nlohmann::json final_round_quality_json(const std::vector<RoundQuality>& rounds) {
  nlohmann::json out = nlohmann::json::array();
  for (const RoundQuality& r : rounds)
    out.push_back({{"mean_sj", r.mean_scaled_jacobian}, {"min_sj", r.min_scaled_jacobian}, {"min_dihedral_deg", r.min_dihedral_deg}});
  return out;
}

// The loop's options from the config, with l, d and the field's tolerance in T's units; the
// timeout is the caller's (a retry gets what the run has left).
AdvanceOptions advance_options(const MeshConfig& config, double l, double d, double field_tolerance) {
  AdvanceOptions o;
  o.target_edge_length = l;
  o.inactive_threshold = d;
  o.field_tolerance = field_tolerance;
  o.speed_factor = config.speed_factor;
  o.max_step = config.max_step * l;
  o.max_step_local = config.max_step_local;
  o.coarse_factor = config.coarse_factor;
  o.coarse_subdivision = config.coarse_subdivision;
  o.max_iterations = config.max_iterations;
  o.max_tets = config.max_tets;
  o.smoothing_after_advance = config.smoothing_after_advance;
  o.smoothing_after_refine = config.smoothing_after_refine;
  o.project_at_end = config.project_at_end;
  o.final_quality_passes = config.final_quality_passes;
  o.final_rounds_min_gain = config.final_rounds_min_gain;
  o.needle_collapse_angle_deg = config.needle_collapse_angle;
  o.boundary_flip_angle_deg = config.boundary_flip_angle;
  o.boundary_flip_accept_mean_ratio = config.boundary_flip_accept_mean_ratio;
  o.crease_angle_deg = config.crease_angle;
  o.crease_reach = config.crease_reach;
  o.corner_reach = config.corner_reach;
  o.reflex_snap_after_stalled_iterations = config.reflex_snap_after_stalled;
  o.reflex_snap_reach = config.reflex_snap_reach;
  o.reflex_snap_min_line = config.reflex_snap_min_line;
  o.frozen_pull_min_scaled_jacobian = config.frozen_pull_min_sj;
  o.frozen_pull_min_dihedral_deg = config.frozen_pull_min_dihedral;
  o.split_far_faces = config.split_far_faces;
  o.projection_min_scaled_jacobian = config.projection_min_sj;
  o.final_peel_below_sj = config.final_peel_below_sj;
  o.relax_worst_tets = config.relax_worst_tets;
  o.split_worst_tets = config.split_worst_tets;
  o.collapse_stragglers = config.collapse_stragglers;
  o.final_edge_removal = config.final_edge_removal;
  o.fit_boundary_share = config.fit_boundary_share;
  o.chord_split_fraction = config.chord_split_fraction;
  o.relax_stragglers = config.relax_stragglers;
  o.ear_closing.max_angle_deg = config.ear_closing_angle;
  o.ear_closing.min_scaled_jacobian = config.ear_closing_min_sj;
  o.ear_closing.merge_min_scaled_jacobian = config.ear_merge_min_sj;
  o.ear_closing.fill_pits = config.ear_fill_pits;
  o.guard.max_bisections = config.max_bisections;
  o.advance_min_scaled_jacobian = config.advance_min_sj;
  o.freeze_after_stalled_iterations = config.freeze_after_stalled_iterations;
  o.toward_target_after_stalled_iterations = config.toward_target_after_stalled;
  o.reactivation_factor = config.reactivation_factor;
  o.blocked_refinement_levels = config.blocked_refinement_levels;
  return o;
}

}  // namespace

void install_interrupt_handler() { std::signal(SIGINT, on_sigint); }
bool interrupt_requested() { return g_interrupted.load(); }

void MeshRunPaths::complete() {
  const std::string stem = stem_of(output);
  if (metrics.empty()) metrics = stem + ".metrics.jsonl";
  if (summary.empty()) summary = stem + ".summary.json";
  if (config_out.empty()) config_out = stem + ".config.json";
}

MeshRunOutcome run_mesh(const MeshRunPaths& paths, const MeshConfig& config, const MeshRunOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  if (!is_tet_mesh_output_extension(paths.output))
    throw file_error(paths.output, "unsupported output format (use .mesh, .vtu or .msh)");
  std::unique_ptr<tbb::global_control> threads;
  if (config.threads > 0)
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, config.threads);
  auto say = [&](const std::string& line) {
    if (!options.quiet && options.progress) *options.progress << line << "\n" << std::flush;
  };

  // An inside-out T is reversed and a tiny or huge one is meshed at unit size (exact power of two);
  // the run works on `target`, the summary speaks in the file's units.
  const TargetSurface prepared = read_target_surface(paths.surface);
  for (const auto& w : prepared.warnings)
    if (options.progress) *options.progress << "advol mesh: warning: " << paths.surface << ": " << w << "\n";
  const TriMesh& target = prepared.surface;
  const double diagonal = prepared.diagonal;
  const double l = config.target_edge_length * diagonal;
  const double d = config.inactive_threshold * l;
  say("advol mesh: " + paths.surface + ": " + std::to_string(target.faces.size()) + " faces, diagonal " +
      std::to_string(diagonal) + ", l = " + std::to_string(l));

  auto field = make_distance_field(config.distance_field, target);
  const ExactTargetQueries exact = make_target_queries(config.target_queries, target);
  const SeedPoint seed = find_seed(*field.strategy, *exact.closest, target);
  const TargetThickness thickness(target, *exact.rays);
  const auto sizing = make_sizing(config.sizing, target, thickness, l);
  const double thin_fraction = thin_volume_fraction(target, *field.strategy, sizing.strategy.get());
  // The coarse loop's sizing, per (coarse_factor, coarse_lengths_scaled): built when an attempt first
  // asks for it, so a retry that patches either runs with the field it names, not the first attempt's.
  struct CoarseSizing {
    Made<SizingField> field;
    double thin_fraction = 0;  // where it (relative to k l) is below k l
  };
  std::map<std::pair<double, bool>, CoarseSizing> coarse_sizings;
  auto coarse_sizing_of = [&](const MeshConfig& c) -> const CoarseSizing& {
    CoarseSizing& s = coarse_sizings[{c.coarse_factor, c.coarse_lengths_scaled}];
    if (c.coarse_factor > 1 && !s.field.strategy) {
      s.field = make_coarse_sizing(c.sizing, target, thickness, l, c.coarse_factor, c.coarse_lengths_scaled);
      if (s.field.strategy) s.thin_fraction = thin_volume_fraction(target, *field.strategy, s.field.strategy.get());
    }
    return s;
  };
  // How much of T the sizing built for k l refines (the gate of a loop that starts above 2 l): built
  // only for the factors a config asks about. Keyed by k alone, as the coarse sizings are: a retry
  // cannot patch the sizing.
  std::map<double, double> thin_fractions_at;
  auto thin_fraction_at = [&](const MeshConfig& c, double k) {
    if (const auto it = thin_fractions_at.find(k); it != thin_fractions_at.end()) return it->second;
    const auto at_k = make_sizing(c.sizing, target, thickness, k * l);
    return thin_fractions_at[k] = thin_volume_fraction(target, *field.strategy, at_k.strategy.get());
  };
  const AabbTree target_tree(face_boxes(target));
  const double setup_seconds = std::chrono::duration<double>(Clock::now() - t0).count();

  // The sampled field is trilinear over voxels: trust it only beyond a voxel diagonal of the threshold.
  const double field_tolerance = std::sqrt(3.0) * field.resolved.value("voxel_size", 0.0) * diagonal;
  const TargetFacts facts{*exact.closest, diagonal, target.signed_volume()};
  RunObserver observer(paths.metrics, facts, options);
  const TargetQueries queries{*field.strategy, *exact.closest, *exact.rays};
  // What an attempt runs: coarse to fine only where T is thick enough (strategies/sizing/thin_fraction.h),
  // and the switch by subdivision, if asked to stop where the coarse sizing refines much of T: with
  // absolute coarse lengths (coarse_lengths_scaled off) the coarse loop runs below k l in the parts
  // thinner than 2 k l, halving their edges overshoots l and the collapses that follow leave flat
  // tets (l = 2%: foot, frog, femur, buste at 12-58% of T: min SJ 0.08-0.17 against 0.21-0.26 without;
  // moai at 5%: 0.19 and 14.6 degrees). Scaled coarse lengths halve onto l everywhere: no gate needed.
  // A loop that would start above 2 l starts at k l only where T is mostly thick at k l / 2 too (the
  // sizing for that length refines at most coarse_start_max_thin_fraction of T), else one level
  // finer: from 4 l the front cannot enter parts that are thin at 2 l, and what it leaves there
  // costs more than the cheaper coarse loop saves (l = 2%, from 4 l everywhere: femur's mean SJ
  // 0.723 -> 0.718, hand_olivier's min SJ 0.218 -> 0.145, devil and fandisk retried: the sizing for
  // 2 l refines 38-100% of those; where it refines at most 20% of T, mean SJ 0.731-0.746 ->
  // 0.735-0.768 on ten models, 0.75 or more on nine).
  auto effective = [&](MeshConfig variant) {
    if (thin_fraction > variant.coarse_max_thin_fraction) variant.coarse_factor = 1;
    while (variant.coarse_factor > 2 &&
           thin_fraction_at(variant, variant.coarse_factor / 2) > variant.coarse_start_max_thin_fraction)
      variant.coarse_factor /= 2;
    if (coarse_sizing_of(variant).thin_fraction > variant.coarse_subdivision_max_thin_fraction)
      variant.coarse_subdivision = false;
    return variant;
  };
  // One attempt of the loop, from a fresh start shape, with `variant`'s strategies and options.
  auto run_attempt = [&](const MeshConfig& variant, double timeout_seconds) {
    auto start = make_start_shape(variant.start_shape);
    auto refinement = make_refinement(variant.refinement);
    auto smoother = make_smoother(variant.smoother);
    AdvanceOptions o = advance_options(variant, l, d, field_tolerance);
    o.timeout_seconds = timeout_seconds;
    // The coarse sizing at each factor the loop runs at (each switch halves it).
    auto coarse_sizing = [&](double k) {
      MeshConfig at_k = variant;
      at_k.coarse_factor = k;
      return coarse_sizing_of(at_k).field.strategy.get();
    };
    const AdvanceInputs in{target, target_tree, queries, *start.strategy, *refinement.strategy, *smoother.strategy,
                           seed.point, seed.distance, sizing.strategy.get(), coarse_sizing};
    return advance_volumes(in, o, &observer);
  };
  const MeshConfig first = effective(config);
  if (first.coarse_factor == 1 && config.coarse_factor > 1)
    say("advol mesh: the sizing refines " + std::to_string(thin_fraction) + " of T's volume: no coarse to fine");
  else if (first.coarse_factor != config.coarse_factor)
    say("advol mesh: the sizing for " + nlohmann::json(first.coarse_factor).dump() + " x l refines " +
        std::to_string(thin_fraction_at(first, first.coarse_factor)) + " of T's volume: coarse to fine from " +
        nlohmann::json(first.coarse_factor).dump() + " x l, not " + nlohmann::json(config.coarse_factor).dump());
  AdvanceResult result = run_attempt(first, config.timeout_seconds);
  const MeshQualityBrief first_quality = mesh_quality_brief(result.mesh);
  WorstTet worst = worst_tet_of(first_quality);
  nlohmann::json attempts = nlohmann::json::array();
  attempts.push_back(attempt_json(nlohmann::json::object(), first, result, first_quality));
  const QualityFloors floors = config.retry_under_floors ? QualityFloors{config.frozen_pull_min_sj, config.frozen_pull_min_dihedral}
                                                         : QualityFloors{};
  // Attempts are deterministic: a retry that would run an attempt already run (the default's first
  // retry, from 2 l, where the first attempt started there already) is skipped.
  auto attempt_key = [](const MeshConfig& c) {
    nlohmann::json key = c.resolved();
    key.erase("retry_on_stall");  // a retry does not retry again (patched_mesh_config)
    // effective() has folded the gates into coarse_factor and coarse_subdivision, and a loop at l
    // alone reads none of the coarse loop's options.
    for (const char* gate : {"coarse_max_thin_fraction", "coarse_start_max_thin_fraction", "coarse_subdivision_max_thin_fraction"}) key["advance"].erase(gate);
    if (c.coarse_factor <= 1)
      for (const char* coarse_only : {"coarse_lengths_scaled", "coarse_subdivision"}) key["advance"].erase(coarse_only);
    return key;
  };
  std::vector<nlohmann::json> tried = {attempt_key(first)};
  int kept = 0;
  MeshConfig kept_variant = first;
  for (size_t k = 0; k < config.retry_on_stall.size() && needs_retry(result, worst, floors); ++k) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    if (config.timeout_seconds > 0 && elapsed >= config.timeout_seconds) break;  // the limit is the whole run's
    const nlohmann::json& patch = config.retry_on_stall[k];
    const MeshConfig variant = effective(patched_mesh_config(config, patch));
    if (std::find(tried.begin(), tried.end(), attempt_key(variant)) != tried.end()) continue;
    tried.push_back(attempt_key(variant));
    const int attempt = static_cast<int>(attempts.size());
    const std::string why = result.converged ? "converged with its worst tet under the floors (scaled Jacobian " +
                                                   std::to_string(worst.scaled_jacobian) + ", dihedral " +
                                                   std::to_string(worst.dihedral_deg) + " degrees)"
                                             : "stalled (" + result.stop_reason + ")";
    say("advol mesh: " + why + "; retry " + std::to_string(attempt) + " from the start with " + patch.dump());
    observer.begin_attempt(attempt);
    AdvanceResult retry = run_attempt(variant, config.timeout_seconds > 0 ? config.timeout_seconds - elapsed : 0.0);
    const MeshQualityBrief retry_quality = mesh_quality_brief(retry.mesh);
    const WorstTet retry_worst = worst_tet_of(retry_quality);
    attempts.push_back(attempt_json(patch, variant, retry, retry_quality));
    if (better_attempt(retry, retry_worst, result, worst, floors)) {
      result = std::move(retry);
      worst = retry_worst;
      kept = attempt;
      kept_variant = variant;
    }
  }

  // The result must be valid by construction; check it anyway and never write an invalid mesh.
  const InvariantReport inv = result.mesh.check_invariants();
  if (!inv.ok) throw std::logic_error("final mesh fails its invariants: " + inv.problems.front());
  const TriMesh boundary = result.mesh.boundary_surface();
  const SelfIntersections si = find_self_intersections(boundary.vertices, boundary.faces,
                                                       std::vector<char>(boundary.faces.size(), 1), 1);
  if (si.pairs > 0) throw std::logic_error("final mesh boundary self-intersects (" + std::to_string(si.pairs) + " pairs)");

  const MeshQuality q = mesh_quality(result.mesh);
  const SurfaceDistance dist = surface_distance(boundary, target);
  nlohmann::json resolved = config.resolved();
  resolved["distance_field"] = field.resolved;
  nlohmann::json summary = {
      {"advol_version", ADVOL_VERSION},
      {"surface", paths.surface},
      {"output", paths.output},
      {"converged", result.converged},
      {"stop_reason", result.stop_reason},
      {"iterations", result.iterations},
      {"seconds", std::chrono::duration<double>(Clock::now() - t0).count()},
      {"setup_seconds", setup_seconds},
      {"loop_seconds", result.seconds},
      {"target", {{"faces", target.faces.size()}, {"diagonal", prepared.report.bbox_diagonal},
                  {"volume", prepared.report.signed_volume}, {"scale_exponent", prepared.scale_exponent}}},
      {"warnings", prepared.warnings},
      {"target_edge_length", prepared.to_file_units(l)},
      {"inactive_threshold", prepared.to_file_units(d)},
      {"seed", {{"point", {prepared.to_file_units(seed.point.x()), prepared.to_file_units(seed.point.y()),
                           prepared.to_file_units(seed.point.z())}},
                {"distance", prepared.to_file_units(seed.distance)}}},
      {"vertices", q.vertices},
      {"tets", q.tets},
      {"boundary_faces", boundary.faces.size()},
      {"inverted_tets", q.inverted + q.degenerate},
      {"scaled_jacobian", {{"min", q.scaled_jacobian.min}, {"mean", q.scaled_jacobian.mean}, {"max", q.scaled_jacobian.max}}},
      {"min_dihedral_deg", q.min_dihedral_deg.min},
      {"max_dihedral_deg", q.max_dihedral_deg.max},
      {"fill_fraction", target.signed_volume() > 0 ? q.total_volume / target.signed_volume() : 0},
      {"distance_percent_of_diagonal",
       {{"hausdorff", dist.percent(dist.hausdorff)},
        {"mesh_to_target_max", dist.percent(dist.mesh_to_target.max)},
        {"mesh_to_target_mean", dist.percent(dist.mesh_to_target.mean)},
        {"target_to_mesh_max", dist.percent(dist.target_to_mesh.max)},
        {"target_to_mesh_mean", dist.percent(dist.target_to_mesh.mean)}}},
      {"needle_collapses", boundary_edit_stats_json(result.needle_collapses, "needles", "collapsed")},
      {"boundary_flips", boundary_edit_stats_json(result.boundary_flips, "candidates", "flipped")},
      {"projection_moves", move_stats_json(result.projection_moves)},
      {"far_face_splits", result.far_face_splits},
      {"final_peels", result.final_peels},
      {"relaxed_pulls", result.relaxed_pulls},
      {"relaxed_splits", result.relaxed_splits},
      {"ears_closed", result.ears_closed},
      {"ears_merged", result.ears_merged},
      {"ears_pits", result.ears_pits},
      {"end_stages", end_stages_json(result.end_stages)},
      {"worst_tet_relaxation", {{"tets_under_floors_before", result.worst_tet_relaxation.tets_under_floors_before},
                                {"tets_under_floors_after", result.worst_tet_relaxation.tets_under_floors_after},
                                {"moves", result.worst_tet_relaxation.moves}}},
      {"worst_tet_splits", {{"tets_under_floors_before", result.worst_tet_splits.tets_under_floors_before},
                            {"tets_under_floors_after", result.worst_tet_splits.tets_under_floors_after},
                            {"splits", result.worst_tet_splits.splits},
                            {"put_back", result.worst_tet_splits.put_back},
                            {"skipped", result.worst_tet_splits.skipped}}},
      {"final_edge_removals", result.final_edge_removals},
      {"final_rounds", result.final_rounds},
      {"final_round_quality", final_round_quality_json(result.final_round_quality)},
      {"straggler_collapses", {{"stragglers", result.straggler_collapses.stragglers},
                               {"collapsed", result.straggler_collapses.collapsed},
                               {"refused_topology", result.straggler_collapses.refused_topology},
                               {"refused_quality", result.straggler_collapses.refused_quality},
                               {"refused_distance", result.straggler_collapses.refused_distance},
                               {"refused_intersection", result.straggler_collapses.refused_intersection}}},
      {"frozen_pulls", move_stats_json(result.frozen_pulls)},
      {"boundary_fit", move_stats_json(result.boundary_fit)},
      {"reflex_snaps", move_stats_json(result.reflex_snaps)},
      {"crease_fit", {{"corners", move_stats_json(result.crease_fit.corners)}, {"creases", move_stats_json(result.crease_fit.creases)}, {"splits", result.crease_fit.splits}}},
      {"attempts", attempts},
      {"kept_attempt", kept},
      {"thin_volume_fraction", thin_fraction},
      {"coarse_thin_volume_fraction", coarse_sizing_of(kept_variant).thin_fraction},  // of the kept attempt
  };
  summary.update(coarse_flags(kept_variant));
  // Exact, so the checks above hold for the written coordinates too.
  if (!scale_exactly(result.mesh.positions, -prepared.scale_exponent))
    throw std::logic_error("the mesh cannot be scaled back to the file's units exactly");
  write_tet_mesh(result.mesh, paths.output);
  write_file_atomically(paths.config_out, [&](std::ostream& s) { s << resolved.dump(2) << "\n"; });
  write_file_atomically(paths.summary, [&](std::ostream& s) { s << summary.dump(2) << "\n"; });
  return {result.converged, summary};
}

}  // namespace advol
