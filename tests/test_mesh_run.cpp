// End-to-end runs of `advol mesh`: small, coarse runs whose outputs are read back and checked.
#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/advance/advancing_volumes.h"
#include "core/io/tet_mesh_reader.h"
#include "core/io/surface_reader.h"
#include "core/quality/mesh_quality.h"
#include "core/validate/self_intersections.h"
#include "test_support.h"

using namespace advol;

namespace {

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// The written mesh is valid: invariants (positive exact orientation, closed manifold boundary, ball
// topology) and an embedded boundary.
void check_output_mesh(const std::string& path) {
  TetMesh m = read_tet_mesh(path);
  const InvariantReport r = m.check_invariants();
  INFO((r.problems.empty() ? std::string() : r.problems.front()));
  CHECK(r.ok);
  CHECK(mesh_quality(m).inverted == 0);
  const TriMesh b = m.boundary_surface();
  CHECK(find_self_intersections(b.vertices, b.faces, std::vector<char>(b.faces.size(), 1), 1).pairs == 0);
}

// How often the loop's tet count grows more than 4x from one metrics row to the next: each switch
// of coarse to fine that subdivides (splitting every edge of a tet makes 8).
int subdivision_jumps(const std::string& metrics_path) {
  std::vector<long long> tets;
  std::ifstream metrics(metrics_path);
  for (std::string line; std::getline(metrics, line);) tets.push_back(nlohmann::json::parse(line)["tets"].get<long long>());
  int jumps = 0;
  for (size_t i = 1; i < tets.size(); ++i) jumps += tets[i] > 4 * tets[i - 1];
  return jumps;
}

}  // namespace

TEST_CASE("advol mesh converges on the sphere with the default config at a coarse edge length", "[mesh]") {
  test::TempDir dir;
  const std::string out = dir.file("sphere.mesh");
  const int code = test::run_advol("mesh '" + test::mesh_path("sphere.obj") + "' -o '" + out + "' --config '" +
                                   test::source_path("configs/default.json") +
                                   "' --set target_edge_length=0.1 --set limits.timeout_seconds=300 --quiet",
                                   dir.file("log.txt"));
  REQUIRE(code == 0);
  check_output_mesh(out);
  const auto summary = read_json(dir.file("sphere.summary.json"));
  CHECK(summary["converged"].get<bool>());
  CHECK(summary["inverted_tets"].get<int>() == 0);
  // The quality targets of issue 6 (min scaled Jacobian 0.2, min dihedral 15 degrees).
  CHECK(summary["scaled_jacobian"]["min"].get<double>() >= 0.2);
  CHECK(summary["min_dihedral_deg"].get<double>() >= 15.0);
  // M's boundary near T: its faces, chords of l = 10% of the diagonal, straddle T after the fit.
  CHECK(summary["distance_percent_of_diagonal"]["mesh_to_target_mean"].get<double>() < 1.0);
  CHECK(summary["fill_fraction"].get<double>() > 0.9);
  CHECK(summary["boundary_fit"]["accepted"].get<long long>() > 0);
  // Every end step timed, last the fit, and together no longer than the run.
  double end_seconds = 0;
  for (const auto& stage : summary["end_stages"]) {
    CHECK(stage["seconds"].get<double>() >= 0);
    end_seconds += stage["seconds"].get<double>();
  }
  CHECK(summary["end_stages"].back()["stage"] == "boundary fit");
  CHECK(end_seconds <= summary["seconds"].get<double>());
  // One metrics row per iteration, and the resolved config beside the output.
  std::ifstream metrics(dir.file("sphere.metrics.jsonl"));
  int rows = 0;
  long long loop_flips = 0;
  for (std::string line; std::getline(metrics, line);) {
    const auto row = nlohmann::json::parse(line);
    CHECK(row["inverted_tets"].get<int>() == 0);
    const auto& flips = row["boundary_flips"];
    CHECK(flips["flipped"].get<long long>() <= flips["candidates"].get<long long>());
    loop_flips += flips["flipped"].get<long long>();
    ++rows;
  }
  CHECK(rows == summary["iterations"].get<int>());
  // The summary's boundary flips: the loop's, per iteration in the metrics, plus the final rounds'.
  CHECK(loop_flips <= summary["boundary_flips"]["flipped"].get<long long>());
  const auto resolved = read_json(dir.file("sphere.config.json"));
  CHECK(resolved["smoother"]["name"] == "quality");
  CHECK(resolved["target_edge_length"].get<double>() == 0.1);
}

