// The per-iteration metrics: the boundary's distance to T, measured row after row.
#include <catch2/catch.hpp>

#include "experiments/run/iteration_metrics.h"
#include "mesh_builders.h"
#include "strategies/target/embree_target.h"

using namespace advol;

TEST_CASE("the boundary distance of a row reuses only the distances of vertices that did not move", "[quality]") {
  // T: the unit ball's boundary; M: the same ball shrunk to 0.8, so every boundary vertex starts
  // about 0.2 from T.
  TetMesh ball = test::tet_ball(2);
  const TriMesh target = ball.boundary_surface();
  const EmbreeTarget closest(target);
  for (Vec3& p : ball.positions) p *= 0.8;
  BoundaryDistanceMeter meter(closest);
  auto fresh = [&] { return BoundaryDistanceMeter(closest).measure(ball); };
  const BoundaryDistance first = meter.measure(ball);
  CHECK(first.max == fresh().max);
  CHECK(first.mean == fresh().mean);
  CHECK(first.max == Approx(0.2).margin(0.05));
  // One boundary vertex moves out onto T: the next row sees its new distance, not the one it
  // had, and the mean drops accordingly.
  const std::vector<char> on_boundary = ball.boundary_vertex_flags();
  int moved = 0;
  while (!on_boundary[moved]) ++moved;
  const Vec3 was = ball.positions[moved];
  ball.positions[moved] = was / 0.8;
  const BoundaryDistance second = meter.measure(ball);
  CHECK(second.max == fresh().max);
  CHECK(second.mean == fresh().mean);
  CHECK(second.mean < first.mean);
  // Moved back, it gets its first distance again (measured anew: it was not where it is now at
  // the last row).
  ball.positions[moved] = was;
  const BoundaryDistance third = meter.measure(ball);
  CHECK(third.mean == first.mean);
  CHECK(third.max == first.max);
}
