#include "core/quality/quality_json.h"

#include <cmath>

namespace advol {
namespace {

nlohmann::json one_sided(const OneSidedDistance& d, const SurfaceDistance& all) {
  return {{"max", d.max}, {"mean", d.mean}, {"max_percent", all.percent(d.max)},
          {"mean_percent", all.percent(d.mean)}, {"samples", d.samples}};
}

}  // namespace

nlohmann::json to_json(const ScalarStats& s) {
  return {{"count", s.count},
          {"non_finite", s.non_finite},
          {"min", s.min},
          {"mean", s.mean},
          {"max", s.max},
          {"p1", s.p1},
          {"p5", s.p5},
          {"p50", s.p50},
          {"p95", s.p95},
          {"p99", s.p99},
          {"histogram",
           {{"lo", s.histogram.lo},
            {"hi", s.histogram.hi},
            {"counts", s.histogram.counts},
            {"below", s.histogram.below},
            {"above", s.histogram.above}}}};
}

nlohmann::json to_json(const MeshQuality& q) {
  return {{"tets", q.tets},
          {"vertices", q.vertices},
          {"volume", q.total_volume},
          {"inverted", q.inverted},
          {"degenerate", q.degenerate},
          {"near_degenerate", q.near_degenerate},
          {"scaled_jacobian", to_json(q.scaled_jacobian)},
          {"min_dihedral_deg", to_json(q.min_dihedral_deg)},
          {"max_dihedral_deg", to_json(q.max_dihedral_deg)},
          {"radius_ratio", to_json(q.radius_ratio)}};
}

nlohmann::json to_json(const SurfaceDistance& d) {
  return {{"mesh_to_target", one_sided(d.mesh_to_target, d)},
          {"target_to_mesh", one_sided(d.target_to_mesh, d)},
          {"hausdorff", d.hausdorff},
          {"hausdorff_percent", d.percent(d.hausdorff)},
          {"target_diagonal", d.target_diagonal},
          {"sample_spacing", std::sqrt(d.area_per_sample)}};
}

nlohmann::json to_json(const VolumeComparison& v) {
  return {{"mesh_volume", v.mesh_volume}, {"surface_volume", v.surface_volume}, {"ratio", v.ratio}};
}

}  // namespace advol