TEST_CASE("the final rounds stop after the first round that leaves the quality settled, and run in full without a gain", "[mesh]") {
  test::TempDir dir;
  auto run = [&](const std::string& name, const std::string& sets) {
    const std::string out = dir.file(name + ".mesh");
    const int code = test::run_advol("mesh '" + test::mesh_path("sphere.obj") + "' -o '" + out + "' --config '" +
                                     test::source_path("configs/default.json") +
                                     "' --set target_edge_length=0.05 --set advance.final_quality_passes=10 " + sets +
                                     " --set limits.timeout_seconds=300 --quiet",
                                     dir.file(name + ".log"));
    REQUIRE(code == 0);
    return read_json(dir.file(name + ".summary.json"));
  };
  const auto with_gain = run("gain", "--set advance.final_rounds_min_gain=0.0005");
  const int rounds = with_gain["final_rounds"].get<int>();
  const auto& recorded = with_gain["final_round_quality"];
  REQUIRE(rounds >= 1);
  REQUIRE(rounds <= 10);
  REQUIRE(static_cast<int>(recorded.size()) == rounds + 1);  // before the first round, then after each
  std::vector<RoundQuality> quality;
  for (const auto& r : recorded) {
    quality.push_back({r["mean_sj"].get<double>(), r["min_sj"].get<double>(), r["min_dihedral_deg"].get<double>()});
    // No round stops short of settled: every round but the last left the quality moving.
    const bool settled = final_round_settled(quality, 0.0005);
    if (static_cast<int>(quality.size()) <= rounds) CHECK_FALSE(settled);
    else if (rounds < 10) CHECK(settled);  // stopped early: the last round settled it
  }
  const auto without = run("all", "--set advance.final_rounds_min_gain=0");
  CHECK(without["final_rounds"].get<int>() == 10);
  CHECK(without["final_round_quality"].empty());
}

