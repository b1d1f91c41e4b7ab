#pragma once
// JSON forms of the quality and fidelity figures, shared by `advol quality --json` and the run
// summaries, so that every consumer sees the same keys.
#include <nlohmann/json.hpp>

#include "core/quality/mesh_quality.h"
#include "core/quality/surface_distance.h"

namespace advol {

// {count, non_finite, min, mean, max, p1, p5, p50, p95, p99, histogram{lo, hi, counts[20], below, above}}
nlohmann::json to_json(const ScalarStats& s);
// {tets, vertices, volume, inverted, degenerate, near_degenerate, scaled_jacobian{...},
//  min_dihedral_deg{...}, max_dihedral_deg{...}, radius_ratio{...}}
nlohmann::json to_json(const MeshQuality& q);
// {mesh_to_target{max, mean, max_percent, mean_percent, samples}, target_to_mesh{...}, hausdorff,
//  hausdorff_percent, target_diagonal, sample_spacing}
nlohmann::json to_json(const SurfaceDistance& d);
// {mesh_volume, surface_volume, ratio}
nlohmann::json to_json(const VolumeComparison& v);

}  // namespace advol
