// Quality measures, mesh statistics and surface distances, checked against values computed by
// hand (regular tet, sliver, cube orthoscheme, concentric spheres) and known arrays.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <nlohmann/json.hpp>

#include <tbb/task_arena.h>

#include "core/geometry/predicates.h"
#include "core/io/input_error.h"
#include "core/io/tet_writers.h"
#include "core/mesh/tet_mesh.h"
#include "core/quality/mesh_quality.h"
#include "core/quality/stats.h"
#include "core/quality/surface_distance.h"
#include "core/quality/tet_quality.h"
#include "mesh_builders.h"
#include "test_support.h"

using namespace advol;

namespace {

const double kSqrt2 = std::sqrt(2.0);
const double kRegularDihedral = std::acos(1.0 / 3.0) * 180.0 / M_PI;  // 70.5288 degrees

// The regular tet on alternate corners of the cube [-1,1]^3, positively oriented.
std::array<Vec3, 4> regular_tet() {
  std::array<Vec3, 4> p = {Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1)};
  if (orient3d(p[0], p[1], p[2], p[3]) < 0) std::swap(p[1], p[2]);
  return p;
}

// The unit cube split into 6 positively oriented tets around the diagonal 0-6 (Kuhn's split);
// `cells` copies along x, with the cube at origin `shift`.
void add_cube(TetMesh& m, const Vec3& origin) {
  const double c[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int base = m.num_vertices();
  for (auto& p : c) m.add_vertex(origin + Vec3(p[0], p[1], p[2]));
  const int ring[6] = {1, 2, 3, 7, 4, 5};
  for (int k = 0; k < 6; ++k) {
    Tet t{base, base + ring[k], base + ring[(k + 1) % 6], base + 6};
    if (orient3d(m.positions[t[0]], m.positions[t[1]], m.positions[t[2]], m.positions[t[3]]) < 0) std::swap(t[1], t[2]);
    m.add_tet(t);
  }
}

TetMesh cube_six_tets() {
  TetMesh m;
  add_cube(m, Vec3::Zero());
  m.rebuild_adjacency();
  return m;
}

// A grid of n^3 cubes of 6 tets with deterministically jittered interior vertices: varied shapes.
TetMesh jittered_grid(int n) {
  TetMesh m;
  auto id = [n](int i, int j, int k) { return (i * (n + 1) + j) * (n + 1) + k; };
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k) {
        Vec3 p(i, j, k);
        if (i > 0 && i < n && j > 0 && j < n && k > 0 && k < n) {
          const double h = std::sin(12.9898 * i + 78.233 * j + 37.719 * k) * 43758.5453;
          const double r = h - std::floor(h);
          p += 0.3 * Vec3(r - 0.5, std::fmod(r * 7.0, 1.0) - 0.5, std::fmod(r * 13.0, 1.0) - 0.5);
        }
        m.add_vertex(p);
      }
  const int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int ring[6] = {1, 2, 3, 7, 4, 5};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        int v[8];
        for (int c = 0; c < 8; ++c) v[c] = id(i + corner[c][0], j + corner[c][1], k + corner[c][2]);
        for (int r = 0; r < 6; ++r) {
          Tet t{v[0], v[ring[r]], v[ring[(r + 1) % 6]], v[6]};
          if (orient3d(m.positions[t[0]], m.positions[t[1]], m.positions[t[2]], m.positions[t[3]]) < 0) std::swap(t[1], t[2]);
          m.add_tet(t);
        }
      }
  m.rebuild_adjacency();
  return m;
}