TEST_CASE("on chamfer the crease fit puts M's boundary onto T's creases and corners, and the distance to T falls, and the opt-in snap puts held vertices on its reflex creases", "[mesh]") {
  test::TempDir dir;
  auto run = [&](const std::string& name, double crease_angle, const std::string& more = "") {
    const std::string out = dir.file(name + ".mesh");
    const int code = test::run_advol("mesh '" + test::mesh_path("chamfer.obj") + "' -o '" + out + "' --config '" +
                                     test::source_path("configs/default.json") +
                                     "' --set target_edge_length=0.05 --set advance.crease_angle=" + std::to_string(crease_angle) +
                                     " --set limits.timeout_seconds=300 --set advance.boundary_flip_angle=0 --quiet " + more,
                                     dir.file(name + ".log"));
    REQUIRE(code == 0);
    check_output_mesh(out);
    return read_json(dir.file(name + ".summary.json"));
  };
  const auto off = run("off", 0), on = run("on", 60);
  const auto& fit = on["crease_fit"];
  CHECK(fit["corners"]["accepted"].get<long long>() + fit["corners"]["bisected"].get<long long>() > 0);
  CHECK(fit["creases"]["accepted"].get<long long>() > 0);
  CHECK(off["crease_fit"]["creases"]["accepted"].get<long long>() == 0);
  // Measured at l = 5% without the boundary flips (pinned off above): Hausdorff 3.6 -> 2.0% of the
  // diagonal, T -> M mean 0.19 -> 0.05%. With them (session 34) the Hausdorff distance stays at
  // 2.71 -> 2.79% (not looked into yet).
  const auto& d_off = off["distance_percent_of_diagonal"];
  const auto& d_on = on["distance_percent_of_diagonal"];
  CHECK(d_on["hausdorff"].get<double>() < 0.8 * d_off["hausdorff"].get<double>());
  CHECK(d_on["target_to_mesh_mean"].get<double>() < 0.5 * d_off["target_to_mesh_mean"].get<double>());
  // Bought with quality only down to the floors.
  CHECK(on["scaled_jacobian"]["min"].get<double>() >= 0.2);
  CHECK(on["min_dihedral_deg"].get<double>() >= 15.0);

  // The advance's snap onto reflex creases is off by default; on, chamfer's three reflex lines (34 l
  // each at l = 2%) take the vertices T holds back there (measured: 41 snaps, converged).
  for (const auto* summary : {&off, &on})
    CHECK((*summary)["reflex_snaps"]["accepted"].get<long long>() + (*summary)["reflex_snaps"]["bisected"].get<long long>() == 0);
  const auto snapped = run("snap", 60, "--set advance.reflex_snap_after_stalled=2");
  CHECK(snapped["reflex_snaps"]["accepted"].get<long long>() + snapped["reflex_snaps"]["bisected"].get<long long>() > 0);
  CHECK(snapped["converged"].get<bool>());
  CHECK(snapped["scaled_jacobian"]["min"].get<double>() >= 0.2);
  CHECK(snapped["min_dihedral_deg"].get<double>() >= 15.0);
}

TEST_CASE("a run whose front stalls away from T says so and exits 3 with a valid mesh", "[mesh]") {
  // The bundled blob at l = 10%: a few front vertices stop short of T (blocked for good; see README).
  // Either the run converges, or it must report the stall honestly rather than claim convergence.
  test::TempDir dir;
  const std::string out = dir.file("blob.mesh");
  const int code = test::run_advol("mesh '" + test::source_path("data/blob.obj") + "' -o '" + out + "' --config '" +
                                   test::source_path("configs/default.json") +
                                   "' --set target_edge_length=0.1 --set limits.timeout_seconds=300 --quiet",
                                   dir.file("log.txt"));
  REQUIRE((code == 0 || code == 3));
  check_output_mesh(out);
  const auto summary = read_json(dir.file("blob.summary.json"));
  CHECK(summary["converged"].get<bool>() == (code == 0));
  if (code == 3) CHECK(summary["stop_reason"].get<std::string>().rfind("stalled", 0) == 0);
  CHECK(summary["inverted_tets"].get<int>() == 0);
  CHECK(summary["fill_fraction"].get<double>() > 0.8);
  CHECK(summary["distance_percent_of_diagonal"]["mesh_to_target_mean"].get<double>() < 3.0);
}

TEST_CASE("a mesh that shrank to a speck on T is reported stalled, not converged", "[mesh]") {
  // The thesis's Laplacian smoother with bisection alone shrinks bone's front at l = 4% to a speck
  // (1e-8 of T's volume) whose every vertex and face then sits near T: session 24's smoothers sweep
  // counted it converged. No retries: each would shrink the same way. The sweep's coarse loop (lengths
  // kept below 2 l, session 23's) is pinned: where a front shrinks depends chaotically on everything.
  test::TempDir dir;
  const std::string out = dir.file("bone.mesh");
  const int code = test::run_advol("mesh '" + test::mesh_path("bone.obj") + "' -o '" + out + "' --config '" +
                                   test::source_path("configs/default.json") +
                                   "' --set target_edge_length=0.04 --set 'smoother={\"name\":\"laplacian\"}'"
                                   " --set 'refinement={\"name\":\"longest_edge\"}' --set 'retry_on_stall=[]'"
                                   " --set advance.coarse_lengths_scaled=false"
                                   " --set limits.timeout_seconds=300 --quiet",
                                   dir.file("log.txt"));
  REQUIRE(code == 3);
  check_output_mesh(out);
  const auto summary = read_json(dir.file("bone.summary.json"));
  CHECK_FALSE(summary["converged"].get<bool>());
  CHECK(summary["fill_fraction"].get<double>() < 0.5);
  CHECK(summary["stop_reason"].get<std::string>().rfind("stalled: M fills only", 0) == 0);
}

