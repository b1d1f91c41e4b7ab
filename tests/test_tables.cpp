// advol table: the published thesis values against the thesis text, and the thesis / compare tables
// built from a hand-written results folder (values chosen here, so every figure is known).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/io/input_error.h"
#include "experiments/sweep/run_record.h"
#include "experiments/tables/compare_table.h"
#include "experiments/tables/published_values.h"
#include "experiments/tables/results_reader.h"
#include "experiments/tables/text_table.h"
#include "experiments/tables/thesis_tables.h"
#include "test_support.h"

using namespace advol;
namespace fs = std::filesystem;

namespace {

void write_json(const fs::path& path, const nlohmann::json& j) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << j.dump(2);
}

nlohmann::json summary(int iterations, double seconds, double sj_min, double sj_mean, double hausdorff,
                       const std::string& stop = "converged") {
  return {{"iterations", iterations}, {"seconds", seconds}, {"stop_reason", stop}, {"converged", stop == "converged"},
          {"scaled_jacobian", {{"min", sj_min}, {"mean", sj_mean}, {"max", 0.9}}},
          {"min_dihedral_deg", 10.0 * sj_min},
          {"target", {{"diagonal", 1.0}}},
          {"distance_percent_of_diagonal",
           {{"hausdorff", hausdorff}, {"mesh_to_target_mean", hausdorff / 4}, {"mesh_to_target_max", hausdorff / 2}}}};
}

// A results folder with four cells: sphere and duck under two strategy combinations, one of them
// failed and one never started.
std::string make_results(const test::TempDir& dir) {
  const fs::path root = dir.path() / "results";
  struct Cell { std::string model, smoother, status; nlohmann::json summary; };
  const std::vector<Cell> cells = {
      {"sphere", "laplacian", "converged", summary(40, 12.5, 0.02, 0.41, 0.3)},
      {"duck", "laplacian", "not_converged", summary(1000, 30.0, 0.04, 0.45, 0.5, "iteration cap")},
      {"sphere", "quality", "converged", summary(35, 20.0, 0.10, 0.60, 0.2)},
      {"duck", "quality", "failed", nullptr},
  };
  nlohmann::json list = nlohmann::json::array();
  for (size_t i = 0; i < cells.size(); ++i) {
    const auto& c = cells[i];
    const std::string folder = "cells/" + c.model + "-" + std::to_string(i);
    list.push_back({{"id", std::to_string(i)}, {"model", "../meshes/" + c.model + ".obj"},
                    {"model_path", "/nowhere/" + c.model + ".obj"}, {"folder", folder},
                    {"overrides", {{"smoother.name", c.smoother}}}});
    nlohmann::json run = {{"status", c.status}, {"exit_code", c.status == "failed" ? 2 : 0}};
    write_json(root / folder / "run.json", run);
    if (!c.summary.is_null()) write_json(root / folder / "summary.json", c.summary);
  }
  list.push_back({{"id", "4"}, {"model", "bone.obj"}, {"folder", "cells/bone-4"}, {"overrides", {{"smoother.name", "quality"}}}});
  write_json(root / "sweep.json", {{"cells", list}});
  return root.string();
}

const std::vector<std::string>* find_row(const TextTable& t, const std::string& first) {
  for (const auto& r : t.rows)
    if (!r.empty() && r[0] == first) return &r;
  return nullptr;
}

}  // namespace

TEST_CASE("published thesis values match the thesis text, Tables 4.1-4.3", "[sweep][tables]") {
  const PublishedTables published = load_published_tables(default_published_tables_path());
  CHECK(published.models.size() == 15);
  const std::string thesis_path = test::shared_data() + "/../thesis/advancing-volumes-thesis.txt";
  std::ifstream in(thesis_path);
  if (!in) {
    WARN("thesis text not found at " << thesis_path << ": cross-check skipped");
    return;
  }
  // Re-read the three tables from the text independently of the JSON transcription.
  const std::regex t41(R"(^(\w+)\t(\d+)\t([0-9.]+)s\s*$)");
  const std::string number = R"((?:\$(\d+) \\times 10\^\{(-?\d+)\}\$|([0-9.]+)))";
  const std::regex t4x("^(\\w+)\\t" + number + "\\t" + number + "\\t" + number + "\\s*$");
  auto value = [](const std::smatch& m, int first) {
    return m[first].matched ? std::stod(m[first].str()) * std::pow(10.0, std::stod(m[first + 1].str()))
                            : std::stod(m[first + 2].str());
  };
  std::string line;
  int rows41 = 0, rows42 = 0, rows43 = 0, table = 1;
  while (std::getline(in, line)) {
    if (line.find("**Table 4.1:**") != std::string::npos) table = 2;
    if (line.find("**Table 4.2:**") != std::string::npos) table = 3;
    if (line.find("**Table 4.3:**") != std::string::npos) break;
    std::smatch m;
    if (table == 1 && std::regex_match(line, m, t41)) {
      const std::string name = m[1] == "cubespiques" ? "cubespikes" : m[1].str();
      const PublishedRow* row = published.find(name);
      INFO(name);
      REQUIRE(row);
      CHECK(*row->iterations == std::stod(m[2].str()));
      CHECK(*row->seconds == Approx(std::stod(m[3].str())));
      ++rows41;
    } else if (table >= 2 && std::regex_match(line, m, t4x)) {
      const PublishedRow* row = published.find(m[1].str());
      INFO(m[1].str());
      REQUIRE(row);
      const double a = value(m, 2), b = value(m, 5), c = value(m, 8);
      if (table == 2) {
        CHECK(*row->sj_mean == Approx(a));
        CHECK(*row->sj_min == Approx(b).epsilon(1e-12));
        CHECK(*row->sj_max == Approx(c));
        ++rows42;
      } else {
        CHECK(*row->distance_mean == Approx(a));
        CHECK(*row->distance_min == Approx(b).margin(1e-12));
        CHECK(*row->distance_max == Approx(c));
        ++rows43;
      }
    }
  }
  CHECK(rows41 == 15);
  CHECK(rows42 == 15);
  CHECK(rows43 == 15);
}

