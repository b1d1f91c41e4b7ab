#pragma once
// Exact geometric predicates. Every sign that decides validity (tet orientation, triangle
// intersection) goes through here. Implemented with CGAL's filtered exact kernel (EPICK) in one
// translation unit so CGAL's heavy headers are compiled once.
#include "core/geometry/vec3.h"

namespace advol {

// Sign of det[b-a, c-a, d-a]: +1 if (a,b,c,d) is a positively oriented tet, 0 if coplanar, -1 if not.
int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// True if a, b and c lie on one line (exact).
bool collinear(const Vec3& a, const Vec3& b, const Vec3& c);

// True if the closed triangles intersect (touching counts).
bool triangles_intersect(const Vec3& a0, const Vec3& a1, const Vec3& a2,
                         const Vec3& b0, const Vec3& b1, const Vec3& b2);

// True if triangles that share exactly one vertex (a0 == b0) intersect anywhere else than that vertex.
bool triangles_sharing_vertex_intersect(const Vec3& shared, const Vec3& a1, const Vec3& a2,
                                        const Vec3& b1, const Vec3& b2);

// True if triangles that share exactly the edge (e0,e1) overlap anywhere else than that edge
// (i.e. they are coplanar and fold onto each other).
bool triangles_sharing_edge_overlap(const Vec3& e0, const Vec3& e1, const Vec3& a, const Vec3& b);

// True if the closed segment [p,q] intersects the closed triangle.
bool segment_intersects_triangle(const Vec3& p, const Vec3& q,
                                 const Vec3& t0, const Vec3& t1, const Vec3& t2);

}  // namespace advol
