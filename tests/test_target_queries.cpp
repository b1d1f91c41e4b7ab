// Target queries: the OpenVDB distance field, Embree closest points and rays, and the seed search.
// Reference values come from brute force over all faces (closest_point_on_triangle, exact segment
// predicates) and from the shapes themselves (sphere radius, octahedron edges), not from the code
// under test.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <tbb/parallel_for.h>

#include "core/geometry/predicates.h"
#include "core/geometry/triangle_distance.h"
#include "core/io/input_error.h"
#include "core/io/surface_reader.h"
#include "strategies/target/embree_target.h"
#include "strategies/target/openvdb_distance_field.h"
#include "strategies/target/seed.h"
#include "tests/test_support.h"

using namespace advol;

namespace {

TriMesh load(const std::string& name) {
  TriMesh m = read_surface(test::mesh_path(name));
  REQUIRE(!m.faces.empty());
  return m;
}

struct BruteClosest {
  double distance = std::numeric_limits<double>::infinity();
  int face = -1;
  Vec3 point = Vec3::Zero();
};

// Nearest face by looking at every face; ties go to the smallest face id.
BruteClosest brute_closest(const TriMesh& m, const Vec3& p) {
  BruteClosest best;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int f = 0; f < static_cast<int>(m.faces.size()); ++f) {
    const Tri& t = m.faces[f];
    const Vec3 q = closest_point_on_triangle(p, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]);
    const double d2 = (q - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best.face = f;
      best.point = q;
    }
  }
  best.distance = std::sqrt(best_d2);
  return best;
}

// Exact count of faces crossed by the segment [p, q].
int crossings(const TriMesh& m, const Vec3& p, const Vec3& q) {
  int n = 0;
  for (const Tri& t : m.faces) n += segment_intersects_triangle(p, q, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]);
  return n;
}

double face_distance(const TriMesh& m, int face, const Vec3& p) {
  const Tri& t = m.faces[face];
  return std::sqrt(point_triangle_distance_squared(p, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]));
}

Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Vec3 u(g(rng), g(rng), g(rng));
  return u.normalized();
}

// Unit octahedron (vertices +-e_i) shifted by `offset`, faces outward.
TriMesh octahedron(const Vec3& offset) {
  TriMesh m;
  for (int a = 0; a < 3; ++a)
    for (double s : {1.0, -1.0}) m.vertices.push_back(offset + s * Vec3::Unit(a));  // id 2a (+), 2a+1 (-)
  for (int sx = 0; sx < 2; ++sx)
    for (int sy = 0; sy < 2; ++sy)
      for (int sz = 0; sz < 2; ++sz) {
        const bool even = (sx + sy + sz) % 2 == 0;  // all + (or two -) keeps x,y,z counter-clockwise
        if (even) m.faces.push_back({0 + sx, 2 + sy, 4 + sz});
        else m.faces.push_back({0 + sx, 4 + sz, 2 + sy});
      }
  return m;
}

struct SphereFacts {
  TriMesh mesh;
  Vec3 centre;
  double r_vertex = 0;  // circumradius of the tessellation (max vertex distance)
  double r_face = 0;    // exact distance from the centre to the surface (brute force)
};

const SphereFacts& sphere() {
  static const SphereFacts facts = [] {
    SphereFacts f;
    f.mesh = load("sphere.obj");
    f.centre = f.mesh.bounding_box().centre();
    for (const Vec3& v : f.mesh.vertices) f.r_vertex = std::max(f.r_vertex, (v - f.centre).norm());
    f.r_face = brute_closest(f.mesh, f.centre).distance;
    return f;
  }();
  return facts;
}

const OpenVdbDistanceField& sphere_field() {
  static const OpenVdbDistanceField field(sphere().mesh);
  return field;
}
const EmbreeTarget& sphere_embree() {
  static const EmbreeTarget target(sphere().mesh);
  return target;
}

}  // namespace