TEST_CASE("the thickness sizing lets the front into the ant's legs, which a uniform length closes over", "[mesh][sizing]") {
  // At l = 6% the legs are thinner than 2 l: uniform, the front caps them and stalls with under a
  // fifth of the volume filled (measured 17%); with local lengths of thickness / 2 it fills them.
  test::TempDir dir;
  double fill[2] = {0, 0};
  bool timed_out[2] = {false, false};
  const char* sizing[2] = {"uniform", "thickness"};
  for (int k = 0; k < 2; ++k) {
    const std::string out = dir.file(std::string(sizing[k]) + ".mesh");
    const int code = test::run_advol("mesh '" + test::mesh_path("ant.obj") + "' -o '" + out + "' --config '" +
                                     test::source_path("configs/default.json") +
                                     "' --set target_edge_length=0.06 --set 'sizing={\"name\": \"" + sizing[k] +
                                     "\"}' --set limits.timeout_seconds=600 --quiet",
                                     dir.file(std::string(sizing[k]) + ".txt"));
    REQUIRE((code == 0 || code == 3));
    check_output_mesh(out);
    const auto summary = read_json(dir.file(std::string(sizing[k]) + ".summary.json"));
    CHECK(summary["inverted_tets"].get<int>() == 0);
    fill[k] = summary["fill_fraction"].get<double>();
    timed_out[k] = summary["stop_reason"].get<std::string>() == "timeout";
    CHECK(read_json(dir.file(std::string(sizing[k]) + ".config.json"))["sizing"]["name"] == sizing[k]);
  }
  CHECK(fill[0] < 0.5);
  REQUIRE_FALSE(timed_out[0]);
  if (!timed_out[1]) {
    CHECK(fill[1] > 0.85);
  } else {
    // A sanitizer build on a slow machine can hit the time limit (measured: 58% filled after 600 s
    // under ASan); cut short, the thickness run must still have filled far more than the uniform one.
    WARN("the thickness run hit its time limit at " << fill[1] << " filled");
    CHECK(fill[1] > 2 * fill[0]);
  }
}

TEST_CASE("coarse to fine advances at twice l, then refines M to l and finishes the advance at l", "[mesh]") {
  test::TempDir dir;
  const std::string out = dir.file("sphere.mesh");
  const double l_fraction = 0.06;
  const int code = test::run_advol("mesh '" + test::mesh_path("sphere.obj") + "' -o '" + out + "' --config '" +
                                   test::source_path("configs/default.json") + "' --set target_edge_length=" +
                                   std::to_string(l_fraction) +
                                   " --set advance.coarse_factor=2 --set limits.timeout_seconds=300 --quiet",
                                   dir.file("log.txt"));
  REQUIRE(code == 0);
  check_output_mesh(out);
  const auto summary = read_json(dir.file("sphere.summary.json"));
  CHECK(summary["scaled_jacobian"]["min"].get<double>() >= 0.2);
  CHECK(summary["min_dihedral_deg"].get<double>() >= 15.0);
  CHECK(read_json(dir.file("sphere.config.json"))["advance"]["coarse_factor"].get<double>() == 2.0);
  // The loop's tet counts: coarse rows, then one jump by the refinement to l, then fine rows to the end.
  CHECK(subdivision_jumps(dir.file("sphere.metrics.jsonl")) == 1);
  // The output's edges are at l, not at the loop's 2 l.
  const TetMesh m = read_tet_mesh(out);
  std::vector<double> lengths;
  for (const auto& t : m.tets)
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) lengths.push_back((m.positions[t[a]] - m.positions[t[b]]).norm());
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  const double l = l_fraction * summary["target"]["diagonal"].get<double>();
  CHECK(lengths[lengths.size() / 2] > 0.75 * l);
  CHECK(lengths[lengths.size() / 2] < 1.25 * l);
}