// Icosahedron subdivided `levels` times, vertices on the sphere of radius `radius`, outward.
TriMesh icosphere(int levels, double radius) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  TriMesh s;
  s.vertices = {Vec3(-1, t, 0), Vec3(1, t, 0), Vec3(-1, -t, 0), Vec3(1, -t, 0), Vec3(0, -1, t), Vec3(0, 1, t),
                Vec3(0, -1, -t), Vec3(0, 1, -t), Vec3(t, 0, -1), Vec3(t, 0, 1), Vec3(-t, 0, -1), Vec3(-t, 0, 1)};
  s.faces = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
             {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (auto& v : s.vertices) v.normalize();
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      s.vertices.push_back((s.vertices[a] + s.vertices[b]).normalized());
      return mid[key] = static_cast<int>(s.vertices.size()) - 1;
    };
    std::vector<Tri> next;
    for (const auto& f : s.faces) {
      const int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      next.push_back({f[0], ab, ca});
      next.push_back({f[1], bc, ab});
      next.push_back({f[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    s.faces.swap(next);
  }
  for (auto& v : s.vertices) v *= radius;
  return s;
}

}  // namespace

TEST_CASE("regular tet: scaled Jacobian 1, dihedrals 70.5288 degrees, radius ratio 1", "[quality]") {
  const auto p = regular_tet();
  const TetQuality q = tet_quality(p[0], p[1], p[2], p[3]);
  CHECK(q.volume == Approx(8.0 / 3.0).epsilon(1e-14));  // edge 2*sqrt(2): a^3 / (6 sqrt 2)
  CHECK(q.scaled_jacobian == Approx(1.0).epsilon(1e-14));
  CHECK(q.radius_ratio == Approx(1.0).epsilon(1e-14));
  CHECK(q.mean_ratio == Approx(1.0).epsilon(1e-14));
  CHECK(kRegularDihedral == Approx(70.5288).epsilon(1e-6));
  for (double a : tet_dihedral_angles_deg(p[0], p[1], p[2], p[3])) CHECK(a == Approx(kRegularDihedral).epsilon(1e-13));
  CHECK(q.min_dihedral_deg == Approx(kRegularDihedral).epsilon(1e-13));
  CHECK(q.max_dihedral_deg == Approx(kRegularDihedral).epsilon(1e-13));
  // Scale and translation invariance.
  const Vec3 s(1e3, -2e3, 5e2);
  const TetQuality big = tet_quality(1e-3 * p[0] + s, 1e-3 * p[1] + s, 1e-3 * p[2] + s, 1e-3 * p[3] + s);
  CHECK(big.scaled_jacobian == Approx(1.0).epsilon(1e-9));
  CHECK(big.radius_ratio == Approx(1.0).epsilon(1e-9));
}

TEST_CASE("sliver: a square with one corner lifted by eps has SJ ~ eps and dihedrals near 0 and 180", "[quality]") {
  const double eps = 1e-4;
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(1, 1, 0), d(0, 1, eps);
  REQUIRE(orient3d(a, b, c, d) > 0);
  const TetQuality q = tet_quality(a, b, c, d);
  CHECK(q.volume == Approx(eps / 6.0).epsilon(1e-12));
  // J = eps; the largest corner product of edge lengths is at d: (1+eps^2) sqrt(2+eps^2).
  CHECK(q.scaled_jacobian == Approx(kSqrt2 * eps / ((1 + eps * eps) * std::sqrt(2 + eps * eps))).epsilon(1e-10));
  CHECK(q.scaled_jacobian > 0);
  CHECK(q.min_dihedral_deg < 0.05);
  CHECK(q.min_dihedral_deg > 0);
  CHECK(q.max_dihedral_deg > 179.95);
  CHECK(q.radius_ratio > 0);
  CHECK(q.radius_ratio < 1e-3);
}

TEST_CASE("inverted tet: negative SJ, volume and radius ratio, and counted as inverted", "[quality]") {
  auto p = regular_tet();
  std::swap(p[1], p[2]);
  REQUIRE(orient3d(p[0], p[1], p[2], p[3]) < 0);
  const TetQuality q = tet_quality(p[0], p[1], p[2], p[3]);
  CHECK(q.scaled_jacobian == Approx(-1.0).epsilon(1e-14));
  CHECK(q.volume == Approx(-8.0 / 3.0).epsilon(1e-14));
  CHECK(q.radius_ratio == Approx(-1.0).epsilon(1e-14));
  CHECK(q.min_dihedral_deg == Approx(kRegularDihedral).epsilon(1e-13));  // angles are unsigned

  TetMesh m;
  for (const auto& x : p) m.add_vertex(x);
  m.add_tet({0, 1, 2, 3});
  // A flat tet (4 coplanar points) beside it: degenerate, not inverted.
  const int base = m.add_vertex(Vec3(10, 0, 0));
  m.add_vertex(Vec3(11, 0, 0));
  m.add_vertex(Vec3(10, 1, 0));
  m.add_vertex(Vec3(11, 1, 0));
  m.add_tet({base, base + 1, base + 2, base + 3});
  m.rebuild_adjacency();
  const MeshQuality mq = mesh_quality(m);
  CHECK(mq.tets == 2);
  CHECK(mq.inverted == 1);
  CHECK(mq.degenerate == 1);
  CHECK(mq.near_degenerate == 0);
  CHECK(mq.scaled_jacobian.min == Approx(-1.0));
  CHECK(mq.scaled_jacobian.histogram.below == 1);  // SJ histogram range is [0, 1]
  // Writers refuse to write an inverted tet: std::logic_error and no file.
  test::TempDir dir;
  CHECK_THROWS_AS(write_medit_mesh(m, dir.file("bad.mesh")), std::logic_error);
  CHECK(!std::filesystem::exists(dir.file("bad.mesh")));
}

TEST_CASE("near-degenerate: positive tets with SJ below 1e-6 are counted", "[quality]") {
  TetMesh m;
  const double eps = 1e-9;
  for (const Vec3& p : {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, eps)}) m.add_vertex(p);
  m.add_tet({0, 1, 2, 3});
  m.rebuild_adjacency();
  const MeshQuality q = mesh_quality(m);
  CHECK(q.inverted == 0);
  CHECK(q.degenerate == 0);
  CHECK(q.near_degenerate == 1);
}

