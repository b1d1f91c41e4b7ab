// Retrying a stalled run (MeshConfig::retry_on_stall) or one under the floors (retry_under_floors):
// the patched configs, which attempt is kept, and end-to-end runs whose first attempt stalls or
// converges under the floors.
#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/io/tet_mesh_reader.h"
#include "experiments/config/default_config.h"
#include "experiments/config/mesh_config.h"
#include "experiments/run/retry_policy.h"
#include "test_support.h"

using namespace advol;

TEST_CASE("a retry's patch merges into the config, and a patch naming another strategy replaces its section", "[config]") {
  const MeshConfig base = parse_mesh_config(nlohmann::json::parse(R"({
    "start_shape": {"name": "icosphere", "level": 2},
    "advance": {"freeze_after_stalled_iterations": 5, "speed_factor": 0.4},
    "retry_on_stall": [{"advance": {"toward_target_after_stalled": 2}},
                       {"start_shape": {"name": "single_tet", "scale": 0.5}}]})"));
  REQUIRE(base.retry_on_stall.size() == 2);
  const MeshConfig toward = patched_mesh_config(base, base.retry_on_stall[0]);
  CHECK(toward.toward_target_after_stalled == 2);
  CHECK(toward.speed_factor == 0.4);  // the rest of the section stays
  CHECK(toward.start_shape["name"] == "icosphere");
  CHECK(toward.retry_on_stall.empty());  // a retry does not retry again
  const MeshConfig single = patched_mesh_config(base, base.retry_on_stall[1]);
  CHECK(single.start_shape == nlohmann::json({{"name", "single_tet"}, {"scale", 0.5}}));  // no icosphere "level"
  CHECK(single.toward_target_after_stalled == 0);
  // The resolved config keeps the patches, so the written config reruns the same retries.
  CHECK(parse_mesh_config(base.resolved()).retry_on_stall == base.retry_on_stall);
  // The default config's retries parse against it.
  const MeshConfig defaults = parse_mesh_config(default_mesh_config_json());
  REQUIRE(defaults.retry_on_stall.size() == 6);
  CHECK(defaults.coarse_factor == 4.0);
  CHECK(defaults.retry_under_floors);
  CHECK_FALSE(base.retry_under_floors);  // off where a config leaves it out
  // A stalled run is retried from 2 l, then from 2 l with absolute coarse lengths, then at l alone.
  const MeshConfig from_two = patched_mesh_config(defaults, defaults.retry_on_stall[0]);
  CHECK(from_two.coarse_factor == 2.0);
  CHECK(from_two.coarse_lengths_scaled);
  const MeshConfig absolute = patched_mesh_config(defaults, defaults.retry_on_stall[1]);
  CHECK(absolute.coarse_factor == 2.0);
  CHECK(defaults.coarse_lengths_scaled);
  CHECK_FALSE(absolute.coarse_lengths_scaled);
  for (size_t k = 2; k < defaults.retry_on_stall.size(); ++k)
    CHECK(patched_mesh_config(defaults, defaults.retry_on_stall[k]).coarse_factor == 1.0);
}

TEST_CASE("a converged attempt is kept over a stalled one, and of stalled ones the one with less left away from T", "[config]") {
  AdvanceResult stalled_far, stalled_near, converged, capped;
  stalled_far.left_away_from_target = 4;
  stalled_far.faces_away_from_target = 9;
  stalled_near.faces_away_from_target = 2;
  converged.converged = true;
  capped.stop_reason = "iteration cap";
  CHECK(is_stalled(stalled_far));
  CHECK(is_stalled(stalled_near));
  CHECK_FALSE(is_stalled(converged));
  CHECK_FALSE(is_stalled(capped));  // a limit is not retried: the retry would meet it again
  CHECK(better_attempt(converged, stalled_near));
  CHECK_FALSE(better_attempt(stalled_near, converged));
  CHECK(better_attempt(stalled_near, stalled_far));
  CHECK_FALSE(better_attempt(stalled_far, stalled_near));
  CHECK_FALSE(better_attempt(stalled_near, stalled_near));  // a tie keeps the earlier attempt
  CHECK_FALSE(better_attempt(converged, converged));
}

TEST_CASE("a converged attempt under the floors is retried, and of converged ones the one least under them is kept", "[config]") {
  AdvanceResult converged, stalled;
  converged.converged = true;
  stalled.left_away_from_target = 1;
  const QualityFloors floors{0.2, 15.0};
  const WorstTet fine{0.25, 18.0}, flat{0.15, 18.0}, flatter{0.1, 12.0}, sharp{0.25, 14.0};
  CHECK(floor_shortfall(fine, floors) == 0);
  CHECK(floor_shortfall(flat, floors) == Approx(0.25));
  CHECK(floor_shortfall(flatter, floors) == Approx(0.5 + 0.2));
  CHECK_FALSE(needs_retry(converged, fine, floors));
  CHECK(needs_retry(converged, flat, floors));
  CHECK(needs_retry(converged, sharp, floors));
  CHECK_FALSE(needs_retry(converged, flatter, QualityFloors{}));  // no floors: converged is enough
  CHECK(needs_retry(stalled, fine, floors));
  CHECK(better_attempt(converged, fine, converged, flat, floors));
  CHECK(better_attempt(converged, flat, converged, flatter, floors));
  CHECK_FALSE(better_attempt(converged, flatter, converged, flat, floors));
  CHECK_FALSE(better_attempt(converged, flat, converged, flat, floors));  // a tie keeps the earlier attempt
  CHECK(better_attempt(converged, flatter, stalled, fine, floors));       // converged still beats stalled
  CHECK_FALSE(better_attempt(stalled, fine, converged, flatter, floors));
}