TEST_CASE("OpenVDB field on the sphere: depth at the centre, signs, band and the filled interior", "[target]") {
  const SphereFacts& s = sphere();
  const OpenVdbDistanceField& field = sphere_field();
  const double voxel = field.voxel_size();
  // Manifest: the sphere's bbox diagonal is 1 and its mean edge 0.029, so the faces hug the vertex sphere.
  REQUIRE(s.mesh.bbox_diagonal() == Approx(1.0).epsilon(1e-6));
  REQUIRE(s.r_face > 0.98 * s.r_vertex);
  CHECK(voxel == Approx(0.005 * s.mesh.bbox_diagonal()));
  CHECK(std::abs(field.signed_distance(s.centre) - s.r_face) <= 1.5 * voxel);

  std::mt19937_64 rng(7);
  for (int i = 0; i < 200; ++i) {
    const Vec3 u = random_unit(rng);
    const Vec3 inside = s.centre + 0.5 * s.r_face * u;
    const double d_in = field.signed_distance(inside);
    CHECK(d_in > 0);
    CHECK(std::abs(d_in - brute_closest(s.mesh, inside).distance) <= 1.5 * voxel);
    const Vec3 near_outside = s.centre + (s.r_vertex + 1.5 * voxel) * u;  // inside the 3-voxel band
    const double d_near = field.signed_distance(near_outside);
    CHECK(d_near < 0);
    CHECK(std::abs(-d_near - brute_closest(s.mesh, near_outside).distance) <= 1.5 * voxel);
    CHECK(field.signed_distance(s.centre + 1.5 * s.r_vertex * u) == field.outside_value());
  }
  CHECK(field.outside_value() == Approx(-3 * voxel).epsilon(1e-6));
  CHECK(field.signed_distance(Vec3(1e300, 0, 0)) == field.outside_value());
  CHECK(field.signed_distance(Vec3(std::nan(""), 0, 0)) == field.outside_value());

  // Every voxel of the ball must be active, not only the narrow band near the surface.
  const double ball_voxels = 4.0 / 3.0 * M_PI * std::pow(s.r_face / voxel, 3);
  CHECK(static_cast<double>(field.active_voxels()) > 0.95 * ball_voxels);
  CHECK(field.memory_bytes() > field.active_voxels() * sizeof(float));
  CHECK(field.build_seconds() > 0);
}

TEST_CASE("OpenVDB deepest point and the exact seed on the sphere are at its centre", "[target]") {
  const SphereFacts& s = sphere();
  const OpenVdbDistanceField& field = sphere_field();
  const Vec3 deepest = field.deepest_point();
  CHECK((deepest - s.centre).norm() <= 2 * field.voxel_size());
  CHECK(field.signed_distance(deepest) > 0);
  CHECK(field.deepest_distance() == Approx(field.signed_distance(deepest)));
  CHECK(std::abs(field.deepest_distance() - s.r_face) <= 1.5 * field.voxel_size());

  const SeedPoint seed = find_seed(field, sphere_embree(), s.mesh);
  CHECK(seed.distance == brute_closest(s.mesh, seed.point).distance);
  CHECK(seed.distance >= brute_closest(s.mesh, deepest).distance);
  // The centre is at distance r_face, so the maximum is at least that; a point d away from the
  // centre is at most r_vertex - d deep, which bounds how far the seed can be.
  CHECK(seed.distance >= s.r_face * (1 - 1e-6));
  CHECK((seed.point - s.centre).norm() <= s.r_vertex - seed.distance + 1e-12);
  CHECK(field.signed_distance(seed.point) > 0);
}

