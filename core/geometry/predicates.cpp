#include "core/geometry/predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

namespace advol {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = K::Point_3;

inline P pt(const Vec3& v) { return P(v.x(), v.y(), v.z()); }

// A triangle whose corners are collinear is tested as the segment spanning it.
bool segment_hits(const P& p, const P& q, const P& a, const P& b, const P& c);

K::Segment_3 spanning_segment(const P& a, const P& b, const P& c) {
  // The two extreme points of three collinear points in lexicographic order.
  P lo = a, hi = a;
  for (const P* x : {&b, &c}) {
    if (CGAL::compare_xyz(*x, lo) == CGAL::SMALLER) lo = *x;
    if (CGAL::compare_xyz(*x, hi) == CGAL::LARGER) hi = *x;
  }
  return K::Segment_3(lo, hi);
}

bool segment_hits(const P& p, const P& q, const P& a, const P& b, const P& c) {
  if (CGAL::collinear(a, b, c)) {
    auto s = spanning_segment(a, b, c);
    if (p == q) return s.has_on(p);
    if (s.is_degenerate()) return K::Segment_3(p, q).has_on(s.source());
    return CGAL::do_intersect(K::Segment_3(p, q), s);
  }
  K::Triangle_3 t(a, b, c);
  if (p == q) return t.has_on(p);
  return CGAL::do_intersect(K::Segment_3(p, q), t);
}

}  // namespace

int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  // CGAL::orientation(p,q,r,s) is POSITIVE when det[q-p, r-p, s-p] > 0.
  return static_cast<int>(CGAL::orientation(pt(a), pt(b), pt(c), pt(d)));
}

bool collinear(const Vec3& a, const Vec3& b, const Vec3& c) {
  return CGAL::collinear(pt(a), pt(b), pt(c));
}

bool triangles_intersect(const Vec3& a0, const Vec3& a1, const Vec3& a2,
                         const Vec3& b0, const Vec3& b1, const Vec3& b2) {
  const P A0 = pt(a0), A1 = pt(a1), A2 = pt(a2), B0 = pt(b0), B1 = pt(b1), B2 = pt(b2);
  const bool a_flat = CGAL::collinear(A0, A1, A2), b_flat = CGAL::collinear(B0, B1, B2);
  if (a_flat) {
    auto s = spanning_segment(A0, A1, A2);
    return segment_hits(s.source(), s.target(), B0, B1, B2);
  }
  if (b_flat) {
    auto s = spanning_segment(B0, B1, B2);
    return segment_hits(s.source(), s.target(), A0, A1, A2);
  }
  return CGAL::do_intersect(K::Triangle_3(A0, A1, A2), K::Triangle_3(B0, B1, B2));
}

bool triangles_sharing_vertex_intersect(const Vec3& shared, const Vec3& a1, const Vec3& a2,
                                        const Vec3& b1, const Vec3& b2) {
  // A∩B is convex and contains the shared vertex s. If it holds another point, one of the two
  // edges opposite s reaches into the other triangle (coplanar or not), and conversely.
  const P S = pt(shared), A1 = pt(a1), A2 = pt(a2), B1 = pt(b1), B2 = pt(b2);
  // Fast exit, exact: if b1 and b2 lie strictly on one side of A's plane, every point of B but s is
  // off that plane, so A∩B = {s} (and the same with the roles swapped). Neighbouring faces of a
  // boundary umbrella almost always pass it; the two segment tests are the slow path.
  auto one_side = [](const P& s, const P& p1, const P& p2, const P& q1, const P& q2) {
    const CGAL::Orientation o = CGAL::orientation(s, p1, p2, q1);
    return o != CGAL::COPLANAR && o == CGAL::orientation(s, p1, p2, q2);
  };
  if (one_side(S, A1, A2, B1, B2) || one_side(S, B1, B2, A1, A2)) return false;
  return segment_hits(A1, A2, S, B1, B2) || segment_hits(B1, B2, S, A1, A2);
}

bool triangles_sharing_edge_overlap(const Vec3& e0, const Vec3& e1, const Vec3& a, const Vec3& b) {
  const P E0 = pt(e0), E1 = pt(e1), A = pt(a), B = pt(b);
  if (CGAL::orientation(E0, E1, A, B) != CGAL::COPLANAR) return false;
  if (CGAL::collinear(E0, E1, A) || CGAL::collinear(E0, E1, B)) return true;  // degenerate: overlap
  // Coplanar: they overlap when a and b are on the same side of the shared edge.
  return CGAL::coplanar_orientation(E0, E1, A, B) == CGAL::POSITIVE;
}

bool segment_intersects_triangle(const Vec3& p, const Vec3& q,
                                 const Vec3& t0, const Vec3& t1, const Vec3& t2) {
  return segment_hits(pt(p), pt(q), pt(t0), pt(t1), pt(t2));
}

}  // namespace advol
