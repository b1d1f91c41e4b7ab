#include <catch2/catch.hpp>

#include <algorithm>

#include "core/advance/move_guard.h"
#include "core/quality/tet_quality.h"
#include "mesh_builders.h"
#include "mesh_checks.h"
#include "strategies/smoothing/quality_smoother.h"

using namespace advol;


TEST_CASE("quality smoother: the analytic energy gradient matches central differences", "[smoothing]") {
  TetMesh m = test::octahedron_ball();
  m.positions[0] = Vec3(0.31, -0.17, 0.22);  // the centre, off centre
  const std::vector<int> star = m.vertex_star(0);
  for (double exponent : {1.0, 2.0, 3.5}) {
    INFO("exponent " << exponent);
    double energy = 0;
    const Vec3 g = star_energy_gradient(m, star, 0, exponent, &energy);
    CHECK(energy == star_energy(m, star, 0, m.positions[0], exponent));  // the smoother relies on the same bits
    const double h = 1e-6;
    for (int a = 0; a < 3; ++a) {
      Vec3 xp = m.positions[0], xm = m.positions[0];
      xp[a] += h;
      xm[a] -= h;
      const double fd = (star_energy(m, star, 0, xp, exponent) - star_energy(m, star, 0, xm, exponent)) / (2 * h);
      CHECK(g[a] == Approx(fd).epsilon(1e-5));
    }
  }
  // A flat tet in the star: the energy that comes with the gradient is infinite, as star_energy's.
  {
    TetMesh flat = m;
    flat.positions[0] = flat.positions[1];
    double energy = 0;
    CHECK_FALSE(star_energy_gradient(flat, star, 0, 2.0, &energy).allFinite());
    CHECK(std::isinf(energy));
  }
  // At the centre of the regular octahedron the energy is stationary.
  m.positions[0] = Vec3::Zero();
  CHECK(star_energy_gradient(m, star, 0, 2.0).norm() < 1e-12);
}

TEST_CASE("quality smoother: a displaced interior vertex moves back, the worst tet improves, no tet inverts", "[smoothing]") {
  TetMesh m = test::octahedron_ball();
  m.positions[0] = Vec3(0.55, 0.2, -0.1);
  const double before = test::min_mean_ratio(m), volume = m.total_volume();
  const TriMesh target = m.boundary_surface();
  const AabbTree tree(face_boxes(target));
  MoveGuard guard(m, target, tree, 0.5, GuardOptions{5});
  QualitySmootherOptions o;
  o.smooth_boundary = false;
  o.steps_per_vertex = 20;
  QualitySmoother smoother(o);
  const MoveStats stats = smoother.smooth(m, guard);
  CHECK(stats.accepted + stats.bisected > 0);
  CHECK(test::min_mean_ratio(m) > before + 0.2);
  CHECK(m.positions[0].norm() < 0.2);
  test::require_valid(m, volume);  // an interior move keeps the region
}

namespace {

// True if one smoothing pass (interior only) leaves the octahedron ball's centre, put at `displaced`,
// exactly where it is.
bool centre_stays(const Vec3& displaced, QualitySmootherOptions o) {
  TetMesh m = test::octahedron_ball();
  m.positions[0] = displaced;
  const TriMesh target = m.boundary_surface();
  const AabbTree tree(face_boxes(target));
  MoveGuard guard(m, target, tree, 0.5, GuardOptions{5});
  o.smooth_boundary = false;
  QualitySmoother(o).smooth(m, guard);
  return m.positions[0] == displaced;
}

}  // namespace

TEST_CASE("quality smoother: skip_above leaves vertices whose stars are already good enough", "[smoothing]") {
  for (double skip_above : {0.0, 1.0}) {
    QualitySmootherOptions o;
    o.skip_above = skip_above;  // 0: every star counts as good; 1: none does
    CHECK(centre_stays(Vec3(0.55, 0.2, -0.1), o) == (skip_above == 0.0));
  }
}

TEST_CASE("quality smoother: settle_gain leaves a vertex whose first step would gain little, and only that one", "[smoothing]") {
  // The centre of the octahedron ball a hair off its optimum: its first step would lower the star's
  // energy by far less than 3%, so with settle_gain 0.03 it stays, bit for bit; without, it moves.
  // Far off, the step gains more than that and the vertex moves either way.
  for (const double offset : {0.002, 0.3}) {
    for (const double settle_gain : {0.0, 0.03}) {
      INFO("offset " << offset << ", settle_gain " << settle_gain);
      QualitySmootherOptions o;
      o.settle_gain = settle_gain;
      o.line_search_halvings = 12;  // trial steps down to 1e-4 of an edge: fine enough for the near one
      CHECK(centre_stays(Vec3(offset, 0.5 * offset, -0.3 * offset), o) == (offset < 0.01 && settle_gain > 0));
    }
  }
}

TEST_CASE("quality smoother: skipping vertices settled in an unchanged star gives the same mesh, bit for bit", "[smoothing]") {
  // One smoother kept across passes (it remembers settled stars) against a fresh one every pass (it
  // smooths every vertex): the positions must agree exactly after every pass.
  TetMesh kept_mesh = test::tet_ball(2);
  unsigned seed = 12345;
  auto jitter = [&seed]() { seed = seed * 1103515245u + 12345u; return ((seed >> 8) % 2001) / 1000.0 - 1.0; };
  for (int v = 0; v < kept_mesh.num_vertices(); ++v)
    if (!kept_mesh.is_boundary_vertex(v)) kept_mesh.positions[v] += 0.04 * Vec3(jitter(), jitter(), jitter());
  TetMesh fresh_mesh = kept_mesh;
  const TriMesh target = kept_mesh.boundary_surface();
  const AabbTree tree(face_boxes(target));
  MoveGuard kept_guard(kept_mesh, target, tree, 0.5, GuardOptions{5});
  MoveGuard fresh_guard(fresh_mesh, target, tree, 0.5, GuardOptions{5});
  QualitySmootherOptions o;
  QualitySmoother kept(o);
  for (int pass = 0; pass < 12; ++pass) {
    INFO("pass " << pass);
    kept.smooth(kept_mesh, kept_guard);
    QualitySmoother(o).smooth(fresh_mesh, fresh_guard);
    REQUIRE(kept_mesh.positions == fresh_mesh.positions);
  }
  CHECK(kept.skipped_settled() > 0);
  test::require_valid(kept_mesh, fresh_mesh.total_volume());
}
