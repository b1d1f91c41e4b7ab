// SurfaceReport as JSON, for `advol check --json` and run summaries.
#include <nlohmann/json.hpp>

#include "core/validate/surface_check.h"

namespace advol {
namespace {

// An integer genus as an integer; a half-integer one (non-orientable) as a number; none as null.
nlohmann::json genus_json(const std::optional<double>& genus) {
  if (!genus) return nullptr;
  if (*genus == static_cast<double>(static_cast<long long>(*genus))) return static_cast<long long>(*genus);
  return *genus;
}

}  // namespace

void to_json(nlohmann::json& j, const SurfaceReport& r) {
  j = nlohmann::json{
      {"valid", r.valid},
      {"reasons", r.reasons},
      {"warnings", r.warnings},
      {"vertices", r.vertices},
      {"referenced_vertices", r.referenced_vertices},
      {"unreferenced_vertices", r.unreferenced_vertices},
      {"duplicate_vertices", r.duplicate_vertices},
      {"nonfinite_vertices", r.nonfinite_vertices},
      {"faces", r.faces},
      {"invalid_faces", r.invalid_faces},
      {"edges", r.edges},
      {"bbox_diagonal", r.bbox_diagonal},
      {"edge_length", {{"min", r.edge_length_min}, {"mean", r.edge_length_mean}, {"max", r.edge_length_max}}},
      {"closed", r.closed},
      {"boundary_edges", r.boundary_edges},
      {"edge_manifold", r.edge_manifold},
      {"nonmanifold_edges", r.nonmanifold_edges},
      {"vertex_manifold", r.vertex_manifold},
      {"nonmanifold_vertices", r.nonmanifold_vertices},
      {"oriented", r.oriented},
      {"misoriented_edges", r.misoriented_edges},
      {"signed_volume", r.signed_volume},
      {"outward", r.outward ? nlohmann::json(*r.outward) : nlohmann::json(nullptr)},
      {"components", r.components},
      {"euler_characteristic", r.euler_characteristic},
      {"genus", genus_json(r.genus)},
      {"degenerate_faces", r.degenerate_faces},
      {"degenerate_index", r.degenerate_index},
      {"degenerate_area", r.degenerate_area},
      {"self_intersections_tested", r.self_intersections_tested},
      {"self_intersecting_pairs", r.self_intersecting_pairs},
      {"intersecting_pairs_sample", r.intersecting_pairs_sample},
  };
}

nlohmann::json to_json(const SurfaceReport& report) {
  nlohmann::json j;
  to_json(j, report);
  return j;
}

}  // namespace advol
