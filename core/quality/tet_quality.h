#pragma once
// Shape measures of one tetrahedron, all in double precision (the exact sign of a tet is
// orient3d's job; these are for statistics, histograms and VTU fields).
//
// Conventions (a regular tet scores 1 in every normalized measure):
// - volume: signed, positive when orient3d(a,b,c,d) > 0.
// - scaled_jacobian: Verdict's v_tet_scaled_jacobian: sqrt(2) * J / max(L0..L3, |J|), where
//   J = det[b-a, c-a, d-a] (the same at every corner) and Li is the product of the three edge
//   lengths at corner i. For J > 0 this is the minimum over the corners of sqrt(2)*J/Li. It is
//   negative for inverted tets (there it is Verdict's value, the corner closest to 0).
//   Verdict returns DBL_MAX for a tet whose edges all vanish; we return 0.
// - dihedral angles: the six interior angles between face planes, in degrees; unsigned (an
//   inverted tet has the angles of its mirror image). A tet with a zero-area face reports min 0
//   and max 180.
// - radius_ratio: 3 * inradius / circumradius (the normalized radius ratio, in [0, 1]),
//   multiplied by the sign of the volume so inverted tets are negative. Verdict's
//   v_tet_radius_ratio / aspect_beta is the inverse, circumradius / (3 * inradius), >= 1.
// - mean_ratio: 12 * (3|V|)^(2/3) / (sum of squared edge lengths), signed like the volume.
#include <array>

#include "core/geometry/vec3.h"

namespace advol {

struct TetQuality {
  double volume = 0;
  double scaled_jacobian = 0;
  double min_dihedral_deg = 0;
  double max_dihedral_deg = 0;
  double radius_ratio = 0;
  double mean_ratio = 0;
};

double tet_signed_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
double tet_scaled_jacobian(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
// Dihedral angle at each edge, in the order of kTetEdge (01, 02, 03, 12, 13, 23), in degrees.
std::array<double, 6> tet_dihedral_angles_deg(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
// The smallest of those six angles (bit for bit), computed with one or two atan2 calls instead of
// six: for the scans over every tet (per-iteration metrics, projection floors). 0 for a flat face.
double tet_min_dihedral_deg(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
double tet_radius_ratio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
double tet_mean_ratio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
// The same from a tet's signed volume and sum of squared edge lengths, for callers that have both.
double tet_mean_ratio(double signed_volume, double squared_edges);
// Exactly tet_mean_ratio(a, b, c, d) < threshold, without the cube root where the cubed comparison
// decides by a margin a million times the rounding of either side: for scans over every tet.
bool tet_mean_ratio_below(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, double threshold);

TetQuality tet_quality(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

}  // namespace advol