TEST_CASE("a run whose first attempt stalls runs its retries and keeps the best, recorded in summary and metrics", "[mesh]") {
  // angel1 at l = 4% with pits left open (advance.ear_fill_pits false; with them filled it converges
  // at once since session 30) and without the boundary flips (with them it converges at once since
  // session 34): the first attempt stalls on this build (4 vertices away from T).
  test::TempDir dir;
  const std::string out = dir.file("angel1.mesh");
  const int code = test::run_advol("mesh '" + test::mesh_path("thesis_extra/angel1.obj") + "' -o '" + out +
                                   "' --set target_edge_length=0.04 --set advance.ear_fill_pits=false"
                                   " --set advance.boundary_flip_angle=0 --quiet",
                                   dir.file("log.txt"));
  REQUIRE((code == 0 || code == 3));
  std::ifstream summary_file(dir.file("angel1.summary.json"));
  const nlohmann::json summary = nlohmann::json::parse(summary_file);
  const nlohmann::json& attempts = summary["attempts"];
  REQUIRE(attempts.size() >= 1);
  CHECK(attempts[0]["patch"] == nlohmann::json::object());
  const int kept = summary["kept_attempt"].get<int>();
  REQUIRE(kept < static_cast<int>(attempts.size()));
  CHECK(summary["converged"] == attempts[kept]["converged"]);
  CHECK(summary["stop_reason"] == attempts[kept]["stop_reason"]);
  CHECK(summary["iterations"] == attempts[kept]["iterations"]);
  CHECK((code == 0) == summary["converged"].get<bool>());
  // Attempts stop at the first that converges with its worst tet above the floors, and only a
  // stalled attempt or one under them is followed by another.
  for (size_t k = 0; k + 1 < attempts.size(); ++k) {
    const bool under_floors = attempts[k]["min_scaled_jacobian"].get<double>() < 0.2 ||
                              attempts[k]["min_dihedral_deg"].get<double>() < 15;
    CHECK((attempts[k]["stop_reason"].get<std::string>().rfind("stalled", 0) == 0 ||
           (attempts[k]["converged"].get<bool>() && under_floors)));
  }
  // Each attempt's rows are in the metrics: a retry's carry its number.
  std::ifstream metrics(dir.file("angel1.metrics.jsonl"));
  std::vector<int> rows(attempts.size(), 0);
  for (std::string line; std::getline(metrics, line);) {
    const nlohmann::json row = nlohmann::json::parse(line);
    const int attempt = row.value("attempt", 0);
    REQUIRE(attempt < static_cast<int>(rows.size()));
    ++rows[attempt];
  }
  for (size_t k = 0; k < attempts.size(); ++k) CHECK(rows[k] == attempts[k]["iterations"].get<int>());
  CHECK(read_tet_mesh(out).check_invariants().ok);
  WARN("angel1 at 4%: " << attempts.size() << " attempts, kept " << kept << ": " << summary["stop_reason"]);
  CHECK(attempts.size() >= 2);  // the first attempt stalled (see above), so at least one retry ran
}