TEST_CASE("Embree rays on the sphere: hits at the radius, misses, ranges and scaling", "[target]") {
  const SphereFacts& s = sphere();
  const EmbreeTarget& target = sphere_embree();
  for (int a = 0; a < 3; ++a)
    for (double sign : {1.0, -1.0}) {
      const Vec3 d = sign * Vec3::Unit(a);
      const RayHit hit = target.first_hit(s.centre, d, std::numeric_limits<double>::infinity());
      REQUIRE(hit.hit);
      CHECK(hit.distance >= s.r_face - 1e-12);
      CHECK(hit.distance <= s.r_vertex + 1e-12);
      CHECK((hit.point - (s.centre + hit.distance * d)).norm() <= 1e-12);
      CHECK(face_distance(s.mesh, hit.face, hit.point) <= 1e-12);
      // Nothing is crossed before it (exact predicate over every face).
      CHECK(crossings(s.mesh, s.centre, s.centre + (hit.distance * (1 - 1e-9)) * d) == 0);
      // A long direction vector gives the same length-unit distance.
      const RayHit scaled = target.first_hit(s.centre, 7.5 * d, 10.0);
      REQUIRE(scaled.hit);
      CHECK(scaled.distance == Approx(hit.distance).epsilon(1e-12));
      // max_distance short of the surface: no hit.
      CHECK_FALSE(target.first_hit(s.centre, d, 0.9 * s.r_face).hit);
      // From outside, pointing away: no hit; pointing back: hits the near side.
      const Vec3 outside = s.centre + 2 * s.r_vertex * d;
      CHECK_FALSE(target.first_hit(outside, d, 100.0).hit);
      const RayHit back = target.first_hit(outside, -d, 100.0);
      REQUIRE(back.hit);
      CHECK(back.distance >= 2 * s.r_vertex - s.r_vertex - 1e-12);
      CHECK(back.distance <= 2 * s.r_vertex - s.r_face + 1e-12);
    }
  CHECK_FALSE(target.first_hit(s.centre, Vec3::Zero(), 1.0).hit);
  CHECK_FALSE(target.first_hit(Vec3(std::nan(""), 0, 0), Vec3::UnitX(), 1.0).hit);
}

TEST_CASE("Embree closest points equal a brute-force loop over all faces", "[target]") {
  for (const char* name : {"sphere.obj", "duck.obj"}) {
    INFO(name);
    const TriMesh mesh = load(name);
    const EmbreeTarget target(mesh);
    const Box3 box = mesh.bounding_box().inflated(0.5 * mesh.bbox_diagonal());
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> unit(0, 1);
    std::vector<Vec3> points;
    for (int i = 0; i < 1000; ++i)
      points.push_back(box.lo + (box.hi - box.lo).cwiseProduct(Vec3(unit(rng), unit(rng), unit(rng))));
    // Points on vertices and on edge midpoints: many faces tie there.
    for (int v = 0; v < 50; ++v) points.push_back(mesh.vertices[v * 7 % mesh.vertices.size()]);
    for (int f = 0; f < 50; ++f) {
      const Tri& t = mesh.faces[f * 13 % mesh.faces.size()];
      points.push_back(0.5 * (mesh.vertices[t[0]] + mesh.vertices[t[1]]));
    }
    int mismatches = 0, within_mismatches = 0;
    std::vector<ClosestPoint> serial(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
      const BruteClosest want = brute_closest(mesh, points[i]);
      const ClosestPoint got = target.closest(points[i]);
      serial[i] = got;
      const bool same = got.face == want.face && std::abs(got.distance - want.distance) <= 1e-12 * want.distance &&
                        (got.point - want.point).norm() <= 1e-12 * mesh.bbox_diagonal();
      mismatches += !same;
      const double r = 0.2 * mesh.bbox_diagonal() * unit(rng);
      const ClosestPoint within = target.closest_within(points[i], r);
      within_mismatches += want.distance <= r ? within.face != want.face : within.face != -1;
    }
    CHECK(mismatches == 0);
    CHECK(within_mismatches == 0);

    // The same answers from many threads at once.
    std::atomic<int> parallel_mismatches{0};
    tbb::parallel_for(size_t(0), points.size(), [&](size_t i) {
      const ClosestPoint got = target.closest(points[i]);
      if (got.face != serial[i].face || got.distance != serial[i].distance) ++parallel_mismatches;
    });
    CHECK(parallel_mismatches == 0);
  }
}