TEST_CASE("coarse to fine from four times l goes on at twice l before l, where T is thick at twice l", "[mesh]") {
  // coarse_factor 4 on the sphere at l = 6%: nothing of it is thin at 2 l, so the loop starts at
  // 4 l, and each switch subdivides once: two jumps by about 8 in the loop's tet counts.
  test::TempDir dir;
  const std::string out = dir.file("sphere.mesh");
  const int code = test::run_advol("mesh '" + test::mesh_path("sphere.obj") + "' -o '" + out +
                                   "' --set target_edge_length=0.06 --set advance.coarse_factor=4"
                                   " --set limits.timeout_seconds=300 --quiet",
                                   dir.file("log.txt"));
  REQUIRE(code == 0);
  check_output_mesh(out);
  const auto summary = read_json(dir.file("sphere.summary.json"));
  CHECK(summary["coarse_factor"].get<double>() == 4.0);
  CHECK(summary["scaled_jacobian"]["min"].get<double>() >= 0.2);
  CHECK(summary["min_dihedral_deg"].get<double>() >= 15.0);
  CHECK(subdivision_jumps(dir.file("sphere.metrics.jsonl")) == 2);
}

TEST_CASE("coarse to fine on foot: lengths scaled from l subdivide onto l, absolute ones only past the gate", "[mesh]") {
  // At l = 2%, foot's toes are thinner than 4 l though nowhere thinner than 2 l. With the default's
  // coarse lengths (twice those at l everywhere) the coarse sizing refines no more of T than the fine
  // one, and the switch subdivides; with the fine lengths kept below 2 l (session 23's coarse loop)
  // the coarse sizing refines about 12% of T, past a 2% gate, and the switch only refines.
  // One iteration is enough to read the verdicts.
  auto summary_of = [](const std::string& settings) {
    test::TempDir dir;
    const int code = test::run_advol("mesh '" + test::mesh_path("foot.obj") + "' -o '" + dir.file("m.mesh") +
                                     "' --set limits.max_iterations=1 --set 'retry_on_stall=[]' --quiet " + settings,
                                     dir.file("log.txt"));
    REQUIRE((code == 0 || code == 3));
    return read_json(dir.file("m.summary.json"));
  };
  const auto scaled = summary_of("--set advance.coarse_factor=2");
  CHECK(scaled["coarse_to_fine"].get<bool>());
  CHECK(scaled["coarse_factor"].get<double>() == 2.0);
  // From 4 l (the default): the toes are thinner than 4 l, so the sizing for 2 l refines about 12%
  // of T: under the default's 25% the loop starts at 4 l, over a 10% gate at 2 l.
  CHECK(summary_of("")["coarse_factor"].get<double>() == 4.0);
  CHECK(summary_of("--set advance.coarse_start_max_thin_fraction=0.1")["coarse_factor"].get<double>() == 2.0);
  CHECK(scaled["coarse_thin_volume_fraction"].get<double>() <= scaled["thin_volume_fraction"].get<double>() + 0.02);
  CHECK(scaled["coarse_subdivision"].get<bool>());
  const auto absolute = summary_of("--set advance.coarse_factor=2 --set advance.coarse_lengths_scaled=false"
                                   " --set advance.coarse_subdivision_max_thin_fraction=0.02");
  CHECK(absolute["coarse_to_fine"].get<bool>());
  CHECK(absolute["coarse_thin_volume_fraction"].get<double>() > 0.02);
  CHECK_FALSE(absolute["coarse_subdivision"].get<bool>());
}

