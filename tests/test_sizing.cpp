// Sizing "thickness": T's thickness from inward rays, and the local length it gives M.
#include <catch2/catch.hpp>

#include <algorithm>

#include "core/io/input_error.h"
#include "experiments/config/mesh_config.h"
#include "mesh_builders.h"
#include "strategies/registry.h"
#include "strategies/start/icosphere_start.h"
#include "strategies/sizing/thickness_sizing.h"
#include "strategies/target/embree_target.h"

using namespace advol;

namespace {

// The boundary of the tet ball (a unit sphere), flattened along z by `squash`: a disc-like
// ellipsoid 2 * squash thick at its centre.
TriMesh squashed_sphere(double squash) {
  TriMesh t = test::tet_ball(3).boundary_surface();
  for (Vec3& p : t.vertices) p.z() *= squash;
  return t;
}

int top_pole(const TriMesh& t) {
  return static_cast<int>(std::max_element(t.vertices.begin(), t.vertices.end(),
                                           [](const Vec3& a, const Vec3& b) { return a.z() < b.z(); }) -
                          t.vertices.begin());
}

}  // namespace

TEST_CASE("sizing: the thickness at a vertex is the median length of its inward rays through T", "[sizing]") {
  for (double squash : {1.0, 0.1}) {
    INFO("squash " << squash);
    const TriMesh t = squashed_sphere(squash);
    const EmbreeTarget rays(t);
    const std::vector<double> thickness = vertex_thickness(t, rays);
    // Through the pole the normal ray crosses the whole height 2 * squash; the six rays tilted by 30
    // degrees (the median is one of them) cross 2 cos 30 = 1.73 of it in the ball, a little more than
    // the height in the flat disc.
    const double at_pole = thickness[top_pole(t)];
    CHECK(at_pole >= 0.85 * 2 * squash);
    CHECK(at_pole <= 1.25 * 2 * squash);
    for (double w : thickness) CHECK(w > 0);
  }
}

TEST_CASE("sizing: the local length shrinks in a thin part, to thickness over cells_across, and is l elsewhere", "[sizing]") {
  const double l = 0.4;
  ThicknessSizingOptions o;
  o.cells_across = 2;
  o.min_scale = 0.1;
  SECTION("a ball thicker than 2 l keeps l everywhere") {
    const TriMesh t = squashed_sphere(1.0);
    const EmbreeTarget rays(t);
    const ThicknessSizing sizing(t, TargetThickness(t, rays), l, o);
    // Exactly 1, not 1 minus rounding: a scale below 1 would count as locally sized.
    int below = 0;
    for (double x = -0.9; x < 0.9; x += 0.0731)
      for (double y = -0.9; y < 0.9; y += 0.0677)
        for (double z = -0.9; z < 0.9; z += 0.0893) below += sizing.scale_at(Vec3(x, y, z)) != 1.0;
    CHECK(below == 0);
    CHECK(sizing.refined_fraction() == 0.0);
  }
  SECTION("a disc 0.2 thick gets about 0.1 / l at its centre, and no less than min_scale") {
    const TriMesh t = squashed_sphere(0.1);
    const EmbreeTarget rays(t);
    const ThicknessSizing sizing(t, TargetThickness(t, rays), l, o);
    const double centre = sizing.scale_at(Vec3(0, 0, 0));
    CHECK(centre >= o.min_scale);
    CHECK(centre <= 1.3 * 0.2 / (o.cells_across * l));
    CHECK(sizing.refined_fraction() > 0.0);
    o.min_scale = 0.5;
    CHECK(ThicknessSizing(t, TargetThickness(t, rays), l, o).scale_at(Vec3(0, 0, 0)) == Approx(0.5).margin(1e-6));
  }
}

