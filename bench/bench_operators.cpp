// Cost of the local mesh operators and of one pass of the passes built on them: edge splits, collapse, flips
// (each timed with its inverse so the mesh returns to where it started), red refinement around one
// long edge, one guarded vertex move against the target, one smoothing pass, one quality-flip pass,
// one pass of boundary edge flips.
// Operators that have no cheap inverse run on a fresh copy made with the timer paused.
// Run: build/bench/advol_bench --benchmark_filter=Op
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "../tests/mesh_builders.h"
#include "core/advance/boundary_flips.h"
#include "core/advance/move_guard.h"
#include "core/geometry/aabb_tree.h"
#include "core/geometry/predicates.h"
#include "core/io/surface_reader.h"
#include "core/ops/edge_collapse.h"
#include "core/ops/edge_split.h"
#include "core/ops/flips.h"
#include "core/ops/quality_flips.h"
#include "core/ops/red_refinement.h"
#include "strategies/smoothing/laplacian_smoother.h"
#include "strategies/smoothing/quality_smoother.h"

using namespace advol;

namespace {

std::string mesh_path(const std::string& name) {
  const char* env = std::getenv("ADVOL_SHARED_DATA");
  return std::string(env ? env : ADVOL_SHARED_DATA_DEFAULT) + "/meshes/" + name;
}

// The refined ball used by the split and quality-flip benchmarks (4096 tets).
const TetMesh& ball3() {
  static const TetMesh m = test::tet_ball(3);
  return m;
}

// First edge (sorted ids, a < b) of a live tet whose boundary status matches `boundary`. An edge is
// on the boundary iff some tet of its shell has a boundary face containing both ends.
std::pair<int, int> find_edge(const TetMesh& m, bool boundary) {
  for (int t = 0; t < m.tet_slots(); ++t) {
    if (!m.alive(t)) continue;
    for (const auto& e : kTetEdge) {
      const int a = m.tets[t][e[0]], b = m.tets[t][e[1]];
      // Skip edges with a boundary end when asking for interior: splits deep inside are the common case.
      if (!boundary && (m.is_boundary_vertex(a) || m.is_boundary_vertex(b))) continue;
      if (boundary && !(m.is_boundary_vertex(a) && m.is_boundary_vertex(b))) continue;
      bool on_boundary = false;
      for (int s : m.edge_shell(a, b))
        for (int f = 0; f < 4; ++f)
          if (m.is_boundary_face(s, f) && m.tets[s][f] != a && m.tets[s][f] != b) on_boundary = true;
      if (on_boundary == boundary) return {std::min(a, b), std::max(a, b)};
    }
  }
  throw std::runtime_error("bench: no matching edge");
}

void bench_split(benchmark::State& state, bool boundary) {
  const TetMesh& original = ball3();
  const auto [a, b] = find_edge(original, boundary);
  TetMesh m = original;
  state.counters["shell_tets"] = static_cast<double>(original.edge_shell(a, b).size());
  for (auto _ : state) {
    state.PauseTiming();
    m = original;
    state.ResumeTiming();
    if (!split_edge(m, a, b)) state.SkipWithError("split refused");
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

static void BM_OpSplitInteriorEdge(benchmark::State& state) { bench_split(state, false); }
BENCHMARK(BM_OpSplitInteriorEdge);

static void BM_OpSplitBoundaryEdge(benchmark::State& state) { bench_split(state, true); }
BENCHMARK(BM_OpSplitBoundaryEdge);

// Split an interior edge, then collapse the new vertex back into one end: one iteration = both (the
// mesh returns to its start, so the collapse's cost is this minus BM_OpSplitInteriorEdge's).
static void BM_OpSplitThenCollapse(benchmark::State& state) {
  const TetMesh& original = ball3();
  const auto [a, b] = find_edge(original, false);
  TetMesh m = original;
  for (auto _ : state) {
    const OpResult s = split_edge(m, a, b);
    if (!s || !collapse_edge(m, a, s.new_vertex)) state.SkipWithError("split or collapse refused");
  }
  state.SetItemsProcessed(2 * state.iterations());
}
BENCHMARK(BM_OpSplitThenCollapse);

// 2-3 on the shared face 0,1,2 of two tets, then 3-2 on the new edge 3-4: one iteration = both.
static void BM_OpFlip23Then32(benchmark::State& state) {
  TetMesh m = test::two_tets_sharing_face();
  for (auto _ : state) {
    const int t = m.vertex_star(3).front();  // the tet holding apex 3; its slot may move
    if (!flip_23(m, t, m.local_index(t, 3))) state.SkipWithError("flip_23 refused");
    if (!flip_32(m, 3, 4)) state.SkipWithError("flip_32 refused");
  }
  state.SetItemsProcessed(2 * state.iterations());
}
BENCHMARK(BM_OpFlip23Then32);

// 4-4 from axis 0-1 to diagonal 2-4 and back.
static void BM_OpFlip44ThereAndBack(benchmark::State& state) {
  TetMesh m = test::octahedron_four_tets();
  for (auto _ : state) {
    if (!flip_44(m, 0, 1, 2, 4)) state.SkipWithError("flip_44 refused");
    if (!flip_44(m, 2, 4, 0, 1)) state.SkipWithError("flip_44 back refused");
  }
  state.SetItemsProcessed(2 * state.iterations());
}
BENCHMARK(BM_OpFlip44ThereAndBack);

// 2-2 on the flat square 0,2,1,3 (z = 0): diagonal 0-1 to 2-3 and back.
static void BM_OpFlip22ThereAndBack(benchmark::State& state) {
  TetMesh m = test::flat_boundary_pair();
  for (auto _ : state) {
    if (!flip_22(m, 0, 1, 2, 3)) state.SkipWithError("flip_22 refused");
    if (!flip_22(m, 2, 3, 0, 1)) state.SkipWithError("flip_22 back refused");
  }
  state.SetItemsProcessed(2 * state.iterations());
}
BENCHMARK(BM_OpFlip22ThereAndBack);

// The Kuhn cube: only the body diagonal 0-6 (sqrt 3) is longer than 1.5 (faces sqrt 2, edges 1), so
// its six tets are refined red, each into 8.
static void BM_OpRedRefineOneLongEdge(benchmark::State& state) {
  const TetMesh original = test::cube_six_tets();
  TetMesh m;
  long long tets = 0;
  for (auto _ : state) {
    state.PauseTiming();
    m = original;
    state.ResumeTiming();
    const RedRefineStats s = red_refine_long_edges(m, 1.5);
    if (s.long_edges != 1) state.SkipWithError("expected exactly one long edge");
    tets = m.num_live_tets();
  }
  state.counters["tets_after"] = static_cast<double>(tets);
}
BENCHMARK(BM_OpRedRefineOneLongEdge);

namespace {

// tet_ball(4) (32768 tets) scaled into sphere.obj, with the guard's target structures.
struct BallInSphere {
  TriMesh target = read_surface(mesh_path("sphere.obj"));
  AabbTree tree{face_boxes(target)};
  TetMesh mesh = test::tet_ball(4);
  double edge = 0;  // mean boundary edge length, the guard's cell size
  BallInSphere() {
    const Box3 box = target.bounding_box();
    const Vec3 centre = 0.5 * (box.lo + box.hi);
    const Vec3 extent = box.hi - box.lo;
    const double radius = 0.4 * std::min({extent.x(), extent.y(), extent.z()});  // 80% of the sphere
    for (Vec3& p : mesh.positions) p = centre + radius * p;
    const TriMesh surface = mesh.boundary_surface();
    double sum = 0;
    long long n = 0;
    for (const auto& f : surface.faces)
      for (int k = 0; k < 3; ++k) {
        sum += (surface.vertices[f[k]] - surface.vertices[f[(k + 1) % 3]]).norm();
        ++n;
      }
    edge = sum / n;
  }
};

const BallInSphere& ball_in_sphere() {
  static const BallInSphere b;
  return b;
}

}  // namespace

// A boundary vertex pushed outward by 10% of an edge and back: each move checks the star, the
// moved umbrella against M's boundary and against T. One iteration = two moves.
static void BM_OpGuardedBoundaryMove(benchmark::State& state) {
  const BallInSphere& b = ball_in_sphere();
  TetMesh m = b.mesh;
  MoveGuard guard(m, b.target, b.tree, b.edge, GuardOptions{});
  int v = 0;
  while (!m.is_boundary_vertex(v)) ++v;
  const Vec3 home = m.positions[v];
  const Vec3 out = home + 0.1 * b.edge * (home - 0.5 * (b.target.bounding_box().lo + b.target.bounding_box().hi)).normalized();
  for (auto _ : state) {
    if (guard.move(v, out, TargetCheck::kNoCrossing) != MoveOutcome::kAccepted) state.SkipWithError("move out refused");
    if (guard.move(v, home, TargetCheck::kNoCrossing) != MoveOutcome::kAccepted) state.SkipWithError("move back refused");
  }
  state.SetItemsProcessed(2 * state.iterations());
  state.counters["tets"] = m.num_live_tets();
}
BENCHMARK(BM_OpGuardedBoundaryMove);

namespace {

// One pass of `smoother` over a fresh copy of the ball in the sphere; items = vertices.
void bench_smoothing_pass(benchmark::State& state, Smoother& smoother) {
  const BallInSphere& b = ball_in_sphere();
  TetMesh m = b.mesh;
  MoveGuard guard(m, b.target, b.tree, b.edge, GuardOptions{});
  for (auto _ : state) {
    state.PauseTiming();
    m = b.mesh;  // same object, so the guard's reference stays valid; its boundary index is rebuilt
    guard.rebuild();
    state.ResumeTiming();
    benchmark::DoNotOptimize(smoother.smooth(m, guard));
  }
  state.SetItemsProcessed(state.iterations() * m.num_vertices());
  state.counters["tets"] = m.num_live_tets();
}

}  // namespace

static void BM_OpLaplacianPass(benchmark::State& state) {
  LaplacianSmoother smoother(LaplacianOptions{});
  bench_smoothing_pass(state, smoother);
}
BENCHMARK(BM_OpLaplacianPass)->Unit(benchmark::kMillisecond);

static void BM_OpQualitySmootherPass(benchmark::State& state) {
  QualitySmoother smoother(QualitySmootherOptions{});
  bench_smoothing_pass(state, smoother);
}
BENCHMARK(BM_OpQualitySmootherPass)->Unit(benchmark::kMillisecond);

namespace {

// Whether every tet around v is positively oriented (exact): a jitter that inverts one is undone.
bool star_positive(const TetMesh& m, int v) {
  for (int t : m.vertex_star(v)) {
    const Tet& q = m.tets[t];
    if (orient3d(m.positions[q[0]], m.positions[q[1]], m.positions[q[2]], m.positions[q[3]]) <= 0) return false;
  }
  return true;
}

// ball3() with every interior vertex moved by up to 40% of the shortest edge (a move that would
// invert a tet is skipped), so many tets fall below the quality-flip threshold.
const TetMesh& jittered_ball() {
  static const TetMesh m = [] {
    TetMesh j = ball3();
    double shortest = 1e300;
    for (int t = 0; t < j.tet_slots(); ++t)
      if (j.alive(t))
        for (const auto& e : kTetEdge)
          shortest = std::min(shortest, (j.positions[j.tets[t][e[0]]] - j.positions[j.tets[t][e[1]]]).norm());
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int v = 0; v < j.num_vertices(); ++v) {
      if (j.is_boundary_vertex(v)) continue;
      const Vec3 old = j.positions[v];
      j.positions[v] = old + 0.4 * shortest * Vec3(u(rng), u(rng), u(rng));
      if (!star_positive(j, v)) j.positions[v] = old;
    }
    return j;
  }();
  return m;
}

}  // namespace

static void BM_OpQualityFlipsPass(benchmark::State& state) {
  const TetMesh& original = jittered_ball();
  TetMesh m;
  QualityFlipOptions o;
  o.max_passes = 1;
  long long flips = 0;
  for (auto _ : state) {
    state.PauseTiming();
    m = original;
    state.ResumeTiming();
    flips = improve_by_flips(m, o).total();
  }
  state.counters["flips"] = static_cast<double>(flips);
  state.counters["tets"] = original.num_live_tets();
}
BENCHMARK(BM_OpQualityFlipsPass)->Unit(benchmark::kMillisecond);

namespace {

// T for the boundary flips' distance test: the sphere through the ball's boundary vertices, exact.
struct SphereTarget : ClosestPointQuery {
  Vec3 centre;
  double radius = 1;
  ClosestPoint closest(const Vec3& p) const override {
    ClosestPoint c;
    c.point = centre + radius * (p - centre).normalized();
    c.distance = std::abs((p - centre).norm() - radius);
    c.face = 0;
    return c;
  }
  ClosestPoint closest_within(const Vec3& p, double max_distance) const override {
    ClosestPoint c = closest(p);
    if (c.distance > max_distance) c.face = -1;
    return c;
  }
};

// The ball in the sphere with every boundary vertex slid along its sphere by up to 30% of the mean
// boundary edge (a slide that would invert a tet is skipped): many boundary edges stop being Delaunay.
const TetMesh& jittered_boundary_ball() {
  static const TetMesh m = [] {
    const BallInSphere& b = ball_in_sphere();
    TetMesh j = b.mesh;
    const Box3 box = b.target.bounding_box();
    const Vec3 centre = 0.5 * (box.lo + box.hi);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int v = 0; v < j.num_vertices(); ++v) {
      if (!j.is_boundary_vertex(v)) continue;
      const Vec3 old = j.positions[v];
      const double radius = (old - centre).norm();
      const Vec3 slid = old + 0.3 * b.edge * Vec3(u(rng), u(rng), u(rng));
      j.positions[v] = centre + radius * (slid - centre).normalized();
      if (!star_positive(j, v)) j.positions[v] = old;
    }
    return j;
  }();
  return m;
}

}  // namespace

// One flip_boundary_edges pass with the loop's settings in default.json (45 degrees, mean ratio 0.3,
// new faces within one boundary edge of T and clear of sphere.obj) on a fresh copy (copy and guard
// rebuild not timed).
static void BM_OpBoundaryFlipsPass(benchmark::State& state) {
  const BallInSphere& b = ball_in_sphere();
  const TetMesh& original = jittered_boundary_ball();
  SphereTarget sphere;
  const Box3 box = b.target.bounding_box();
  sphere.centre = 0.5 * (box.lo + box.hi);
  sphere.radius = 0.4 * std::min({(box.hi - box.lo).x(), (box.hi - box.lo).y(), (box.hi - box.lo).z()});
  TetMesh m = original;
  MoveGuard guard(m, b.target, b.tree, b.edge, GuardOptions{});
  BoundaryFlipOptions o;
  o.max_normal_angle_deg = 45;
  o.accept_mean_ratio = 0.3;
  o.max_face_distance = b.edge;
  o.avoid_target = true;  // as in the loop
  BoundaryFlipStats last;
  for (auto _ : state) {
    state.PauseTiming();
    m = original;  // same object: the guard's reference stays valid
    guard.rebuild();
    state.ResumeTiming();
    last = flip_boundary_edges(m, guard, sphere, o);
  }
  state.counters["candidates"] = static_cast<double>(last.candidates);
  state.counters["flips"] = static_cast<double>(last.applied);
  state.counters["boundary_faces"] = guard.boundary().num_faces();
}
BENCHMARK(BM_OpBoundaryFlipsPass)->Unit(benchmark::kMillisecond);
