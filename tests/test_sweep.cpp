// advol sweep / run-cell: expansion and stable ids, validation before anything runs, real runs that
// resume, a sweep killed mid-run, per-cell timeout and failure, and the GNU parallel / Slurm job list.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>
#include <utility>

#include "core/io/input_error.h"
#include "experiments/config/mesh_config.h"
#include "experiments/sweep/child_process.h"
#include "experiments/sweep/run_record.h"
#include "experiments/sweep/sweep_spec.h"
#include "strategies/registry.h"
#include "test_support.h"

using advol::test::slurp;

using namespace advol;
namespace fs = std::filesystem;

namespace {


void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

int count_lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

// A quick sweep: no refinement, a coarse distance field and a few iterations, so a cell takes ~2 s.
nlohmann::json quick_sweep(const std::vector<std::string>& models, int iterations = 3) {
  return {{"base", test::source_path("configs/thesis.json")},
          {"models", models},
          {"vary", {{"refinement.name", {"none"}}, {"distance_field.voxel_size", {0.02}},
                    {"limits.max_iterations", {iterations}}}},
          {"timeout_seconds", 120}};
}

std::string write_sweep(const test::TempDir& dir, const nlohmann::json& sweep, const std::string& name = "sweep.json") {
  const std::string path = dir.file(name);
  write_text(path, sweep.dump(2));
  return path;
}

std::string q(const std::string& s) { return "'" + s + "'"; }

// Every file of every cell folder, by relative path -> bytes.
std::map<std::string, std::string> folder_bytes(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = slurp(e.path().string());
  return out;
}

std::vector<std::string> cell_dirs(const std::string& results) {
  std::vector<std::string> out;
  if (!fs::is_directory(results + "/cells")) return out;
  for (const auto& e : fs::directory_iterator(results + "/cells")) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("sweep expansion: cartesian product, stable ids, only affected ids change", "[sweep]") {
  const std::string folder = test::shared_data() + "/meshes";
  nlohmann::json spec = {{"base", test::source_path("configs/thesis.json")},
                         {"models", {"sphere.obj", "duck.obj"}},
                         {"vary", {{"target_edge_length", {0.02, 0.04}}, {"smoother.relaxation", {0.5, 1.0}}}}};
  const Sweep a = expand_sweep(spec, folder, "test");
  REQUIRE(a.cells.size() == 8);  // 2 models x 2 x 2
  std::set<std::string> ids, folders;
  for (const auto& c : a.cells) {
    CHECK(c.id.size() == 12);
    CHECK(c.id.find_first_not_of("0123456789abcdef") == std::string::npos);
    CHECK(c.folder_name == model_stem(c.model) + "-" + c.id);
    CHECK(c.model_path == fs::path(folder + "/" + c.model).lexically_normal().string());
    CHECK(c.overrides.size() == 2);
    // The override really is in the resolved config.
    CHECK(c.config["target_edge_length"] == c.overrides["target_edge_length"]);
    CHECK(c.config["smoother"]["relaxation"] == c.overrides["smoother.relaxation"]);
    ids.insert(c.id);
    folders.insert(c.folder_name);
  }
  CHECK(ids.size() == 8);
  CHECK(folders.size() == 8);

  const Sweep again = expand_sweep(spec, folder, "test");
  for (size_t i = 0; i < a.cells.size(); ++i) CHECK(again.cells[i].id == a.cells[i].id);

  // Change one value: only the cells that used it get new ids.
  spec["vary"]["target_edge_length"] = {0.02, 0.05};
  const Sweep b = expand_sweep(spec, folder, "test");
  REQUIRE(b.cells.size() == 8);
  int changed = 0;
  for (size_t i = 0; i < b.cells.size(); ++i) {
    const bool uses_changed_value = a.cells[i].overrides["target_edge_length"] == 0.04;
    CHECK((b.cells[i].id != a.cells[i].id) == uses_changed_value);
    changed += b.cells[i].id != a.cells[i].id;
  }
  CHECK(changed == 4);

  // Leaving out options that are at their defaults does not change the resolved config, hence the ids
  // (configs/thesis.json spells these "advance" values out at MeshConfig's defaults).
  nlohmann::json implicit_defaults = spec;
  implicit_defaults["base"] = load_json_file(test::source_path("configs/thesis.json"));
  for (const char* key : {"max_bisections", "smoothing_after_advance", "smoothing_after_refine", "project_at_end"})
    REQUIRE(implicit_defaults["base"]["advance"].erase(key) == 1);
  const Sweep c = expand_sweep(implicit_defaults, folder, "test");
  for (size_t i = 0; i < b.cells.size(); ++i) CHECK(c.cells[i].id == b.cells[i].id);
}

TEST_CASE("sweep expansion: globs, exclusion, and ids independent of where the tree lives", "[sweep]") {
  const std::string folder = test::shared_data() + "/meshes";
  const nlohmann::json spec = {{"models", {"*.obj"}}, {"exclude", {"bad_*", "angel2.obj"}}};
  const Sweep s = expand_sweep(spec, folder, "test");
  // MANIFEST.md: 14 valid models in meshes/*.obj (angel2 and the four bad_* are the invalid ones).
  CHECK(s.cells.size() == 14);
  for (const auto& c : s.cells) {
    CHECK(c.model.find('/') == std::string::npos);  // as written: relative to the sweep folder
    CHECK(c.model.rfind("bad_", 0) != 0);
    CHECK(c.model != "angel2.obj");
  }

  // The same layout at two different places gives the same ids (CI checks the repo out elsewhere).
  test::TempDir one, two;
  for (const auto* root : {&one, &two}) {
    fs::create_directories(root->path() / "sweeps");
    fs::create_directories(root->path() / "meshes");
    fs::copy_file(test::mesh_path("sphere.obj"), root->path() / "meshes" / "sphere.obj");
    write_text((root->path() / "sweeps" / "s.json").string(),
               nlohmann::json{{"models", {"../meshes/*.obj"}}, {"vary", {{"limits.max_iterations", {3}}}}}.dump());
  }
  const Sweep at_one = load_sweep((one.path() / "sweeps" / "s.json").string());
  const Sweep at_two = load_sweep((two.path() / "sweeps" / "s.json").string());
  REQUIRE(at_one.cells.size() == 1);
  CHECK(at_one.cells[0].model == "../meshes/sphere.obj");
  CHECK(at_one.cells[0].model_path == (one.path() / "meshes" / "sphere.obj").string());
  CHECK(at_one.cells[0].id == at_two.cells[0].id);
}

TEST_CASE("a bad sweep exits 2 before running anything", "[sweep]") {
  test::TempDir dir;
  const std::string sphere = test::mesh_path("sphere.obj");
  const std::vector<std::pair<std::string, nlohmann::json>> bad = {
      {"unknown key in vary", {{"models", {sphere}}, {"vary", {{"smoother.relaxtion", {0.5}}}}}},
      {"unknown strategy", {{"models", {sphere}}, {"vary", {{"smoother.name", {"laplacian", "no_such_smoother"}}}}}},
      {"missing model", {{"models", {sphere, "no_such_model.obj"}}}},
      {"glob matching nothing", {{"models", {"*.no_such_extension"}}}},
      {"unknown top-level key", {{"models", {sphere}}, {"varry", nlohmann::json::object()}}},
      {"vary value not a list", {{"models", {sphere}}, {"vary", {{"target_edge_length", 0.02}}}}},
      {"out-of-range value", {{"models", {sphere}}, {"vary", {{"target_edge_length", {0.02, 7}}}}}},
  };
  for (const auto& [what, spec] : bad) {
    INFO(what);
    const std::string file = write_sweep(dir, spec);
    const std::string results = dir.file("results");
    const std::string log = dir.file("log.txt");
    CHECK(test::run_advol("sweep " + q(file) + " -o " + q(results), log) == 2);
    CHECK_FALSE(fs::exists(results));  // nothing was created, let alone run
    const std::string message = slurp(log);
    CHECK(message.find("error") != std::string::npos);
    CHECK(message.find(file) != std::string::npos);  // names the sweep file
    CHECK(count_lines(message) == 1);
  }
  // Unknown strategy: the message names the family's known names.
  write_sweep(dir, bad[1].second);
  CHECK(test::run_advol("sweep " + q(dir.file("sweep.json")) + " -o " + q(dir.file("r")) + " --emit-jobs " + q(dir.file("j")),
                        dir.file("log.txt")) == 2);
  CHECK_FALSE(fs::exists(dir.file("j")));
  CHECK(slurp(dir.file("log.txt")).find("laplacian") != std::string::npos);
}

TEST_CASE("a small real sweep runs every cell, and a re-run skips them, tables and run records", "[sweep]") {
  test::TempDir dir;
  const std::string file = write_sweep(dir, quick_sweep({test::mesh_path("sphere.obj"), test::mesh_path("duck.obj")}));
  const std::string results = dir.file("results");
  REQUIRE(test::run_advol("sweep " + q(file) + " -o " + q(results) + " -j 2", dir.file("log1.txt")) == 0);

  const Sweep sweep = load_sweep(file);
  REQUIRE(sweep.cells.size() == 2);
  const auto dirs = cell_dirs(results);
  REQUIRE(dirs.size() == 2);
  for (const auto& cell : sweep.cells) {
    const std::string d = results + "/cells/" + cell.folder_name;
    INFO(d);
    REQUIRE(fs::is_directory(d));
    CHECK(cell_is_done(d));
    const nlohmann::json run = read_run_record(d);
    CHECK(run["status"] == "not_converged");  // 3 iterations cannot fill a sphere
    CHECK(run["exit_code"] == 3);
    CHECK(run["cell_id"] == cell.id);
    CHECK(run["host"] == host_name());
    CHECK(run["advol_version"] == ADVOL_VERSION);
    CHECK(run["threads"].get<int>() >= 1);
    CHECK(run["start"].get<std::string>() <= run["end"].get<std::string>());
    CHECK(run.contains("build_type"));
    const nlohmann::json summary = read_json_if_exists(d + "/summary.json");
    CHECK(summary["iterations"] == 3);
    CHECK(count_lines(slurp(d + "/metrics.jsonl")) == 3);
    CHECK(read_json_if_exists(d + "/config.json") == cell.config);
    CHECK(slurp(d + "/log.txt").find("iter    3") != std::string::npos);  // the run's progress
    CHECK(slurp(d + "/mesh.mesh").rfind("MeshVersionFormatted", 0) == 0);
  }
  CHECK(count_lines(slurp(results + "/index.jsonl")) == 2);
  CHECK(read_json_if_exists(results + "/sweep.json")["cells"].size() == 2);

  const auto before = folder_bytes(results + "/cells");
  REQUIRE(test::run_advol("sweep " + q(file) + " -o " + q(results) + " -j 2", dir.file("log2.txt")) == 0);
  const std::string second = slurp(dir.file("log2.txt"));
  CHECK(second.find("2 done, 0 to run") != std::string::npos);
  CHECK(second.find("[start]") == std::string::npos);
  CHECK(folder_bytes(results + "/cells") == before);

  // Table 4.1 carries the thesis's published sphere row (44 iterations, 110.30 s) beside ours.
  REQUIRE(test::run_advol("table " + q(results) + " --kind thesis -o " + q(dir.file("t.md"))) == 0);
  const std::string md = slurp(dir.file("t.md"));
  std::istringstream lines(md);
  std::string line, sphere_row;
  while (std::getline(lines, line))
    if (line.rfind("| sphere | stopped: iteration cap |", 0) == 0) sphere_row = line;
  INFO(md);
  CHECK(sphere_row.rfind("| sphere | stopped: iteration cap | 3 | 44 | ", 0) == 0);
  CHECK(sphere_row.size() > 11);
  CHECK(sphere_row.substr(sphere_row.size() - 11) == " | 110.30 |");
  CHECK(md.find("| duck | stopped: iteration cap | 3 | 92 |") != std::string::npos);
  CHECK(md.find("Table 4.2") != std::string::npos);
  CHECK(md.find("Table 4.3") != std::string::npos);
  REQUIRE(test::run_advol("table " + q(results) + " --kind compare --format csv -o " + q(dir.file("c.csv"))) == 0);
  const std::string csv = slurp(dir.file("c.csv"));
  CHECK(count_lines(csv) == 2);  // header + one strategy combination
  CHECK(csv.find(",2,2,0,0,") != std::string::npos);  // 2 cells, 2 with a result, 0 converged, 0 %
}

TEST_CASE("a sweep killed mid-run resumes: only the missing cells run, finished files are untouched", "[sweep]") {
  test::TempDir dir;
  const std::string file = write_sweep(
      dir, quick_sweep({test::mesh_path("duck.obj"), test::mesh_path("sphere.obj"), test::mesh_path("bone.obj")}, 4));
  const std::string results = dir.file("results");
  const pid_t sweep = spawn_process({ADVOL_BINARY, "sweep", file, "-o", results, "-j", "1"}, {dir.file("first.txt")});

  // Kill it (SIGKILL: no chance to clean up) once a cell is done and the next one is running.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  bool ready = false;
  while (!ready && std::chrono::steady_clock::now() < deadline) {
    int done = 0, running = 0;
    for (const auto& d : cell_dirs(results)) {
      done += cell_is_done(d);
      const nlohmann::json run = read_run_record(d);
      running += run.is_object() && run.value("status", "") == "running";
    }
    ready = done >= 1 && running >= 1;
    if (!ready) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  REQUIRE(ready);
  signal_child(sweep, SIGKILL);
  const ChildExit killed = wait_child(sweep);
  CHECK(killed.signal == SIGKILL);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the cell dies with its parent

  std::set<std::string> done_names, missing_names;
  std::map<std::string, std::map<std::string, std::string>> done_bytes;
  for (const auto& cell : load_sweep(file).cells) {
    const std::string d = results + "/cells/" + cell.folder_name;
    if (cell_is_done(d)) {
      done_names.insert(cell.folder_name);
      done_bytes[cell.folder_name] = folder_bytes(d);
    } else {
      missing_names.insert(cell.folder_name);
      CHECK_FALSE(run_is_live(read_run_record(d), d));  // an interrupted cell has no process left
    }
  }
  REQUIRE(!done_names.empty());
  REQUIRE(!missing_names.empty());

  REQUIRE(test::run_advol("sweep " + q(file) + " -o " + q(results) + " -j 2", dir.file("second.txt")) == 0);
  const std::string second = slurp(dir.file("second.txt"));
  INFO(second);
  std::set<std::string> started;
  std::istringstream lines(second);
  std::string line;
  while (std::getline(lines, line))
    if (line.rfind("[start] ", 0) == 0) started.insert(line.substr(8));
  CHECK(started == missing_names);
  for (const auto& name : done_names) CHECK(folder_bytes(results + "/cells/" + name) == done_bytes[name]);
  for (const auto& d : cell_dirs(results)) CHECK(cell_is_done(d));
}

TEST_CASE("a cell over its time limit is stopped and recorded as timeout", "[sweep]") {
  test::TempDir dir;
  nlohmann::json spec = quick_sweep({test::mesh_path("sphere.obj")}, 1000);
  // The thesis's own refinement at l = 2%: minutes of work, far more than the 1 s allowed.
  spec["vary"]["refinement.name"] = {"thesis_red"};
  spec["timeout_seconds"] = 1;
  const std::string file = write_sweep(dir, spec);
  const std::string results = dir.file("results");
  const auto t0 = std::chrono::steady_clock::now();
  CHECK(test::run_advol("sweep " + q(file) + " -o " + q(results) + " -j 2", dir.file("log.txt")) == 3);
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 20);
  const Sweep sweep = load_sweep(file);
  const std::string sphere = results + "/cells/" + sweep.cells[0].folder_name;
  const nlohmann::json timed_out = read_run_record(sphere);
  CHECK(timed_out["status"] == "timeout");
  CHECK(timed_out["exit_code"].get<int>() > 128);  // ended by a signal
  CHECK_FALSE(cell_is_done(sphere));
  CHECK(slurp(dir.file("log.txt")).find("1 timed out") != std::string::npos);
}

// Separate from the timeout test: with a 1 s limit a loaded machine can time out the bad model before
// it is even read (CI did), so here the limit is generous.
TEST_CASE("a bad model fails alone: its cell is recorded as failed, the good one still runs", "[sweep]") {
  test::TempDir dir;
  const std::string file =
      write_sweep(dir, quick_sweep({test::mesh_path("sphere.obj"), test::mesh_path("bad_open_sphere.obj")}));
  const std::string results = dir.file("results");
  CHECK(test::run_advol("sweep " + q(file) + " -o " + q(results) + " -j 2", dir.file("log.txt")) == 3);
  const Sweep sweep = load_sweep(file);
  const std::string sphere = results + "/cells/" + sweep.cells[0].folder_name;
  const std::string bad = results + "/cells/" + sweep.cells[1].folder_name;
  CHECK(cell_is_done(sphere));
  CHECK(read_run_record(sphere)["status"] == "not_converged");
  const nlohmann::json failed = read_run_record(bad);
  CHECK(failed["status"] == "failed");
  CHECK(failed["exit_code"] == 2);
  CHECK(slurp(bad + "/log.txt").find("not a valid input surface") != std::string::npos);
  CHECK_FALSE(cell_is_done(bad));
  CHECK(slurp(dir.file("log.txt")).find("1 failed") != std::string::npos);
}

TEST_CASE("sweep --emit-jobs: a Slurm array line and GNU parallel run the cells, the sweep then has nothing left", "[sweep]") {
  REQUIRE(std::system("command -v parallel > /dev/null 2>&1") == 0);  // scripts/install_deps.sh installs it
  test::TempDir dir;
  const std::string file = write_sweep(dir, quick_sweep({test::mesh_path("sphere.obj"), test::mesh_path("duck.obj")}));
  const std::string results = dir.file("results");
  const std::string jobs = dir.file("jobs.txt");
  REQUIRE(test::run_advol("sweep " + q(file) + " -o " + q(results) + " --emit-jobs " + q(jobs)) == 0);
  const std::string job_text = slurp(jobs);
  CHECK(count_lines(job_text) == 2);
  CHECK(job_text.find("'" + fs::canonical(ADVOL_BINARY).string() + "' run-cell ") != std::string::npos);
  CHECK(job_text.find("timeout -k 10 120 ") == 0);
  const std::string slurm = slurp(jobs + ".slurm");
  CHECK(slurm.find("#SBATCH --array=0-1\n") != std::string::npos);
  CHECK(slurm.find("sed -n \"$((SLURM_ARRAY_TASK_ID+1))p\"") != std::string::npos);

  // Array task 1 runs the second line: the duck cell, only.
  const Sweep sweep = load_sweep(file);
  const std::string sphere = results + "/cells/" + sweep.cells[0].folder_name;
  const std::string duck = results + "/cells/" + sweep.cells[1].folder_name;
  REQUIRE(std::system(("SLURM_ARRAY_TASK_ID=1 bash " + q(jobs + ".slurm")).c_str()) != -1);
  CHECK(cell_is_done(duck));
  CHECK_FALSE(cell_is_done(sphere));

  // The remaining cell through GNU parallel.
  REQUIRE(test::run_advol("sweep " + q(file) + " -o " + q(results) + " --emit-jobs " + q(jobs)) == 0);
  CHECK(count_lines(slurp(jobs)) == 1);
  REQUIRE(std::system(("parallel -j2 < " + q(jobs) + " > " + q(dir.file("parallel.txt")) + " 2>&1").c_str()) == 0);
  CHECK(cell_is_done(sphere));
  CHECK(slurp(sphere + "/log.txt").find("iter    3") != std::string::npos);
  CHECK(read_run_record(sphere)["status"] == "not_converged");

  REQUIRE(test::run_advol("sweep " + q(file) + " -o " + q(results) + " --emit-jobs " + q(jobs)) == 0);
  CHECK(slurp(jobs).empty());
  CHECK(slurp(jobs + ".slurm").find("--array") == std::string::npos);
  REQUIRE(test::run_advol("sweep " + q(file) + " -o " + q(results), dir.file("log.txt")) == 0);
  CHECK(slurp(dir.file("log.txt")).find("2 done, 0 to run") != std::string::npos);
}

TEST_CASE("the shipped sweeps: thesis tables on 35 models, every registered smoother on the 14 developer models, every sizing, four ear-closing angles and six advance-floor cells on the 35", "[sweep]") {
  const std::string beside_repo = fs::weakly_canonical(test::source_path("../shared/data")).string();
  if (fs::weakly_canonical(test::shared_data()).string() != beside_repo) {
    WARN("shared data is not beside the repository: the sweeps' relative globs cannot be checked");
    return;
  }
  const Sweep thesis = load_sweep(test::source_path("configs/sweeps/thesis_tables.json"));
  // MANIFEST.md: 14 valid developer models + 23 thesis_extra models, of which angel3 and dog are misoriented.
  CHECK(thesis.cells.size() == 14 + 21);
  std::set<std::string> names;
  for (const auto& c : thesis.cells) {
    names.insert(model_stem(c.model));
    CHECK(c.config == parse_mesh_config(load_json_file(test::source_path("configs/thesis.json"))).resolved());
  }
  CHECK(names.size() == 35);
  for (const char* left_out : {"angel2", "angel3", "dog", "bad_open_sphere", "bad_torus_genus1"}) CHECK(names.count(left_out) == 0);
  for (const char* kept : {"sphere", "cubespikes", "table8", "armadillo_av2023-03"}) CHECK(names.count(kept) == 1);

  const Sweep smoothers = load_sweep(test::source_path("configs/sweeps/smoothers.json"));
  std::set<std::string> listed;
  for (const auto& c : smoothers.cells) listed.insert(c.config["smoother"]["name"].get<std::string>());
  std::set<std::string> registered;
  for (const auto& s : known_strategies())
    if (s.family == "smoother") registered.insert(s.name);
  CHECK(listed == registered);  // a new smoother must be added to the sweep
  std::set<std::string> refinements;
  for (const auto& c : smoothers.cells) refinements.insert(c.config["refinement"]["name"].get<std::string>());
  CHECK(refinements == std::set<std::string>{"longest_edge", "split_collapse"});
  CHECK(smoothers.cells.size() == 14 * registered.size() * refinements.size());
  // The quality x split_collapse cells are the default config at the sweep's edge length, so the table's
  // default row measures what `advol mesh --config configs/default.json` runs.
  nlohmann::json default_at_sweep_length = parse_mesh_config(load_json_file(test::source_path("configs/default.json"))).resolved();
  std::size_t default_cells = 0;
  for (const auto& c : smoothers.cells) {
    if (c.config["smoother"]["name"] != "quality" || c.config["refinement"]["name"] != "split_collapse") continue;
    default_at_sweep_length["target_edge_length"] = c.config["target_edge_length"];
    CHECK(c.config == default_at_sweep_length);
    ++default_cells;
  }
  CHECK(default_cells == 14);

  const Sweep sizing = load_sweep(test::source_path("configs/sweeps/sizing.json"));
  std::set<std::string> sizings;
  for (const auto& c : sizing.cells) sizings.insert(c.config["sizing"]["name"].get<std::string>());
  std::set<std::string> known_sizings;
  for (const auto& s : known_strategies())
    if (s.family == "sizing") known_sizings.insert(s.name);
  CHECK(sizings == known_sizings);  // every sizing strategy side by side
  // uniform, and thickness without and with its curvature term
  CHECK(sizing.cells.size() == 35 * 3);

  const Sweep ears = load_sweep(test::source_path("configs/sweeps/ear_closing.json"));
  std::set<double> angles;
  for (const auto& c : ears.cells) angles.insert(c.config["advance"]["ear_closing_angle"].get<double>());
  CHECK(angles == std::set<double>{0, 60, 90, 120});  // off, and default.json's 90 among the others
  CHECK(ears.cells.size() == 35 * 4);

  const Sweep floors = load_sweep(test::source_path("configs/sweeps/advance_floor.json"));
  std::set<std::pair<double, double>> pairs;  // (advance floor, curvature term)
  for (const auto& c : floors.cells)
    pairs.insert({c.config["advance"]["advance_min_sj"].get<double>(), c.config["sizing"]["max_chord_deviation"].get<double>()});
  CHECK(pairs == std::set<std::pair<double, double>>{{0, 0}, {0, 0.1}, {0.05, 0}, {0.05, 0.1}, {0.1, 0}, {0.1, 0.1}});
  CHECK(floors.cells.size() == 35 * 6);
}

TEST_CASE("advol report draws curves, histograms and cut-aways from a finished sweep", "[report]") {
  if (std::system("/usr/bin/python3 -c 'import matplotlib, numpy' > /dev/null 2>&1") != 0) {
    WARN("python3-matplotlib is not installed: advol report not tested");
    return;
  }
  test::TempDir dir;
  nlohmann::json spec = quick_sweep({test::mesh_path("duck.obj")}, 4);
  spec["vary"]["smoother"] = {{{"name", "laplacian"}}, {{"name", "quality"}}};
  const std::string file = write_sweep(dir, spec);
  const std::string results = dir.file("results");
  REQUIRE(test::run_advol("sweep " + q(file) + " -o " + q(results) + " -j 2", dir.file("sweep.txt")) == 0);
  const std::string out = dir.file("report");
  REQUIRE(test::run_advol("report " + q(results) + " -o " + q(out), dir.file("report.txt")) == 0);
  CHECK(fs::is_regular_file(out + "/index.html"));
  const nlohmann::json report = read_json_if_exists(out + "/report.json");
  REQUIRE(report["cells"].size() == 2);
  CHECK(report["overlays"].size() == 1);  // one model, two strategies
  const std::string html = slurp(out + "/index.html");
  std::vector<std::string> pngs = {report["overlays"][0].get<std::string>()};
  for (const auto& c : report["cells"]) {
    for (const char* kind : {"curves", "hist", "cut"}) pngs.push_back(c[kind].get<std::string>());
    // The numpy scaled Jacobian and dihedral angles of mesh.mesh agree with the C++ summary.
    const nlohmann::json summary = read_json_if_exists(results + "/cells/" + c["name"].get<std::string>() + "/summary.json");
    CHECK(c["stats"]["tets"] == summary["tets"]);
    CHECK(c["stats"]["sj_min"].get<double>() == Approx(summary["scaled_jacobian"]["min"].get<double>()).epsilon(1e-9));
    CHECK(c["stats"]["sj_mean"].get<double>() == Approx(summary["scaled_jacobian"]["mean"].get<double>()).epsilon(1e-9));
    CHECK(c["stats"]["dihedral_min"].get<double>() == Approx(summary["min_dihedral_deg"].get<double>()).epsilon(1e-6));
  }
  for (const auto& png : pngs) {
    INFO(png);
    CHECK(slurp(out + "/" + png).substr(0, 8) == "\x89PNG\r\n\x1a\n");
    CHECK(html.find("src='" + png + "'") != std::string::npos);
  }
  // Not a results folder: exit 2 before Python starts.
  CHECK(test::run_advol("report " + q(dir.path().string()) + " -o " + q(out), dir.file("report.txt")) == 2);
}
