// The two repairs a run makes to a valid but odd target: an exact power-of-two rescale
// (core/geometry/exact_rescale.h) and the reversal of an inside-out surface (core/validate/orient_outward.h).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "core/geometry/exact_rescale.h"
#include "core/validate/orient_outward.h"
#include "core/validate/target_surface.h"

using namespace advol;

namespace {

// The octahedron |x|+|y|+|z| = 1, faces outward.
TriMesh octahedron() {
  TriMesh m;
  m.vertices = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  m.faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return m;
}

}  // namespace

TEST_CASE("unit_scale_exponent brings a diagonal to between 1 and 2", "[bad-input]") {
  for (const double d : {1.0, 1.5, 1.9999999, 2.0, 0.5, 3.0, 1e-9, 1.7e-9, 1e30, 2.2e30, 1e300, 1e-300, 5e-324}) {
    INFO(d);
    const int k = unit_scale_exponent(d);
    CHECK(std::ldexp(d, k) >= 1.0);
    CHECK(std::ldexp(d, k) < 2.0);
  }
  CHECK(unit_scale_exponent(1.0) == 0);
  CHECK(unit_scale_exponent(2.0) == -1);
  CHECK(unit_scale_exponent(0.5) == 1);
  CHECK(unit_scale_exponent(0.0) == 0);
  CHECK(unit_scale_exponent(std::numeric_limits<double>::infinity()) == 0);
  CHECK(unit_scale_exponent(std::numeric_limits<double>::quiet_NaN()) == 0);
}

TEST_CASE("scale_exactly round-trips bit for bit, and refuses what would overflow or lose bits", "[bad-input]") {
  const std::vector<Vec3> original = {{0.1, -0.0, 3.0}, {1e-17, 7.25, -1e10}, {5e-324, 0, 1}};
  std::vector<Vec3> p = original;
  REQUIRE(scale_exactly(p, 100));  // a subnormal scaled up is exact
  CHECK(p[0].x() == std::ldexp(0.1, 100));
  REQUIRE(scale_exactly(p, -100));
  CHECK(p == original);

  std::vector<Vec3> huge = {{1e300, 0, 0}};
  CHECK_FALSE(scale_exactly(huge, 100));  // overflow
  CHECK(huge[0].x() == 1e300);            // unchanged
  std::vector<Vec3> tiny = {{1, 0, 0}, {0.1, 0, 0}};
  CHECK_FALSE(scale_exactly(tiny, -1070));  // 0.1 * 2^-1070 is subnormal: bits lost
  CHECK(tiny[1].x() == 0.1);
}

TEST_CASE("an inside-out surface is reversed with a warning, other faults are left alone", "[bad-input]") {
  TriMesh m = octahedron();
  for (Tri& f : m.faces) std::swap(f[1], f[2]);
  SurfaceReport r = check_surface(m);
  REQUIRE(r.reasons == std::vector<std::string>{kInsideOutReason});
  const double volume = r.signed_volume;
  REQUIRE(reverse_if_inside_out(m, r));
  CHECK(r.valid);
  CHECK(r.reasons.empty());
  CHECK(r.warnings == std::vector<std::string>{kReversedWarning});
  CHECK(r.signed_volume == -volume);
  CHECK(m.faces == octahedron().faces);
  // The report now describes the surface: checking it again gives the same verdict.
  const SurfaceReport again = check_surface(m);
  CHECK(again.valid);
  CHECK(again.signed_volume == r.signed_volume);

  // Inside-out and open: two reasons, so nothing is reversed.
  TriMesh open = octahedron();
  for (Tri& f : open.faces) std::swap(f[1], f[2]);
  open.faces.pop_back();
  SurfaceReport open_report = check_surface(open);
  CHECK_FALSE(reverse_if_inside_out(open, open_report));
  CHECK_FALSE(open_report.valid);
  // Outward already: nothing to do.
  TriMesh good = octahedron();
  SurfaceReport good_report = check_surface(good);
  CHECK_FALSE(reverse_if_inside_out(good, good_report));
  CHECK(good_report.warnings.empty());
}

TEST_CASE("prepare_target_surface rescales only far from unit size and reports in the file's units", "[bad-input]") {
  TriMesh m = octahedron();  // diagonal 2 sqrt 3
  const TargetSurface unit = prepare_target_surface("o.obj", m);
  CHECK(unit.scale_exponent == 0);
  CHECK(unit.warnings.empty());
  CHECK(unit.surface.vertices == m.vertices);

  for (Vec3& p : m.vertices) p *= 0x1p-40;
  const TargetSurface tiny = prepare_target_surface("o.obj", m);
  CHECK(tiny.scale_exponent == 39);  // 2^39 * 2^-40 * 2 sqrt 3 = sqrt 3, in [1, 2)
  std::vector<Vec3> half = octahedron().vertices;
  for (Vec3& p : half) p *= 0.5;
  CHECK(tiny.surface.vertices == half);
  CHECK(tiny.original.vertices == m.vertices);
  CHECK(tiny.diagonal == unit.report.bbox_diagonal / 2);
  CHECK(tiny.report.bbox_diagonal == std::ldexp(unit.report.bbox_diagonal, -40));
  CHECK(tiny.report.signed_volume == std::ldexp(unit.report.signed_volume, -120));
  CHECK(tiny.to_file_units(1.0) == 0x1p-39);
  REQUIRE(tiny.warnings.size() == 1);
  CHECK(tiny.warnings[0].find("meshed at 2^39 times its size") != std::string::npos);
}