TEST_CASE("sizing: at k l, scaled options give k times the lengths at l, coarsened ones the same lengths", "[sizing]") {
  // A disc 0.2 thick at l = 0.2 (0.2 / cells_across = half of l at its centre) and the coarse fields
  // a coarse-to-fine loop builds at 2 l.
  const double l = 0.2, k = 2;
  const TriMesh t = squashed_sphere(0.1);
  const EmbreeTarget rays(t);
  ThicknessSizingOptions o;
  o.min_scale = 0.05;
  const TargetThickness thickness(t, rays);  // one set of rays for the three
  const ThicknessSizing fine(t, thickness, l, o);
  const ThicknessSizing scaled(t, thickness, k * l, o.scaled(k));
  const ThicknessSizing coarsened(t, thickness, k * l, o.coarsened(k));
  int compared = 0;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j) {
      if (i * i + j * j > 9) continue;  // within 0.3 of the centre: away from the rim, where it thins
      const double x = 0.1 * i, y = 0.1 * j;
      const Vec3 p(x, y, 0);
      const double at_l = fine.scale_at(p) * l;
      ++compared;
      INFO("at " << x << ", " << y << ": length " << at_l);
      REQUIRE(at_l < 0.6 * l);  // the disc is thin here: lengths under l, over the floor
      // Over the same thickness, scaled doubles the lengths and coarsened keeps them (up to how grids
      // of k l / 2 and l / 2 cells interpolate), and exactly k apart from each other.
      CHECK(scaled.scale_at(p) * k * l == Approx(k * at_l).epsilon(0.2));
      CHECK(coarsened.scale_at(p) * k * l == Approx(at_l).epsilon(0.2));
      CHECK(scaled.scale_at(p) == Approx(k * coarsened.scale_at(p)).epsilon(1e-6));
    }
  CHECK(compared == 29);
}

TEST_CASE("sizing: the config names the strategy, fills in its options and refuses unknown ones", "[sizing][config]") {
  MeshConfig c = parse_mesh_config(nlohmann::json::parse(R"({"sizing": {"name": "thickness", "cells_across": 3}})"));
  const nlohmann::json resolved = c.resolved()["sizing"];
  CHECK(resolved["name"] == "thickness");
  CHECK(resolved["cells_across"] == 3.0);
  CHECK(resolved.contains("min_scale"));
  CHECK(parse_mesh_config(nlohmann::json::object()).resolved()["sizing"]["name"] == "uniform");
  CHECK_THROWS_AS(parse_mesh_config(nlohmann::json::parse(R"({"sizing": {"name": "thickness", "cels": 3}})")), InputError);
  CHECK_THROWS_AS(parse_mesh_config(nlohmann::json::parse(R"({"sizing": {"name": "feature"}})")), InputError);
  CHECK_THROWS_AS(parse_mesh_config(nlohmann::json::parse(R"({"sizing": {"name": "thickness", "min_scale": 0}})")), InputError);
}

TEST_CASE("sizing: where T curves too tightly for chords of length l, the local length follows its curvature", "[sizing]") {
  const TriMesh t = unit_icosphere(4);  // radius 1, edges about 0.08
  const double l = 0.4;
  // Within l/2 of a vertex the unit sphere leaves its tangent plane by at most (l/2)^2 / 2 = 0.02
  // (up to 15% more: the icosphere's faces are chords, inside the sphere, and its area-weighted
  // vertex normals are not quite radial).
  const std::vector<double> h = vertex_flatness_deviation(t, 0.5 * l);
  CHECK(*std::max_element(h.begin(), h.end()) <= 0.023);
  CHECK(*std::min_element(h.begin(), h.end()) >= 0.01);
  const EmbreeTarget rays(t);
  ThicknessSizingOptions o;
  o.min_scale = 0.1;
  SECTION("ignored by default: the ball is thicker than 2 l") { CHECK(ThicknessSizing(t, TargetThickness(t, rays), l, o).refined_fraction() == 0.0); }
  SECTION("a chord may stray 0.005: the length near T is about l sqrt(0.005 / 0.02) = l / 2, and l deep inside") {
    o.max_chord_deviation = 0.005 / l;
    const ThicknessSizing sizing(t, TargetThickness(t, rays), l, o);
    for (const Vec3& p : {Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(0.6, 0, 0.8)}) {
      INFO(p.transpose());
      CHECK(sizing.scale_at(0.99 * p) >= 0.45);
      CHECK(sizing.scale_at(0.99 * p) <= 0.6);
    }
    CHECK(sizing.scale_at(Vec3::Zero()) == 1.0);
    o.max_chord_deviation = 0.03 / l;  // more than the sphere's 0.02: no effect
    CHECK(ThicknessSizing(t, TargetThickness(t, rays), l, o).refined_fraction() == 0.0);
  }
}
