#pragma once
// Validation of a target surface T: the properties advancing volumes relies on (closed, manifold,
// consistently oriented outward, one component of genus 0, no degenerate faces, no self-intersection),
// each counted so a report can say what is wrong and how much. Definitions and reason strings follow
// the shared checker (shared/data/check_surface.py), so verdicts can be compared file by file.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/mesh/tri_mesh.h"

namespace advol {

struct SurfaceReport {
  // Sizes. Faces with an index out of range are counted in invalid_faces and left out of every test.
  int vertices = 0;                // all vertices of the mesh
  int referenced_vertices = 0;     // used by some face (the V of the Euler characteristic)
  int unreferenced_vertices = 0;   // warning only
  int duplicate_vertices = 0;      // referenced vertices at exactly the position of an earlier one
  int nonfinite_vertices = 0;      // referenced vertices with a NaN/Inf coordinate
  int faces = 0;
  int invalid_faces = 0;
  int edges = 0;
  double bbox_diagonal = 0;        // of the referenced vertices
  double edge_length_min = 0, edge_length_mean = 0, edge_length_max = 0;

  // Topology.
  int boundary_edges = 0;          // edges with one face
  int nonmanifold_edges = 0;       // edges with more than two faces
  int nonmanifold_vertices = 0;    // vertices whose faces form more than one fan
  int misoriented_edges = 0;       // two-face edges traversed in the same direction by both faces
  int components = 0;              // of faces connected through edges
  long euler_characteristic = 0;   // referenced V - E + F
  bool closed = false;             // no boundary and no non-manifold edge
  bool edge_manifold = false;
  bool vertex_manifold = false;
  bool oriented = false;
  // Defined only when closed and vertex-manifold: (2C - chi) / 2 (a half integer if non-orientable).
  std::optional<double> genus;

  // Geometry.
  double signed_volume = 0;
  std::optional<bool> outward;     // signed volume > 0; defined only when closed, oriented, not empty
  int degenerate_faces = 0;        // = degenerate_index + degenerate_area
  int degenerate_index = 0;        // a repeated vertex index
  int degenerate_area = 0;         // exactly collinear corners, or 2*area <= 1e-12 * longest_edge^2
  bool self_intersections_tested = false;
  long long self_intersecting_pairs = 0;
  std::vector<std::array<int, 2>> intersecting_pairs_sample;  // the first few (i < j), by i then j

  bool valid = false;
  std::vector<std::string> reasons;   // why it is not valid, e.g. "open (6 boundary edges)"
  std::vector<std::string> warnings;  // harmless oddities, e.g. "3 unreferenced vertices"
};

struct SurfaceCheckOptions {
  bool self_intersections = true;  // the most expensive test; off = not tested, not counted as valid-breaking
  int pair_sample_size = 10;
};

SurfaceReport check_surface(const TriMesh& mesh, const SurfaceCheckOptions& options = {});

// The reason check_surface gives for a closed, oriented surface of negative volume.
inline constexpr const char* kInsideOutReason = "inside-out (negative volume)";

// Every field, with null for the undefined genus / outward.
nlohmann::json to_json(const SurfaceReport& report);
// Lets `nlohmann::json j = report;` work too.
void to_json(nlohmann::json& j, const SurfaceReport& report);

}  // namespace advol