TEST_CASE("cube of 6 tets: volume 1, dihedrals {45,45,60,90,90,90}, SJ 1/sqrt(3)", "[quality]") {
  const TetMesh m = cube_six_tets();
  for (int t = 0; t < m.tet_slots(); ++t) {
    const Tet& v = m.tets[t];
    const Vec3 &a = m.positions[v[0]], &b = m.positions[v[1]], &c = m.positions[v[2]], &d = m.positions[v[3]];
    auto angles = tet_dihedral_angles_deg(a, b, c, d);
    std::sort(angles.begin(), angles.end());
    const double expected[6] = {45, 45, 60, 90, 90, 90};
    for (int k = 0; k < 6; ++k) CHECK(angles[k] == Approx(expected[k]).epsilon(1e-12));
    // J = 1 and the largest corner product of edge lengths is 1*sqrt(2)*sqrt(3).
    CHECK(tet_scaled_jacobian(a, b, c, d) == Approx(1.0 / std::sqrt(3.0)).epsilon(1e-14));
    // Circumradius sqrt(3)/2 (cube diagonal / 2), inradius 3V/S = 1 / (2 (1 + sqrt 2)).
    CHECK(tet_radius_ratio(a, b, c, d) == Approx(std::sqrt(3.0) / (1 + kSqrt2)).epsilon(1e-14));
    // 12 (3V)^(2/3) / sum of squared edges = 12 (1/2)^(2/3) / 10.
    CHECK(tet_mean_ratio(a, b, c, d) == Approx(1.2 * std::cbrt(0.25)).epsilon(1e-14));
    CHECK(tet_signed_volume(a, b, c, d) == Approx(1.0 / 6.0).epsilon(1e-15));
  }
  const MeshQuality q = mesh_quality(m);
  CHECK(q.tets == 6);
  CHECK(q.vertices == 8);
  CHECK(q.total_volume == Approx(1.0).epsilon(1e-15));
  CHECK(q.inverted == 0);
  CHECK(q.degenerate == 0);
  CHECK(q.min_dihedral_deg.min == Approx(45.0));
  CHECK(q.max_dihedral_deg.max == Approx(90.0));
  CHECK(q.scaled_jacobian.max == Approx(1.0 / std::sqrt(3.0)));
  CHECK(q.scaled_jacobian.p50 == Approx(1.0 / std::sqrt(3.0)));
  // 1/sqrt(3) = 0.577 falls in bin floor(0.577 / 0.05) = 11.
  CHECK(q.scaled_jacobian.histogram.counts[11] == 6);
  const VolumeComparison v = compare_volume(q, m.boundary_surface());
  CHECK(v.surface_volume == Approx(1.0));
  CHECK(v.ratio == Approx(1.0));
}