namespace {

// A first attempt that stalls on any model in a fraction of a second: vertices move 0.1% of their
// distance per iteration, so none makes 1% progress, and each freezes after one such iteration; no
// end-of-run step tries to pull them onto T. `restore` puts the default's values back.
const std::string kStallAtOnce =
    " --set advance.speed_factor=0.001 --set advance.freeze_after_stalled_iterations=1"
    " --set advance.frozen_pull_min_sj=0 --set advance.relax_worst_tets=false --set advance.final_quality_passes=0";
const std::string kRestore =
    R"("speed_factor": 0.5, "freeze_after_stalled_iterations": 5, "frozen_pull_min_sj": 0.2,)"
    R"( "relax_worst_tets": true, "final_quality_passes": 10)";

nlohmann::json read_summary(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST_CASE("a retry that patches the coarse loop's options runs with the coarse sizing they name", "[mesh]") {
  // Duck at l = 6% runs coarse to fine. Absolute coarse lengths as the retry's patch must give the
  // mesh a first attempt with them gives, byte for byte: the coarse sizing is the patched one, not
  // the first attempt's scaled one.
  test::TempDir dir;
  const std::string model = "'" + test::mesh_path("duck.obj") + "' --set target_edge_length=0.06 --quiet";
  const std::string direct = dir.file("direct.mesh"), retried = dir.file("retried.mesh");
  REQUIRE(test::run_advol("mesh " + model + " -o '" + direct + "' --set advance.coarse_lengths_scaled=false",
                          dir.file("direct.log")) == 0);
  const std::string patch = R"([{"advance": {)" + kRestore + R"(, "coarse_lengths_scaled": false}}])";
  REQUIRE(test::run_advol("mesh " + model + " -o '" + retried + "'" + kStallAtOnce + " --set 'retry_on_stall=" + patch + "'",
                          dir.file("retried.log")) == 0);
  const nlohmann::json summary = read_summary(dir.file("retried.summary.json"));
  REQUIRE(summary["attempts"].size() == 2);
  CHECK_FALSE(summary["attempts"][0]["converged"].get<bool>());
  CHECK(summary["attempts"][1]["coarse_to_fine"].get<bool>());
  CHECK(summary["kept_attempt"] == 1);
  CHECK(summary["coarse_to_fine"].get<bool>());  // the kept attempt's
  CHECK(summary["coarse_thin_volume_fraction"] == read_summary(dir.file("direct.summary.json"))["coarse_thin_volume_fraction"]);
  CHECK(test::slurp(retried) == test::slurp(direct));
}

TEST_CASE("a retry whose patch changes only coarse-loop options is skipped where the loop ran at l alone", "[mesh]") {
  // advance.coarse_factor 1: the patched attempt would run the first one again, step for step.
  test::TempDir dir;
  const std::string out = dir.file("duck.mesh");
  const std::string patches = R"([{"advance": {"coarse_lengths_scaled": false, "coarse_subdivision": false}},)"
                              R"( {"advance": {)" + kRestore + "}}]";
  const int code = test::run_advol("mesh '" + test::mesh_path("duck.obj") + "' -o '" + out +
                                       "' --set target_edge_length=0.06 --set advance.coarse_factor=1 --quiet" +
                                       kStallAtOnce + " --set 'retry_on_stall=" + patches + "'",
                                   dir.file("log.txt"));
  REQUIRE((code == 0 || code == 3));
  const nlohmann::json summary = read_summary(dir.file("duck.summary.json"));
  REQUIRE(summary["attempts"].size() == 2);  // the first patch skipped, the second run
  CHECK(summary["attempts"][1]["patch"]["advance"]["speed_factor"] == 0.5);
  CHECK_FALSE(summary["coarse_to_fine"].get<bool>());
}

TEST_CASE("a run that converges under the floors is retried where retry_under_floors asks, and keeps the attempt least under them", "[mesh]") {
  // The sphere at l = 8% with a dihedral floor of 36 degrees, which the end stages cannot lift the
  // first attempt's worst tet to (it ends at about 31 on this build; the retry at l alone reaches
  // 36.0): the first attempt converges under it. One retry patch (at l alone).
  test::TempDir dir;
  auto run = [&](const std::string& name, const std::string& retry_under_floors) {
    const std::string out = dir.file(name + ".mesh");
    REQUIRE(test::run_advol("mesh '" + test::mesh_path("sphere.obj") + "' -o '" + out +
                                "' --set target_edge_length=0.08 --set advance.frozen_pull_min_dihedral=36"
                                " --set 'retry_on_stall=[{\"advance\": {\"coarse_factor\": 1}}]'"
                                " --set retry_under_floors=" + retry_under_floors + " --quiet",
                            dir.file(name + ".log")) == 0);
    return read_summary(dir.file(name + ".summary.json"));
  };
  const nlohmann::json once = run("once", "false");
  CHECK(once["attempts"].size() == 1);
  const nlohmann::json retried = run("retried", "true");
  const nlohmann::json& attempts = retried["attempts"];
  REQUIRE(attempts.size() == 2);
  auto timeless = [](nlohmann::json attempt) {
    attempt.erase("loop_seconds");
    return attempt;
  };
  CHECK(timeless(attempts[0]) == timeless(once["attempts"][0]));  // the same first attempt
  const QualityFloors floors{0.2, 36.0};
  auto worst_of = [](const nlohmann::json& a) {
    return WorstTet{a["min_scaled_jacobian"].get<double>(), a["min_dihedral_deg"].get<double>()};
  };
  CHECK(attempts[0]["converged"].get<bool>());
  CHECK(floor_shortfall(worst_of(attempts[0]), floors) > 0);
  CHECK(attempts[1]["converged"].get<bool>());
  const int kept = retried["kept_attempt"].get<int>();
  CHECK(kept == (floor_shortfall(worst_of(attempts[1]), floors) < floor_shortfall(worst_of(attempts[0]), floors) ? 1 : 0));
  // The summary describes the kept attempt's mesh.
  CHECK(retried["min_dihedral_deg"].get<double>() == attempts[kept]["min_dihedral_deg"].get<double>());
  CHECK(retried["scaled_jacobian"]["min"].get<double>() == attempts[kept]["min_scaled_jacobian"].get<double>());
  CHECK(retried["scaled_jacobian"]["mean"].get<double>() == attempts[kept]["mean_scaled_jacobian"].get<double>());
}