TEST_CASE("the thesis pipeline (configs/thesis.json) converges on the sphere", "[mesh]") {
  // Issue 3's acceptance run is at the thesis's l = 2% (18 s in Release); l = 4% takes the same
  // path (laplacian, thesis_red on the active front, 0.99 x distance) in a few seconds.
  test::TempDir dir;
  const std::string out = dir.file("sphere.mesh");
  const int code = test::run_advol("mesh '" + test::mesh_path("sphere.obj") + "' -o '" + out + "' --config '" +
                                   test::source_path("configs/thesis.json") +
                                   "' --set target_edge_length=0.04 --set limits.timeout_seconds=600 --quiet",
                                   dir.file("log.txt"));
  REQUIRE(code == 0);
  check_output_mesh(out);
  const auto summary = read_json(dir.file("sphere.summary.json"));
  CHECK(summary["converged"].get<bool>());
  CHECK(summary["distance_percent_of_diagonal"]["hausdorff"].get<double>() <= 1.0);
  const auto resolved = read_json(dir.file("sphere.config.json"));
  CHECK(resolved["refinement"]["name"] == "thesis_red");
  CHECK(resolved["refinement"]["scope"] == "active_front");
  CHECK(resolved["smoother"]["name"] == "laplacian");
}

TEST_CASE("a run stopped by its iteration cap still writes a valid mesh and exits 3", "[mesh]") {
  test::TempDir dir;
  const std::string out = dir.file("sphere.vtu");
  const int code = test::run_advol("mesh '" + test::mesh_path("sphere.obj") + "' -o '" + out + "' --config '" +
                                   test::source_path("configs/thesis.json") +
                                   "' --set target_edge_length=0.1 --set limits.max_iterations=1 --quiet",
                                   dir.file("log.txt"));
  CHECK(code == 3);
  check_output_mesh(out);
  CHECK_FALSE(read_json(dir.file("sphere.summary.json"))["converged"].get<bool>());
}

TEST_CASE("advol mesh without --config runs configs/default.json", "[mesh]") {
  // The built-in config is the file as it was at build time: both runs resolve to the same config.
  test::TempDir dir;
  const std::string sphere = "'" + test::mesh_path("sphere.obj") + "'";
  const std::string caps = " --set target_edge_length=0.1 --set limits.max_iterations=2 --quiet";
  test::run_advol("mesh " + sphere + " -o '" + dir.file("builtin.mesh") + "'" + caps, dir.file("a.txt"));
  test::run_advol("mesh " + sphere + " -o '" + dir.file("file.mesh") + "' --config '" +
                      test::source_path("configs/default.json") + "'" + caps,
                  dir.file("b.txt"));
  const auto builtin = read_json(dir.file("builtin.config.json"));
  CHECK(builtin == read_json(dir.file("file.config.json")));
  CHECK(builtin["smoother"]["name"] == "quality");
}

TEST_CASE("bad configs and bad surfaces are refused before anything is written", "[mesh]") {
  test::TempDir dir;
  const std::string out = dir.file("x.mesh");
  const std::string sphere = "'" + test::mesh_path("sphere.obj") + "'";
  CHECK(test::run_advol("mesh " + sphere + " -o '" + out + "' --set smoother.name=nope", dir.file("a.txt")) == 2);
  CHECK(test::run_advol("mesh " + sphere + " -o '" + out + "' --set advance.speed=1", dir.file("b.txt")) == 2);
  CHECK(test::run_advol("mesh " + sphere + " -o '" + out + "' --set target_edge_length=-1", dir.file("c.txt")) == 2);
  CHECK(test::run_advol("mesh '" + test::mesh_path("bad_torus_genus1.obj") + "' -o '" + out + "'", dir.file("d.txt")) == 2);
  CHECK(test::run_advol("mesh " + sphere + " -o '" + dir.file("x.stl") + "'", dir.file("e.txt")) == 2);
  CHECK_FALSE(std::filesystem::exists(out));
  std::ifstream log(dir.file("d.txt"));
  std::string line;
  std::getline(log, line);
  CHECK(line.find("genus 1") != std::string::npos);
}