TEST_CASE("percentiles interpolate linearly between ranks, histogram bins and outliers", "[quality]") {
  std::vector<double> values;
  for (int i = 100; i >= 0; --i) values.push_back(i);  // 0..100, in reverse
  const ScalarStats s = summarize(values, 0.0, 100.0);
  CHECK(s.count == 101);
  CHECK(s.min == 0);
  CHECK(s.max == 100);
  CHECK(s.mean == Approx(50.0));
  CHECK(s.p1 == Approx(1.0));
  CHECK(s.p5 == Approx(5.0));
  CHECK(s.p50 == Approx(50.0));
  CHECK(s.p95 == Approx(95.0));
  CHECK(s.p99 == Approx(99.0));
  // Bins of width 5: [0,5) ... [90,95) hold 5 integers each; the last, [95,100], holds 6.
  for (int k = 0; k < kHistogramBins - 1; ++k) CHECK(s.histogram.counts[k] == 5);
  CHECK(s.histogram.counts[kHistogramBins - 1] == 6);
  CHECK(s.histogram.below == 0);
  CHECK(s.histogram.above == 0);

  // numpy.percentile([1..10], p): position p/100 * 9.
  const std::vector<double> ten = {3, 1, 4, 10, 5, std::nan(""), 9, 2, 6, 8, 7};
  const ScalarStats t = summarize(ten, 0.0, 5.0);
  CHECK(t.non_finite == 1);
  CHECK(t.count == 10);
  CHECK(t.p5 == Approx(1.45));
  CHECK(t.p50 == Approx(5.5));
  CHECK(t.p95 == Approx(9.55));
  CHECK(t.p99 == Approx(9.91));
  CHECK(t.histogram.above == 5);           // 6..10 are above [0, 5]
  CHECK(t.histogram.counts[19] == 1);      // 5 is the upper end, in the last bin
  CHECK(t.histogram.counts[4] == 1);       // 1 in [1, 1.25)
  const Histogram h = make_histogram({-0.5, 0.0, 0.25, 2.0}, 0.0, 1.0);
  CHECK(h.below == 1);
  CHECK(h.above == 1);
  CHECK(h.counts[0] == 1);
  CHECK(h.counts[5] == 1);
}

TEST_CASE("mesh quality and surface distance do not depend on the thread count", "[quality]") {
  const TetMesh m = jittered_grid(12);  // 10368 tets
  REQUIRE(m.check_invariants().ok);
  MeshQuality one, two;
  SurfaceDistance d1, d2;
  const TriMesh boundary = m.boundary_surface();
  TriMesh target = icosphere(2, 7.0);
  for (auto& v : target.vertices) v += Vec3(6, 6, 6);
  tbb::task_arena(1).execute([&] { one = mesh_quality(m); d1 = surface_distance(boundary, target); });
  tbb::task_arena(2).execute([&] { two = mesh_quality(m); d2 = surface_distance(boundary, target); });
  CHECK(one.tets == 10368);
  CHECK(one.total_volume == two.total_volume);
  CHECK(one.total_volume == Approx(12.0 * 12 * 12));
  CHECK(one.scaled_jacobian.mean == two.scaled_jacobian.mean);
  CHECK(one.radius_ratio.mean == two.radius_ratio.mean);
  CHECK(one.min_dihedral_deg.p5 == two.min_dihedral_deg.p5);
  CHECK(one.scaled_jacobian.histogram.counts == two.scaled_jacobian.histogram.counts);
  CHECK(one.scaled_jacobian.min < one.scaled_jacobian.max);  // the jitter made shapes differ
  CHECK(d1.mesh_to_target.mean == d2.mesh_to_target.mean);
  CHECK(d1.target_to_mesh.mean == d2.target_to_mesh.mean);
  CHECK(d1.hausdorff == d2.hausdorff);
}

