#include "experiments/run/iteration_metrics.h"

#include <tbb/parallel_for.h>

#include "core/quality/mesh_quality.h"
#include "core/quality/stats.h"

namespace advol {

BoundaryDistance BoundaryDistanceMeter::measure(const TetMesh& mesh) {
  const std::vector<char> on_boundary = mesh.boundary_vertex_flags();
  std::vector<int> verts;
  for (int v = 0; v < mesh.num_vertices(); ++v) if (on_boundary[v]) verts.push_back(v);
  std::vector<double> d(verts.size());
  tbb::parallel_for(size_t(0), verts.size(), [&](size_t k) {
    const Vec3& p = mesh.positions[verts[k]];
    const double* known = distances_.find(p);
    d[k] = known ? *known : closest_.closest(p).distance;
  });
  for (size_t k = 0; k < verts.size(); ++k) distances_.keep(mesh.positions[verts[k]], d[k]);
  distances_.next_pass();
  BoundaryDistance out;
  if (d.empty()) return out;
  out.max = *std::max_element(d.begin(), d.end());
  out.mean = deterministic_sum(d) / static_cast<double>(d.size());
  return out;
}

nlohmann::json move_stats_json(const MoveStats& m) {
  return nlohmann::json{{"accepted", m.accepted}, {"bisected", m.bisected}, {"undone", m.undone}};
}

nlohmann::json boundary_edit_stats_json(const BoundaryEditStats& f, const char* candidates, const char* applied) {
  return {{candidates, f.candidates}, {applied, f.applied}, {"refused_topology", f.refused_topology},
          {"refused_quality", f.refused_quality}, {"refused_distance", f.refused_distance},
          {"refused_intersection", f.refused_intersection}};
}

nlohmann::json iteration_metrics(const IterationReport& r, const TetMesh& mesh, const TargetFacts& target,
                                 BoundaryDistanceMeter& boundary_distance) {
  const MeshQualityBrief q = mesh_quality_brief(mesh);
  const BoundaryDistance dist = boundary_distance.measure(mesh);
  return {
      {"iteration", r.iteration},
      {"elapsed_s", r.elapsed_seconds},
      {"time_s", {{"advance", r.seconds.advance}, {"refine", r.seconds.refine}, {"smooth", r.seconds.smooth},
                  {"checks", r.seconds.checks}}},
      {"vertices", q.vertices},
      {"tets", q.tets},
      {"boundary_vertices", r.boundary_vertices},
      {"active_vertices", r.active_vertices},
      {"active_by_ray", r.active_by_ray},
      {"frozen_vertices", r.frozen_vertices},
      {"fronts", r.fronts},
      {"advance_moves", move_stats_json(r.advance_moves)},
      {"ears", {{"candidates", r.ears.candidates}, {"closed", r.ears.closed}, {"pits", r.ears.pits},
                {"merged", r.ears.merged},
                {"refused_shape", r.ears.refused_shape}, {"refused_topology", r.ears.refused_topology},
                {"refused_boundary", r.ears.refused_boundary}, {"refused_target", r.ears.refused_target}}},
      {"boundary_flips", boundary_edit_stats_json(r.boundary_flips, "candidates", "flipped")},
      {"smooth_moves", move_stats_json(r.smooth_moves)},
      {"advance_refusals", {{"inverted", r.advance_refusals.inverted},
                            {"self_intersection", r.advance_refusals.self_intersection},
                            {"target_crossing", r.advance_refusals.target_crossing}}},
      {"refine", {{"long_edges", r.refine.long_edges}, {"splits", r.refine.splits},
                  {"collapses", r.refine.collapses}, {"peeled", r.refine.peeled}, {"flips", r.refine.flips},
                  {"postponed", r.refine.postponed}, {"unflippable", r.refine.unflippable}}},
      {"min_sj", q.min_sj},
      {"mean_sj", q.mean_sj},
      {"min_dihedral_deg", q.min_dihedral_deg},
      {"inverted_tets", q.inverted + q.degenerate},
      {"max_distance_rel", target.diagonal > 0 ? dist.max / target.diagonal : 0},
      {"mean_distance_rel", target.diagonal > 0 ? dist.mean / target.diagonal : 0},
      {"fill_fraction", target.volume > 0 ? q.total_volume / target.volume : 0},
  };
}

}  // namespace advol
