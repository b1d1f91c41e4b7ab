#include "experiments/config/mesh_config.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>

#include "core/io/json_options.h"
#include "strategies/registry.h"

namespace advol {
namespace {

// What a retry's patch may change: the loop's sections ("advance" and these strategies), not what
// T's distance field, queries, seed and sizing are built from (run_mesh builds those once).
constexpr const char* kRetryStrategies[] = {"start_shape", "smoother", "refinement"};

bool retry_may_change(const std::string& section) {
  return section == "advance" ||
         std::find(std::begin(kRetryStrategies), std::end(kRetryStrategies), section) != std::end(kRetryStrategies);
}

nlohmann::json strategy_spec(JsonOptions& in, const std::string& family, const nlohmann::json& fallback) {
  nlohmann::json spec = in.object(family);  // {} when absent
  if (!spec.contains("name")) spec["name"] = fallback.value("name", "");
  validate_strategy_spec(family, spec);
  return spec;
}

// Options that act on vertices stalled for `stalls` iterations count with the freeze rule's
// counter, and a vertex frozen first is never acted on: each must be below the freeze count.
void require_below_freeze(int stalls, int freeze_after, const std::string& key) {
  if (stalls > 0 && (freeze_after == 0 || stalls >= freeze_after))
    throw InputError(key + ": must be below advance.freeze_after_stalled_iterations (" + std::to_string(freeze_after) +
                     "), which counts the stalls; 0 turns it off");
}

}  // namespace

MeshConfig parse_mesh_config(const nlohmann::json& json) {
  MeshConfig c;
  JsonOptions in(json, "");
  in.string("$schema", "");  // allowed for editors; ignored
  in.string("comment", "");
  c.target_edge_length = in.number("target_edge_length", c.target_edge_length, 1e-4, 0.5);
  c.inactive_threshold = in.number("inactive_threshold", c.inactive_threshold, 1e-4, 1.0);
  c.distance_field = strategy_spec(in, "distance_field", c.distance_field);
  c.target_queries = strategy_spec(in, "target_queries", c.target_queries);
  c.start_shape = strategy_spec(in, "start_shape", c.start_shape);
  c.smoother = strategy_spec(in, "smoother", c.smoother);
  c.refinement = strategy_spec(in, "refinement", c.refinement);
  c.sizing = strategy_spec(in, "sizing", c.sizing);

  JsonOptions adv(in.object("advance"), "advance");
  c.speed_factor = adv.number("speed_factor", c.speed_factor, 1e-3, 1.0);
  c.max_step = adv.number("max_step", c.max_step, 1e-3, 100.0);
  c.max_step_local = adv.number("max_step_local", c.max_step_local, 0.0, 10.0);
  c.coarse_factor = adv.number("coarse_factor", c.coarse_factor, 1.0, 8.0);
  c.coarse_max_thin_fraction = adv.number("coarse_max_thin_fraction", c.coarse_max_thin_fraction, 0.0, 1.0);
  c.coarse_start_max_thin_fraction =
      adv.number("coarse_start_max_thin_fraction", c.coarse_start_max_thin_fraction, 0.0, 1.0);
  c.coarse_lengths_scaled = adv.boolean("coarse_lengths_scaled", c.coarse_lengths_scaled);
  c.coarse_subdivision = adv.boolean("coarse_subdivision", c.coarse_subdivision);
  c.coarse_subdivision_max_thin_fraction =
      adv.number("coarse_subdivision_max_thin_fraction", c.coarse_subdivision_max_thin_fraction, 0.0, 1.0);
  c.freeze_after_stalled_iterations = adv.integer("freeze_after_stalled_iterations", c.freeze_after_stalled_iterations, 0, 100000);
  c.toward_target_after_stalled = adv.integer("toward_target_after_stalled", c.toward_target_after_stalled, 0, 100000);
  require_below_freeze(c.toward_target_after_stalled, c.freeze_after_stalled_iterations, "advance.toward_target_after_stalled");
  c.reactivation_factor = adv.number("reactivation_factor", c.reactivation_factor, 1.0, 100.0);
  c.blocked_refinement_levels = adv.integer("blocked_refinement_levels", c.blocked_refinement_levels, 0, 10);
  c.max_bisections = adv.integer("max_bisections", c.max_bisections, 0, 30);
  c.advance_min_sj = adv.number("advance_min_sj", c.advance_min_sj, 0.0, 1.0);
  c.smoothing_after_advance = adv.integer("smoothing_after_advance", c.smoothing_after_advance, 0, 100);
  c.smoothing_after_refine = adv.integer("smoothing_after_refine", c.smoothing_after_refine, 0, 100);
  c.project_at_end = adv.boolean("project_at_end", c.project_at_end);
  c.final_quality_passes = adv.integer("final_quality_passes", c.final_quality_passes, 0, 100);
  c.final_rounds_min_gain = adv.number("final_rounds_min_gain", c.final_rounds_min_gain, 0.0, 1.0);
  c.needle_collapse_angle = adv.number("needle_collapse_angle", c.needle_collapse_angle, 0.0, 60.0);
  c.boundary_flip_angle = adv.number("boundary_flip_angle", c.boundary_flip_angle, 0.0, 90.0);
  c.boundary_flip_accept_mean_ratio =
      adv.number("boundary_flip_accept_mean_ratio", c.boundary_flip_accept_mean_ratio, 0.0, 1.0);
  c.crease_angle = adv.number("crease_angle", c.crease_angle, 0.0, 180.0);
  c.crease_reach = adv.number("crease_reach", c.crease_reach, 0.0, 2.0);
  c.corner_reach = adv.number("corner_reach", c.corner_reach, 0.0, 2.0);
  c.reflex_snap_after_stalled = adv.integer("reflex_snap_after_stalled", c.reflex_snap_after_stalled, 0, 1000);
  c.reflex_snap_reach = adv.number("reflex_snap_reach", c.reflex_snap_reach, 0.0, 2.0);
  c.reflex_snap_min_line = adv.number("reflex_snap_min_line", c.reflex_snap_min_line, 0.0, 1e6);
  require_below_freeze(c.reflex_snap_after_stalled, c.freeze_after_stalled_iterations, "advance.reflex_snap_after_stalled");
  if (c.reflex_snap_after_stalled > 0 && !(c.crease_angle > 0))
    throw InputError("advance.reflex_snap_after_stalled: needs advance.crease_angle above 0 (the creases it snaps to)");
  c.frozen_pull_min_sj = adv.number("frozen_pull_min_sj", c.frozen_pull_min_sj, 0.0, 1.0);
  c.frozen_pull_min_dihedral = adv.number("frozen_pull_min_dihedral", c.frozen_pull_min_dihedral, 0.0, 70.0);
  c.split_far_faces = adv.boolean("split_far_faces", c.split_far_faces);
  c.projection_min_sj = adv.number("projection_min_sj", c.projection_min_sj, 0.0, 1.0);
  c.final_peel_below_sj = adv.number("final_peel_below_sj", c.final_peel_below_sj, 0.0, 1.0);
  c.relax_worst_tets = adv.boolean("relax_worst_tets", c.relax_worst_tets);
  c.split_worst_tets = adv.boolean("split_worst_tets", c.split_worst_tets);
  c.collapse_stragglers = adv.boolean("collapse_stragglers", c.collapse_stragglers);
  c.final_edge_removal = adv.boolean("final_edge_removal", c.final_edge_removal);
  c.chord_split_fraction = adv.number("chord_split_fraction", c.chord_split_fraction, 0.0, 1.0);
  c.fit_boundary_share = adv.number("fit_boundary_share", c.fit_boundary_share, 0.0, 1.0);
  c.relax_stragglers = adv.boolean("relax_stragglers", c.relax_stragglers);
  c.ear_closing_angle = adv.number("ear_closing_angle", c.ear_closing_angle, 0.0, 120.0);
  c.ear_closing_min_sj = adv.number("ear_closing_min_sj", c.ear_closing_min_sj, 0.0, 1.0);
  c.ear_merge_min_sj = adv.number("ear_merge_min_sj", c.ear_merge_min_sj, 0.0, 1.0);
  c.ear_fill_pits = adv.boolean("ear_fill_pits", c.ear_fill_pits);
  adv.finish();

  for (const nlohmann::json& patch : in.array("retry_on_stall")) {
    const std::string where = "retry_on_stall[" + std::to_string(c.retry_on_stall.size()) + "]";
    if (!patch.is_object()) throw InputError(where + ": expected a JSON object (a patch of the config)");
    for (auto it = patch.begin(); it != patch.end(); ++it)
      if (!retry_may_change(it.key()))
        throw InputError(where + "." + it.key() + ": a retry may change only advance, start_shape, smoother and refinement");
    c.retry_on_stall.push_back(patch);
  }

  c.retry_under_floors = in.boolean("retry_under_floors", c.retry_under_floors);

  JsonOptions lim(in.object("limits"), "limits");
  c.max_iterations = lim.integer("max_iterations", c.max_iterations, 1, 1000000);
  c.timeout_seconds = lim.number("timeout_seconds", c.timeout_seconds, 0, 1e7);
  c.max_tets = lim.integer64("max_tets", c.max_tets, 0, 2000000000LL);
  c.threads = lim.integer("threads", c.threads, 0, 1024);
  lim.finish();
  in.finish();
  for (size_t k = 0; k < c.retry_on_stall.size(); ++k) {  // each retry's config must parse too, now
    try {
      patched_mesh_config(c, c.retry_on_stall[k]);
    } catch (const InputError& e) {
      throw InputError("retry_on_stall[" + std::to_string(k) + "]: " + e.what());
    }
  }
  return c;
}

MeshConfig patched_mesh_config(const MeshConfig& base, const nlohmann::json& patch) {
  nlohmann::json merged = base.resolved();
  merged.erase("retry_on_stall");  // a retry does not retry again
  nlohmann::json rest = patch;
  // A strategy of another name replaces the section: one strategy's options are unknown to another.
  for (const char* family : kRetryStrategies) {
    if (rest.contains(family) && rest[family].is_object() && rest[family].contains("name") &&
        rest[family]["name"] != merged[family]["name"]) {
      merged[family] = rest[family];
      rest.erase(family);
    }
  }
  merged.merge_patch(rest);
  return parse_mesh_config(merged);
}

nlohmann::json MeshConfig::resolved() const {
  auto full = [](const std::string& family, const nlohmann::json& spec) {
    if (family == "start_shape") return make_start_shape(spec).resolved;
    if (family == "smoother") return make_smoother(spec).resolved;
    if (family == "refinement") return make_refinement(spec).resolved;
    return spec;
  };
  return {
      {"target_edge_length", target_edge_length},
      {"inactive_threshold", inactive_threshold},
      {"distance_field", distance_field},
      {"target_queries", target_queries},
      {"start_shape", full("start_shape", start_shape)},
      {"smoother", full("smoother", smoother)},
      {"refinement", full("refinement", refinement)},
      {"sizing", resolved_sizing_spec(sizing)},
      {"advance", {{"speed_factor", speed_factor}, {"max_step", max_step}, {"max_step_local", max_step_local},
                   {"coarse_factor", coarse_factor}, {"coarse_max_thin_fraction", coarse_max_thin_fraction},
                   {"coarse_start_max_thin_fraction", coarse_start_max_thin_fraction},
                   {"coarse_lengths_scaled", coarse_lengths_scaled},
                   {"coarse_subdivision", coarse_subdivision},
                   {"coarse_subdivision_max_thin_fraction", coarse_subdivision_max_thin_fraction},
                   {"max_bisections", max_bisections},
                   {"advance_min_sj", advance_min_sj},
                   {"freeze_after_stalled_iterations", freeze_after_stalled_iterations},
                   {"toward_target_after_stalled", toward_target_after_stalled},
                   {"reactivation_factor", reactivation_factor},
                   {"blocked_refinement_levels", blocked_refinement_levels},
                   {"smoothing_after_advance", smoothing_after_advance},
                   {"smoothing_after_refine", smoothing_after_refine}, {"project_at_end", project_at_end},
                   {"final_quality_passes", final_quality_passes},
                   {"final_rounds_min_gain", final_rounds_min_gain},
                   {"needle_collapse_angle", needle_collapse_angle}, {"boundary_flip_angle", boundary_flip_angle},
                   {"boundary_flip_accept_mean_ratio", boundary_flip_accept_mean_ratio},
                   {"crease_angle", crease_angle}, {"crease_reach", crease_reach}, {"corner_reach", corner_reach},
                   {"reflex_snap_after_stalled", reflex_snap_after_stalled}, {"reflex_snap_reach", reflex_snap_reach},
                   {"reflex_snap_min_line", reflex_snap_min_line},
                   {"frozen_pull_min_sj", frozen_pull_min_sj},
                   {"frozen_pull_min_dihedral", frozen_pull_min_dihedral}, {"split_far_faces", split_far_faces},
                   {"projection_min_sj", projection_min_sj},
                   {"final_peel_below_sj", final_peel_below_sj}, {"relax_worst_tets", relax_worst_tets},
                   {"split_worst_tets", split_worst_tets},
                   {"collapse_stragglers", collapse_stragglers}, {"final_edge_removal", final_edge_removal},
                   {"chord_split_fraction", chord_split_fraction}, {"fit_boundary_share", fit_boundary_share},
                   {"relax_stragglers", relax_stragglers}, {"ear_closing_angle", ear_closing_angle},
                   {"ear_closing_min_sj", ear_closing_min_sj}, {"ear_merge_min_sj", ear_merge_min_sj},
                   {"ear_fill_pits", ear_fill_pits}}},
      {"limits", {{"max_iterations", max_iterations}, {"timeout_seconds", timeout_seconds},
                  {"max_tets", max_tets}, {"threads", threads}}},
      {"retry_on_stall", retry_on_stall},
      {"retry_under_floors", retry_under_floors},
  };
}

nlohmann::json load_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw file_error(path, "cannot open config");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_json_text(path, buffer.str());
}

nlohmann::json parse_json_text(const std::string& name, const std::string& text) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number too large for a double ("1e400").
    throw file_error(name, std::string("invalid JSON: ") + e.what());
  }
}

void apply_override(nlohmann::json& config, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError("--set " + assignment + ": expected key=value");
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  nlohmann::json value;
  // Not JSON (or a number beyond a double, out_of_range): the text itself, which the strict parse refuses
  // where a number is expected.
  try { value = nlohmann::json::parse(text); } catch (const nlohmann::json::exception&) { value = text; }
  nlohmann::json* node = &config;
  size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw InputError("--set " + assignment + ": empty key part");
    if (!node->is_object()) throw InputError("--set " + assignment + ": " + part + " is inside a non-object");
    if (dot == std::string::npos) { (*node)[part] = value; break; }
    node = &(*node)[part];
    if (node->is_null()) *node = nlohmann::json::object();
    start = dot + 1;
  }
}

}  // namespace advol