TEST_CASE("tet_mean_ratio_below agrees with tet_mean_ratio < threshold, also at the threshold itself", "[quality]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int below = 0, above = 0;
  for (int i = 0; i < 20000; ++i) {
    const double scale = std::ldexp(1.0, static_cast<int>(rng() % 40) - 20);  // tiny to large tets
    Vec3 p[4];
    for (auto& x : p) x = scale * Vec3(u(rng), u(rng), u(rng));
    const double r = tet_mean_ratio(p[0], p[1], p[2], p[3]);
    for (double t : {0.8, 0.3, 1.0, r, std::nextafter(r, 2.0), std::nextafter(r, -2.0)}) {
      const bool expected = r < t;
      REQUIRE(tet_mean_ratio_below(p[0], p[1], p[2], p[3], t) == expected);
      (expected ? below : above)++;
    }
  }
  CHECK(below > 1000);
  CHECK(above > 1000);
}

TEST_CASE("tet_min_dihedral_deg is the least of the six dihedral angles bit for bit, also for slivers and needles", "[quality]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int flat = 0;
  for (int i = 0; i < 20000; ++i) {
    Vec3 p[4];
    for (auto& x : p) x = Vec3(u(rng), u(rng), u(rng));
    // Every third tet squashed towards a plane, a line or a point by up to 1e-12: there several
    // angles are within rounding of 0 or 180 degrees and the cosines alone cannot order them.
    if (i % 3 == 0) {
      const double squash = std::ldexp(1.0, -static_cast<int>(rng() % 40));
      const int mode = static_cast<int>(rng() % 3);
      for (auto& x : p) {
        if (mode == 0) x.z() *= squash;                  // sliver or cap
        if (mode == 1) { x.y() *= squash; x.z() *= squash; }  // needle
        if (mode == 2) x = p[0] + squash * (x - p[0]);   // tiny
      }
      if (squash < 1e-6) ++flat;
    }
    const auto angles = tet_dihedral_angles_deg(p[0], p[1], p[2], p[3]);
    REQUIRE(tet_min_dihedral_deg(p[0], p[1], p[2], p[3]) == *std::min_element(angles.begin(), angles.end()));
  }
  CHECK(flat > 1000);
  const Vec3 o(0, 0, 0), x(1, 0, 0), y(0, 1, 0);
  CHECK(tet_min_dihedral_deg(o, x, y, Vec3(2, 2, 0)) == 0.0);  // flat: four points in a plane
  CHECK(tet_min_dihedral_deg(o, x, 2 * x, y) == 0.0);          // a face of zero area
}

TEST_CASE("the per-iteration brief of mesh quality is mesh_quality's figures bit for bit", "[quality]") {
  TetMesh m = jittered_grid(8);
  // One inverted and one flat tet beside the grid, so the counts and the minimum are not trivial.
  const int base = m.add_vertex(Vec3(20, 0, 0));
  m.add_vertex(Vec3(21, 0, 0));
  m.add_vertex(Vec3(20, 1, 0));
  m.add_vertex(Vec3(20, 0, 1));
  for (const Vec3& p : {Vec3(30, 0, 0), Vec3(31, 0, 0), Vec3(30, 1, 0), Vec3(31, 1, 0)}) m.add_vertex(p);
  m.add_tet({base, base + 2, base + 1, base + 3});  // inverted
  m.add_tet({base + 4, base + 5, base + 6, base + 7});  // flat
  m.rebuild_adjacency();
  const MeshQuality full = mesh_quality(m);
  const MeshQualityBrief brief = mesh_quality_brief(m);
  CHECK(brief.tets == full.tets);
  CHECK(brief.vertices == full.vertices);
  CHECK(brief.min_sj == full.scaled_jacobian.min);
  CHECK(brief.mean_sj == full.scaled_jacobian.mean);
  CHECK(brief.min_dihedral_deg == full.min_dihedral_deg.min);
  CHECK(brief.inverted == full.inverted);
  CHECK(brief.degenerate == full.degenerate);
  CHECK(brief.total_volume == full.total_volume);
  CHECK(brief.inverted == 1);
  CHECK(brief.degenerate == 1);
  CHECK(brief.min_sj < 0);
}

