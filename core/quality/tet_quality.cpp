#include "core/quality/tet_quality.h"

#include <algorithm>
#include <cmath>

#include "core/mesh/tet_mesh.h"

namespace advol {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSqrt2 = 1.41421356237309504880;

double determinant(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return (b - a).dot((c - a).cross(d - a));
}

double sign_of(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }

// In tet_mean_ratio's order of additions, so callers that need the sum get its bits.
double squared_edge_sum(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return (b - a).squaredNorm() + (c - a).squaredNorm() + (d - a).squaredNorm() + (c - b).squaredNorm() +
         (d - b).squaredNorm() + (d - c).squaredNorm();
}

}  // namespace

double tet_signed_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return determinant(a, b, c, d) / 6.0;
}

double tet_scaled_jacobian(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const double jac = determinant(a, b, c, d);
  // Squared edge lengths, indexed like kTetEdge: 01 02 03 12 13 23.
  const double l01 = (b - a).squaredNorm(), l02 = (c - a).squaredNorm(), l03 = (d - a).squaredNorm();
  const double l12 = (c - b).squaredNorm(), l13 = (d - b).squaredNorm(), l23 = (d - c).squaredNorm();
  const double corner2 = std::max({l01 * l02 * l03, l01 * l12 * l13, l02 * l12 * l23, l03 * l13 * l23});
  // Verdict also bounds the denominator below by |J|, which keeps the value in [-sqrt2, sqrt2]
  // when rounding makes the product of lengths smaller than the determinant.
  const double denominator = std::max(std::sqrt(corner2), std::fabs(jac));
  if (!(denominator > 0)) return 0.0;
  return kSqrt2 * jac / denominator;
}

namespace {

// Face normals in the kTetFace order: all outward for a positive tet, all inward for an inverted
// one; the angle between two of them is the same either way. False if a face has zero area.
bool face_normals(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, Vec3 (&n)[4]) {
  const Vec3 p[4] = {a, b, c, d};
  for (int f = 0; f < 4; ++f) {
    const Vec3& q0 = p[kTetFace[f][0]];
    n[f] = (p[kTetFace[f][1]] - q0).cross(p[kTetFace[f][2]] - q0);
    if (n[f].squaredNorm() == 0) return false;
  }
  return true;
}

// The two faces that share edge e of kTetEdge are those opposite its two other vertices, which are
// the opposite edge kTetEdge[5 - e] (01-23, 02-13, 03-12).
double dihedral_at_edge_deg(const Vec3 (&n)[4], int e) {
  const auto [k, l] = kTetEdge[5 - e];
  // atan2 is accurate near 0 and 180 degrees, where acos of a dot product is not.
  const double between_normals = std::atan2(n[k].cross(n[l]).norm(), n[k].dot(n[l]));
  return 180.0 - between_normals * (180.0 / kPi);
}

}  // namespace

std::array<double, 6> tet_dihedral_angles_deg(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  std::array<double, 6> angles{};
  Vec3 n[4];
  if (!face_normals(a, b, c, d, n)) {  // a face of zero area: angles undefined, report the extremes
    angles.fill(90.0);
    angles[0] = 0.0;
    angles[5] = 180.0;
    return angles;
  }
  for (int e = 0; e < 6; ++e) angles[e] = dihedral_at_edge_deg(n, e);
  return angles;
}

double tet_min_dihedral_deg(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  Vec3 n[4];
  if (!face_normals(a, b, c, d, n)) return 0.0;
  // The smallest dihedral angle is at the edge whose two normals point most apart (least cosine).
  // The cosines decide which edges to measure; every edge within 1e-9 of the least is measured with
  // atan2, which covers the cosines' rounding (1e-16) and their flatness near 180 degrees, so the
  // result is the minimum of all six atan2 angles, with one or two atan2 calls instead of six.
  double cosine[6], least = 2;
  double inverse_norm[4];
  for (int f = 0; f < 4; ++f) inverse_norm[f] = 1.0 / n[f].norm();
  for (int e = 0; e < 6; ++e) {
    const auto [k, l] = kTetEdge[5 - e];
    cosine[e] = n[k].dot(n[l]) * inverse_norm[k] * inverse_norm[l];
    if (std::isnan(cosine[e])) return cosine[e];  // as the six-angle minimum of a NaN tet
    least = std::min(least, cosine[e]);
  }
  double smallest = 180.0;
  for (int e = 0; e < 6; ++e)
    if (cosine[e] <= least + 1e-9) smallest = std::min(smallest, dihedral_at_edge_deg(n, e));
  return smallest;
}

double tet_radius_ratio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 u = b - a, v = c - a, w = d - a;
  const double jac = u.dot(v.cross(w));
  // Circumcentre - a = numerator / (2J), so R = |numerator| / (2|J|); inradius r = |J| / (2S)
  // with S the total face area; hence 3r/R = 3 J^2 / (S |numerator|).
  const Vec3 numerator = u.squaredNorm() * v.cross(w) + v.squaredNorm() * w.cross(u) + w.squaredNorm() * u.cross(v);
  const double area_sum = 0.5 * (u.cross(v).norm() + v.cross(w).norm() + w.cross(u).norm() +
                                 (c - b).cross(d - b).norm());
  const double denominator = area_sum * numerator.norm();
  if (jac == 0 || !(denominator > 0)) return 0.0;
  return sign_of(jac) * std::min(1.0, 3.0 * jac * jac / denominator);
}

double tet_mean_ratio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return tet_mean_ratio(tet_signed_volume(a, b, c, d), squared_edge_sum(a, b, c, d));
}

bool tet_mean_ratio_below(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, double threshold) {
  const double volume = tet_signed_volume(a, b, c, d);
  const double edges2 = squared_edge_sum(a, b, c, d);
  if (volume > 0 && threshold > 0 && threshold <= 1) {
    // mean ratio >= threshold  <=>  9 V^2 >= (threshold S / 12)^3 (the min with 1 cannot matter).
    const double cubed = 9.0 * volume * volume, k = threshold * edges2 / 12.0, bound = k * k * k;
    if (std::isnormal(cubed) && std::isnormal(bound)) {
      if (cubed > bound * (1 + 1e-9)) return false;
      if (cubed < bound * (1 - 1e-9)) return true;
    }
  }
  return tet_mean_ratio(volume, edges2) < threshold;
}

double tet_mean_ratio(double volume, double edges2) {
  if (volume == 0 || !(edges2 > 0)) return 0.0;
  return sign_of(volume) * std::min(1.0, 12.0 * std::cbrt(9.0 * volume * volume) / edges2);
}

TetQuality tet_quality(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  TetQuality q;
  q.volume = tet_signed_volume(a, b, c, d);
  q.scaled_jacobian = tet_scaled_jacobian(a, b, c, d);
  const auto angles = tet_dihedral_angles_deg(a, b, c, d);
  q.min_dihedral_deg = *std::min_element(angles.begin(), angles.end());
  q.max_dihedral_deg = *std::max_element(angles.begin(), angles.end());
  q.radius_ratio = tet_radius_ratio(a, b, c, d);
  q.mean_ratio = tet_mean_ratio(a, b, c, d);
  return q;
}

}  // namespace advol