TEST_CASE("thesis tables from run folders: measured beside published, status, units", "[sweep][tables]") {
  test::TempDir dir;
  const SweepResults results = read_results(make_results(dir));
  REQUIRE(results.cells.size() == 5);
  const PublishedTables published = load_published_tables(default_published_tables_path());
  ThesisTableOptions options;
  options.compute_min_distance = false;
  const auto tables = thesis_tables(results, published, options);
  REQUIRE(tables.size() == 3);

  // Two cells per model: rows are labelled with the strategy.
  const auto* sphere = find_row(tables[0], "sphere [smoother.name=laplacian]");
  REQUIRE(sphere);
  CHECK(*sphere == std::vector<std::string>{"sphere [smoother.name=laplacian]", "converged", "40", "44", "12.50", "110.30"});
  const auto* duck = find_row(tables[0], "duck [smoother.name=laplacian]");
  REQUIRE(duck);
  CHECK((*duck)[1] == "stopped: iteration cap");
  CHECK((*duck)[3] == "92");
  const auto* failed = find_row(tables[0], "duck [smoother.name=quality]");
  REQUIRE(failed);
  CHECK((*failed)[1] == "failed (exit 2)");
  CHECK((*failed)[2] == "-");
  const auto* bone = find_row(tables[0], "bone");  // one cell only: no strategy label
  REQUIRE(bone);
  CHECK((*bone)[1] == "not run");
  CHECK((*bone)[3] == "241");

  const auto* sj = find_row(tables[1], "sphere [smoother.name=quality]");
  REQUIRE(sj);
  CHECK(*sj == std::vector<std::string>{"sphere [smoother.name=quality]", "0.60", "0.30", "0.1", "2e-18", "0.90", "0.97"});
  // Distances: ours in % of the diagonal, the thesis's fractions x100 (sphere: 2e-3 -> 0.2 %).
  const auto* dist = find_row(tables[2], "sphere [smoother.name=laplacian]");
  REQUIRE(dist);
  CHECK(*dist == std::vector<std::string>{"sphere [smoother.name=laplacian]", "0.075", "0.2", "-", "0.2", "0.15", "0.3", "0.3"});

  const std::string md = to_markdown(tables);
  CHECK(md.find("### Table 4.1") != std::string::npos);
  CHECK(md.find("|---|---|---:|") != std::string::npos);  // model and status left, numbers right
  const std::string csv = to_csv(merge_columns(tables, 1));
  std::istringstream lines(csv);
  std::string header;
  std::getline(lines, header);
  CHECK(header.rfind("model,status,iterations,iterations (thesis),time (s),\"time (s, thesis)\",mean SJ", 0) == 0);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 6);  // header + 5 cells
}

TEST_CASE("compare table: one row per strategy combination", "[sweep][tables]") {
  test::TempDir dir;
  const TextTable t = compare_table(read_results(make_results(dir)));
  REQUIRE(t.rows.size() == 2);
  // laplacian: sphere converged (min SJ 0.02, 12.5 s) and duck stopped (0.04, 30 s).
  CHECK(t.rows[0] == std::vector<std::string>{"smoother.name=laplacian", "2", "2", "1", "50", "0.02", "0.03", "0.430",
                                              "0.2", "0.5", "0.4", "21.25"});
  // quality: sphere converged; duck failed and bone never ran count as cells without a result.
  CHECK(t.rows[1] == std::vector<std::string>{"smoother.name=quality", "3", "1", "1", "33", "0.1", "0.1", "0.600",
                                              "1", "0.2", "0.2", "20.00"});
}

TEST_CASE("table input errors and CSV quoting", "[sweep][tables]") {
  test::TempDir dir;
  CHECK_THROWS_AS(read_results(dir.path().string()), InputError);
  std::ofstream(dir.file("bad.json")) << "{\"models\": {\"x\": {\"iterations\": \"many\"}}}";
  CHECK_THROWS_AS(load_published_tables(dir.file("bad.json")), InputError);
  CHECK(test::run_advol("table '" + dir.path().string() + "' --kind thesis", dir.file("log.txt")) == 2);
  CHECK(test::run_advol("table '" + make_results(dir) + "' --kind nonsense", dir.file("log.txt")) == 2);
  TextTable t{"", {"a", "b"}, {{"x,y", "say \"hi\""}}, {}};
  CHECK(to_csv(t) == "a,b\n\"x,y\",\"say \"\"hi\"\"\"\n");
}