TEST_CASE("Field lookups and rays from many threads give the serial answers", "[target]") {
  const SphereFacts& s = sphere();
  const OpenVdbDistanceField& field = sphere_field();
  const EmbreeTarget& target = sphere_embree();
  std::mt19937_64 rng(11);
  std::vector<Vec3> points, directions;
  for (int i = 0; i < 4000; ++i) {
    points.push_back(s.centre + 1.2 * s.r_vertex * std::uniform_real_distribution<double>(0, 1)(rng) * random_unit(rng));
    directions.push_back(random_unit(rng));
  }
  std::vector<double> depth(points.size());
  std::vector<RayHit> hits(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    depth[i] = field.signed_distance(points[i]);
    hits[i] = target.first_hit(points[i], directions[i], 1.0);
  }
  std::atomic<int> mismatches{0};
  tbb::parallel_for(size_t(0), points.size(), [&](size_t i) {
    const RayHit h = target.first_hit(points[i], directions[i], 1.0);
    if (field.signed_distance(points[i]) != depth[i] || h.hit != hits[i].hit || h.face != hits[i].face ||
        h.distance != hits[i].distance)
      ++mismatches;
  });
  CHECK(mismatches == 0);
}

TEST_CASE("Embree rays through shared edges and vertices of an octahedron are confirmed in double", "[target]") {
  for (const Vec3& offset : {Vec3(0, 0, 0), Vec3(1000.1, -2000.3, 517.7)}) {
    INFO("offset " << offset.transpose());
    const TriMesh m = octahedron(offset);
    REQUIRE(m.signed_volume() == Approx(4.0 / 3.0).epsilon(1e-9));  // outward, closed
    const EmbreeTarget target(m);
    const double tol = 1e-12 * (1 + offset.norm());
    const double inf = std::numeric_limits<double>::infinity();

    // Centre to the midpoint of the edge (+x,+y): distance sqrt(1/2), on one of its two faces.
    const Vec3 mid = offset + Vec3(0.5, 0.5, 0);
    RayHit hit = target.first_hit(offset, mid - offset, inf);
    REQUIRE(hit.hit);
    CHECK(hit.distance == Approx(std::sqrt(0.5)).margin(tol));
    const Tri& f = m.faces[hit.face];
    CHECK(std::count(f.begin(), f.end(), 0) + std::count(f.begin(), f.end(), 2) == 2);
    // From outside onto the same edge, and onto the vertex +z from inside and from outside.
    hit = target.first_hit(offset + Vec3(2, 2, 0), Vec3(-1, -1, 0), inf);
    REQUIRE(hit.hit);
    CHECK(hit.distance == Approx(1.5 * std::sqrt(2.0)).margin(tol));
    hit = target.first_hit(offset, Vec3::UnitZ(), inf);
    REQUIRE(hit.hit);
    CHECK(hit.distance == Approx(1.0).margin(tol));
    hit = target.first_hit(offset + Vec3(0, 0, 3), -Vec3::UnitZ(), inf);
    REQUIRE(hit.hit);
    CHECK(hit.distance == Approx(2.0).margin(tol));

    // Many rays from the centre aimed at random points of the twelve edges: every one must hit,
    // at the distance to that point.
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> unit(0, 1);
    int lost = 0, wrong = 0;
    for (int i = 0; i < 2000; ++i) {
      const int a = static_cast<int>(unit(rng) * 3) % 3, b = (a + 1 + static_cast<int>(unit(rng) * 2) % 2) % 3;
      const Vec3 p = (unit(rng) < 0.5 ? 1 : -1) * Vec3::Unit(a), q = (unit(rng) < 0.5 ? 1 : -1) * Vec3::Unit(b);
      const double t = unit(rng);
      const Vec3 target_point = offset + (1 - t) * p + t * q;
      const RayHit h = target.first_hit(offset, target_point - offset, inf);
      lost += !h.hit;
      if (h.hit) wrong += std::abs(h.distance - (target_point - offset).norm()) > 1e-9 * (1 + offset.norm());
    }
    CHECK(lost == 0);
    CHECK(wrong == 0);
  }
}