TEST_CASE("the brief's min dihedral angle, measured only on tets whose scaled Jacobian allows one below 25 degrees, is every tet's minimum", "[quality]") {
  // A tet's dihedral angles are all at least asin(sj / sqrt 2): the brief measures the others only
  // when none of the low-sj tets is below that. Each case compares with measuring every tet.
  auto every_tet_min = [](const TetMesh& m) {
    double least = std::numeric_limits<double>::infinity();
    for (int t : m.live_tets()) {
      const Tet& v = m.tets[t];
      least = std::min(least, tet_min_dihedral_deg(m.positions[v[0]], m.positions[v[1]], m.positions[v[2]], m.positions[v[3]]));
    }
    return least;
  };
  SECTION("a jittered grid: its worst tet is among the low-sj ones") {
    const TetMesh m = jittered_grid(6);
    CHECK(mesh_quality_brief(m).min_dihedral_deg == every_tet_min(m));
  }
  SECTION("a regular tet: no low-sj tet, so every tet is measured") {
    const TetMesh m = test::single_tet(Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1));
    const double brief = mesh_quality_brief(m).min_dihedral_deg;
    CHECK(brief == every_tet_min(m));
    CHECK(brief == Approx(70.528779).epsilon(1e-6));  // acos(1/3)
  }
  SECTION("low-sj tets whose angles are all above the bound: the good tets are measured too") {
    // A regular tet beside a needle (sj 0.012, angles 60-90 degrees) and a flatter tet (sj 0.70,
    // a 54-degree angle): the minimum is the flatter tet's, among those the first pass skips.
    TetMesh m = test::single_tet(Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1));
    const int n = m.add_vertex(Vec3(10, 0, 0));
    m.add_vertex(Vec3(11, 0, 0));
    m.add_vertex(Vec3(10.5, 0.866, 0));
    m.add_vertex(Vec3(10.5, 0.289, 10));  // a tall needle over an equilateral triangle
    test::add_positive_tet(m, {n, n + 1, n + 2, n + 3});
    const int g = m.add_vertex(Vec3(20, 0, 0));
    m.add_vertex(Vec3(21, 0, 0));
    m.add_vertex(Vec3(20.5, 0.866, 0));
    m.add_vertex(Vec3(20.5, 0.289, 0.4));
    test::add_positive_tet(m, {g, g + 1, g + 2, g + 3});
    m.rebuild_adjacency();
    const double brief = mesh_quality_brief(m).min_dihedral_deg;
    CHECK(brief == every_tet_min(m));
    CHECK(brief == Approx(54.15).epsilon(1e-3));
  }
}

TEST_CASE("Hausdorff distance between an icosphere and the same scaled by 1.01 is 0.01", "[quality]") {
  const TriMesh inner = icosphere(3, 1.0);   // 1280 faces, vertices on the unit sphere
  const TriMesh outer = icosphere(3, 1.01);
  const SurfaceDistance d = surface_distance(inner, outer);
  // For a convex polytope P with the origin inside, the Hausdorff distance from P to 1.01 P is
  // 0.01 * (the largest vertex norm) = 0.01, reached at the vertices of the outer copy.
  CHECK(d.hausdorff == Approx(0.01).epsilon(0.01));
  CHECK(d.target_to_mesh.max == Approx(0.01).epsilon(1e-9));
  CHECK(d.mesh_to_target.max <= 0.01 * (1 + 1e-12));
  CHECK(d.mesh_to_target.max > 0.009);
  CHECK(d.mesh_to_target.mean < d.mesh_to_target.max);
  CHECK(d.target_diagonal == Approx(outer.bbox_diagonal()));
  CHECK(d.percent(d.hausdorff) == Approx(100.0 * d.hausdorff / outer.bbox_diagonal()));
  // At least 20 face samples per face of the coarser surface, plus vertices and midpoints.
  CHECK(d.mesh_to_target.samples >= 20 * 1280 + 642 + 1920);
  // A surface against itself is at distance 0 (up to rounding).
  const SurfaceDistance same = surface_distance(inner, inner);
  CHECK(same.hausdorff < 1e-12);
  // Explicit spacing: one face sample per spacing^2 of area.
  SurfaceSampling coarse;
  coarse.spacing = 0.5;
  CHECK(surface_distance(inner, outer, coarse).area_per_sample == Approx(0.25));
}

