// Cost of the target queries on buste (17k vertices, the largest developer model): sampled signed
// distance vs exact closest point vs first ray hit, the seed search, and building the structures.
// Run: build/bench/advol_bench --benchmark_filter=Target
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "core/io/surface_reader.h"
#include "core/validate/surface_check.h"
#include "strategies/target/embree_target.h"
#include "strategies/target/openvdb_distance_field.h"
#include "strategies/target/seed.h"

using namespace advol;

namespace {

std::string mesh_path(const std::string& name) {
  const char* env = std::getenv("ADVOL_SHARED_DATA");
  return std::string(env ? env : ADVOL_SHARED_DATA_DEFAULT) + "/meshes/" + name;
}

struct Buste {
  TriMesh mesh = read_surface(mesh_path("buste.obj"));
  OpenVdbDistanceField field{mesh};  // default voxel: 0.5% of the diagonal
  EmbreeTarget embree{mesh};
  std::vector<Vec3> inside;      // points the field puts more than a voxel inside
  std::vector<Vec3> directions;  // random unit vectors
  Buste() {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> unit(0, 1);
    std::normal_distribution<double> normal;
    const Box3 box = mesh.bounding_box();
    while (inside.size() < 4096) {
      const Vec3 p = box.lo + (box.hi - box.lo).cwiseProduct(Vec3(unit(rng), unit(rng), unit(rng)));
      if (field.signed_distance(p) > field.voxel_size()) inside.push_back(p);
    }
    for (int i = 0; i < 4096; ++i) directions.push_back(Vec3(normal(rng), normal(rng), normal(rng)).normalized());
  }
};

const Buste& buste() {
  static const Buste b;
  return b;
}

}  // namespace

static void BM_TargetFieldSignedDistance(benchmark::State& state) {
  const Buste& b = buste();
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(b.field.signed_distance(b.inside[i++ & 4095]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TargetFieldSignedDistance);

static void BM_TargetExactClosest(benchmark::State& state) {
  const Buste& b = buste();
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(b.embree.closest(b.inside[i++ & 4095]).distance);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TargetExactClosest);

// Near the surface (within a voxel), where the advancing front asks.
static void BM_TargetExactClosestWithinVoxel(benchmark::State& state) {
  const Buste& b = buste();
  const double r = b.field.voxel_size();
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(b.embree.closest_within(b.inside[i++ & 4095], r).face);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TargetExactClosestWithinVoxel);

static void BM_TargetFirstHit(benchmark::State& state) {
  const Buste& b = buste();
  const double inf = std::numeric_limits<double>::infinity();
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(b.embree.first_hit(b.inside[i & 4095], b.directions[(i * 7) & 4095], inf).distance);
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TargetFirstHit);

static void BM_TargetFindSeed(benchmark::State& state) {
  const Buste& b = buste();
  for (auto _ : state) benchmark::DoNotOptimize(find_seed(b.field, b.embree, b.mesh).distance);
}
BENCHMARK(BM_TargetFindSeed)->Unit(benchmark::kMillisecond);

// Argument: voxel size in tenths of a percent of the bbox diagonal (5 = 0.5%, 10 = 1%).
static void BM_TargetFieldBuild(benchmark::State& state) {
  const TriMesh& mesh = buste().mesh;
  OpenVdbFieldOptions o;
  o.voxel_size_rel = state.range(0) * 1e-3;
  double memory = 0;
  for (auto _ : state) {
    const OpenVdbDistanceField field(mesh, o);
    memory = static_cast<double>(field.memory_bytes());
  }
  state.counters["memory_MB"] = memory / 1e6;
}
BENCHMARK(BM_TargetFieldBuild)->Arg(5)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(3);

static void BM_TargetEmbreeBuild(benchmark::State& state) {
  const TriMesh& mesh = buste().mesh;
  for (auto _ : state) benchmark::DoNotOptimize(EmbreeTarget(mesh).build_seconds());
}
BENCHMARK(BM_TargetEmbreeBuild)->Unit(benchmark::kMillisecond);

// Reading and validating the input: what the unit tests used to time with a wall-clock bound.
static void BM_SurfaceReadBuste(benchmark::State& state) {
  const std::string path = mesh_path("buste.obj");
  for (auto _ : state) benchmark::DoNotOptimize(read_surface(path).faces.size());
}
BENCHMARK(BM_SurfaceReadBuste)->Unit(benchmark::kMillisecond);

static void BM_SurfaceCheckBuste(benchmark::State& state) {
  const TriMesh& mesh = buste().mesh;
  for (auto _ : state) benchmark::DoNotOptimize(check_surface(mesh).valid);
}
BENCHMARK(BM_SurfaceCheckBuste)->Unit(benchmark::kMillisecond);