TEST_CASE("Duck: the deepest point is inside (field sign, exact distance and odd ray parity)", "[target]") {
  const TriMesh mesh = load("duck.obj");
  const OpenVdbDistanceField field(mesh);
  const EmbreeTarget target(mesh);
  const Vec3 deepest = field.deepest_point();
  CHECK(field.signed_distance(deepest) > 0);
  const double exact = brute_closest(mesh, deepest).distance;
  CHECK(exact > 0);
  CHECK(std::abs(field.deepest_distance() - exact) <= 1.5 * field.voxel_size());
  const double far = 10 * mesh.bbox_diagonal();
  for (const Vec3& raw : {Vec3(0.5377, 0.8431, -0.2137), Vec3(-0.3019, 0.1174, 0.9461), Vec3(0.7071, -0.6124, 0.3536)}) {
    const Vec3 u = raw.normalized();
    const int exact_count = crossings(mesh, deepest, deepest + far * u);
    CHECK(exact_count % 2 == 1);
    // The ray caster, stepped from hit to hit, sees the same crossings.
    int count = 0;
    Vec3 origin = deepest;
    for (RayHit h; (h = target.first_hit(origin, u, far)).hit && count < 100; ++count)
      origin = h.point + 1e-9 * mesh.bbox_diagonal() * u;
    CHECK(count == exact_count);
  }
  const SeedPoint seed = find_seed(field, target, mesh);
  CHECK(seed.distance >= exact);
  CHECK(field.signed_distance(seed.point) > 0);
  CHECK(crossings(mesh, seed.point, seed.point + far * Vec3(0.5377, 0.8431, -0.2137).normalized()) % 2 == 1);
}

TEST_CASE("Target queries reject bad surfaces and options with an InputError", "[target]") {
  TriMesh empty;
  CHECK_THROWS_AS(OpenVdbDistanceField(empty), InputError);
  CHECK_THROWS_AS(EmbreeTarget(empty), InputError);
  TriMesh bad_index = octahedron(Vec3::Zero());
  bad_index.faces[3][1] = 99;
  CHECK_THROWS_AS(OpenVdbDistanceField(bad_index), InputError);
  CHECK_THROWS_AS(EmbreeTarget(bad_index), InputError);
  TriMesh not_finite = octahedron(Vec3::Zero());
  not_finite.vertices[2].x() = std::nan("");
  CHECK_THROWS_AS(OpenVdbDistanceField(not_finite), InputError);
  CHECK_THROWS_AS(EmbreeTarget(not_finite), InputError);

  const TriMesh ok = octahedron(Vec3::Zero());
  for (double voxel : {0.0, -0.01, std::nan(""), 0.5}) {
    OpenVdbFieldOptions o;
    o.voxel_size_rel = voxel;
    CHECK_THROWS_AS(OpenVdbDistanceField(ok, o), InputError);
  }
  OpenVdbFieldOptions thin_band;
  thin_band.exterior_band_voxels = 0;
  CHECK_THROWS_AS(OpenVdbDistanceField(ok, thin_band), InputError);

  // A closed slab thinner than a voxel with no voxel centre inside it: no interior to seed from.
  // Voxel = 0.005 * diagonal ~ 0.0071; the slab spans z in [0.002, 0.0025], between voxel centres.
  TriMesh slab;
  for (double z : {0.002, 0.0025})
    for (const Vec3& c : {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)}) slab.vertices.push_back(c + Vec3(0, 0, z));
  slab.faces = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  REQUIRE(slab.signed_volume() > 0);
  CHECK_THROWS_AS(OpenVdbDistanceField(slab), InputError);
}