TEST_CASE("surface distance from a speck of a mesh to a full surface is measured, not refused", "[quality]") {
  // A smoother can shrink a one-tet start to a speck; its distance to T is then about T's radius.
  const TriMesh target = icosphere(3, 1.0);
  TriMesh speck = icosphere(0, 1e-7);  // 20 faces, total area ~1e-13
  const SurfaceDistance d = surface_distance(speck, target);
  CHECK(d.target_to_mesh.max == Approx(1.0).epsilon(1e-3));
  CHECK(d.mesh_to_target.max == Approx(1.0).epsilon(0.01));  // T's faces lie inside the unit sphere
  CHECK(d.target_to_mesh.samples < 1000000);
}

TEST_CASE("surface distance of a shifted cube is the shift", "[quality]") {
  const TriMesh cube = cube_six_tets().boundary_surface();
  TriMesh shifted = cube;
  for (auto& v : shifted.vertices) v.z() += 0.1;
  const SurfaceDistance d = surface_distance(cube, shifted);
  CHECK(d.mesh_to_target.max == Approx(0.1).epsilon(1e-12));
  CHECK(d.target_to_mesh.max == Approx(0.1).epsilon(1e-12));
  CHECK(d.hausdorff == Approx(0.1).epsilon(1e-12));
  CHECK_THROWS_AS(surface_distance(TriMesh{}, cube), InputError);
}

TEST_CASE("advol quality: text, JSON keys, --surface and exit codes", "[quality]") {
  test::TempDir dir;
  const TetMesh m = jittered_grid(3);
  write_medit_mesh(m, dir.file("grid.mesh"));
  write_boundary_obj(m, dir.file("grid.obj"));
  const std::string out = dir.file("out.txt");

  REQUIRE(test::run_advol("quality '" + dir.file("grid.mesh") + "' --json --surface '" + dir.file("grid.obj") + "'", out) == 0);
  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  CHECK(j["tets"] == 162);
  CHECK(j["vertices"] == 64);
  CHECK(j["inverted"] == 0);
  CHECK(j["degenerate"] == 0);
  CHECK(j.contains("near_degenerate"));
  CHECK(j["volume"].get<double>() == Approx(27.0));
  for (const char* key : {"scaled_jacobian", "min_dihedral_deg", "max_dihedral_deg", "radius_ratio"}) {
    INFO(key);
    for (const char* stat : {"min", "mean", "max", "p1", "p5", "p50", "p95", "p99"}) CHECK(j[key].contains(stat));
    CHECK(j[key]["histogram"]["counts"].size() == 20);
  }
  CHECK(j["surface"]["volume"]["ratio"].get<double>() == Approx(1.0));
  CHECK(j["surface"]["distance"]["hausdorff"].get<double>() < 1e-12);
  CHECK(j["surface"]["distance"].contains("hausdorff_percent"));
  CHECK(j["surface"]["distance"]["mesh_to_target"].contains("mean_percent"));

  CHECK(test::run_advol("quality '" + dir.file("grid.mesh") + "'", out) == 0);
  CHECK(test::run_advol("quality --help", out) == 0);
  CHECK(test::run_advol("quality", out) == 2);
  CHECK(test::run_advol("quality '" + dir.file("missing.mesh") + "'", out) == 2);
  CHECK(test::run_advol("quality '" + dir.file("grid.mesh") + "' --bogus", out) == 2);
  CHECK(test::run_advol("quality '" + dir.file("grid.mesh") + "' --spacing -1", out) == 2);
  CHECK(test::run_advol("quality '" + dir.file("grid.mesh") + "' --samples-per-face 2.5", out) == 2);
  CHECK(test::run_advol("quality '" + dir.file("grid.mesh") + "' --surface '" + dir.file("grid.obj") + "' --spacing 0.5", out) == 0);
  CHECK(test::run_advol("quality '" + dir.file("grid.mesh") + "' --surface '" + dir.file("missing.obj") + "'", out) == 2);
}
