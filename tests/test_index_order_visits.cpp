// visit_in_index_order: a Gauss-Seidel pass on several threads with the sequential pass's result.
#include <catch2/catch.hpp>

#include <atomic>

#include <tbb/task_arena.h>

#include "core/advance/move_guard.h"
#include "core/ops/index_order_visits.h"
#include "mesh_builders.h"
#include "mesh_checks.h"
#include "strategies/smoothing/quality_smoother.h"

using namespace advol;

namespace {

// Moves every interior vertex off its place, and the boundary ones a little along the boundary.
void jitter(TetMesh& m, double amount) {
  unsigned seed = 777;
  auto next = [&seed]() { seed = seed * 1103515245u + 12345u; return ((seed >> 8) % 2001) / 1000.0 - 1.0; };
  for (int v = 0; v < m.num_vertices(); ++v) {
    const Vec3 d(next(), next(), next());
    m.positions[v] += (m.is_boundary_vertex(v) ? 0.2 : 1.0) * amount * d;
  }
}

}  // namespace

TEST_CASE("index-order visits: every vertex once, neighbours and chained vertices in index order", "[ops][parallel]") {
  const TetMesh m = test::tet_ball(3);
  std::vector<int> vertices;
  std::vector<char> chained(m.num_vertices(), 0);
  for (int v = 0; v < m.num_vertices(); v += (v % 7 == 3 ? 2 : 1)) vertices.push_back(v);  // some left out
  for (int v : vertices) chained[v] = m.is_boundary_vertex(v);
  std::vector<std::atomic<int>> when(m.num_vertices());
  for (auto& w : when) w = -1;
  std::atomic<int> clock{0}, repeats{0};
  tbb::task_arena four(4);
  four.execute([&] {
    visit_in_index_order(m, vertices, chained, [&](int v) {
      if (when[v].exchange(clock++) != -1) ++repeats;
    });
  });
  CHECK(repeats == 0);
  CHECK(clock == static_cast<int>(vertices.size()));
  std::vector<char> visited(m.num_vertices(), 0);
  for (int v : vertices) visited[v] = 1;
  for (int v = 0; v < m.num_vertices(); ++v) CHECK((when[v] >= 0) == (visited[v] != 0));
  int out_of_order = 0, neighbour_pairs = 0;
  for (int t = 0; t < m.tet_slots(); ++t)
    if (m.alive(t))
      for (int a : m.tets[t])
        for (int b : m.tets[t])
          if (a < b && visited[a] && visited[b]) {
            ++neighbour_pairs;
            out_of_order += when[a] > when[b];
          }
  CHECK(neighbour_pairs > 0);
  CHECK(out_of_order == 0);
  int previous = -1;
  for (int v : vertices) {
    if (!chained[v]) continue;
    if (previous >= 0) CHECK(when[previous] < when[v]);
    previous = v;
  }
}

TEST_CASE("quality smoother: the parallel pass moves every vertex exactly as the sequential one", "[smoothing][parallel]") {
  TetMesh serial_mesh = test::tet_ball(3);
  jitter(serial_mesh, 0.015);
  TetMesh parallel_mesh = serial_mesh;
  const TriMesh target = serial_mesh.boundary_surface();
  const AabbTree tree(face_boxes(target));
  MoveGuard serial_guard(serial_mesh, target, tree, 0.5, GuardOptions{5});
  MoveGuard parallel_guard(parallel_mesh, target, tree, 0.5, GuardOptions{5});
  QualitySmootherOptions o;
  o.parallel = false;
  QualitySmoother serial(o);
  o.parallel = true;
  QualitySmoother parallel(o);
  tbb::task_arena four(4);
  long long moved = 0;
  for (int pass = 0; pass < 6; ++pass) {
    INFO("pass " << pass);
    const MoveStats s = serial.smooth(serial_mesh, serial_guard);
    MoveStats p;
    four.execute([&] { p = parallel.smooth(parallel_mesh, parallel_guard); });
    REQUIRE(parallel_mesh.positions == serial_mesh.positions);
    CHECK(p.accepted == s.accepted);
    CHECK(p.bisected == s.bisected);
    CHECK(p.undone == s.undone);
    moved += s.accepted + s.bisected;
  }
  CHECK(moved > serial_mesh.num_vertices());  // the passes did move vertices, boundary ones too
  CHECK(parallel.skipped_settled() == serial.skipped_settled());
  CHECK(parallel_guard.refusals().inverted == serial_guard.refusals().inverted);
  test::require_valid(parallel_mesh, serial_mesh.total_volume());
}
