#pragma once
// Quality of a whole tet mesh: statistics of the per-tet measures (tet_quality.h) over the live
// tets, the exact count of inverted and flat tets, and the volume against a target surface.
// Every figure is identical for any number of TBB threads.
#include <vector>

#include "core/mesh/tet_mesh.h"
#include "core/mesh/tri_mesh.h"
#include "core/quality/stats.h"
#include "core/quality/tet_quality.h"

namespace advol {

// Histogram ranges, fixed so that histograms of different meshes can be compared bin by bin.
inline constexpr double kScaledJacobianRange[2] = {0.0, 1.0};
inline constexpr double kMinDihedralRange[2] = {0.0, 90.0};
inline constexpr double kMaxDihedralRange[2] = {0.0, 180.0};
inline constexpr double kRadiusRatioRange[2] = {0.0, 1.0};
// A positively oriented tet with a scaled Jacobian below this is "near-degenerate".
inline constexpr double kNearDegenerateJacobian = 1e-6;

struct MeshQuality {
  long tets = 0;      // live tets
  long vertices = 0;  // vertices used by a live tet
  ScalarStats scaled_jacobian, min_dihedral_deg, max_dihedral_deg, radius_ratio;
  long inverted = 0;         // exact orient3d < 0
  long degenerate = 0;       // exact orient3d == 0
  long near_degenerate = 0;  // orient3d > 0 but scaled Jacobian < kNearDegenerateJacobian
  double total_volume = 0;   // sum of signed tet volumes
};

// tet_quality() of every tet slot (dead slots hold a default TetQuality), computed in parallel.
std::vector<TetQuality> per_tet_quality(const TetMesh& mesh);

MeshQuality mesh_quality(const TetMesh& mesh);

// The figures recorded after every iteration and end-of-run stage, bit for bit mesh_quality's (min and
// mean over the finite values, exact orientation counts), without its percentiles, histograms, radius
// and mean ratios: sorting every tet's four measures each iteration was a tenth of a run (bone, l = 2%).
struct MeshQualityBrief {
  long tets = 0;
  long vertices = 0;
  double min_sj = 0, mean_sj = 0;  // over the finite scaled Jacobians (0 if none)
  double min_dihedral_deg = 0;     // over the finite minimum dihedral angles (0 if none)
  long inverted = 0;               // exact orient3d < 0
  long degenerate = 0;             // exact orient3d == 0
  double total_volume = 0;
};
MeshQualityBrief mesh_quality_brief(const TetMesh& mesh);

// The smallest scaled Jacobian of a few tets (1 if there are none), for local operators weighing a
// plan: of tets a plan would create, or of live tets by slot (the ones it would replace).
double worst_scaled_jacobian(const TetMesh& mesh, const std::vector<Tet>& tets);
double worst_scaled_jacobian(const TetMesh& mesh, const std::vector<int>& tets);

struct VolumeComparison {
  double mesh_volume = 0;
  double surface_volume = 0;  // TriMesh::signed_volume()
  double ratio = 0;           // mesh / surface (0 if the surface encloses no volume)
};
VolumeComparison compare_volume(const MeshQuality& quality, const TriMesh& surface);

}  // namespace advol
