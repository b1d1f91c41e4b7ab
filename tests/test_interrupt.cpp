// SIGINT ends a run the way a limit does (issue 5, item 5): the loop stops after the current
// iteration, the valid mesh it has is written, the summary says converged false and the exit code is 3.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "core/io/tet_mesh_reader.h"
#include "core/quality/mesh_quality.h"
#include "core/validate/self_intersections.h"
#include "test_support.h"

extern char** environ;

using namespace advol;

namespace {

// Lines in a file (0 if it does not exist yet).
int line_count(const std::string& path) {
  std::ifstream in(path);
  int n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

}  // namespace

TEST_CASE("SIGINT stops advol mesh after the current iteration: valid mesh written, converged false, exit 3",
          "[interrupt][mesh]") {
  test::TempDir dir;
  const std::string out = dir.file("blob.mesh"), metrics = dir.file("blob.metrics.jsonl"), log = dir.file("log.txt");
  // The thesis pipeline with red refinement read literally (every tet around every long edge) grows
  // the mesh about 4x per iteration and does not converge on the blob: with its caps lifted it runs
  // for minutes, far beyond the moment the signal is sent.
  std::vector<std::string> args = {ADVOL_BINARY, "mesh", test::source_path("data/blob.obj"), "-o", out,
                                   "--config", test::source_path("configs/thesis.json"),
                                   "--set", "refinement.scope=all_long_edges",
                                   "--set", "limits.timeout_seconds=0", "--set", "limits.max_tets=0",
                                   "--set", "limits.max_iterations=1000", "--quiet"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  REQUIRE(posix_spawn(&pid, ADVOL_BINARY, &files, nullptr, argv.data(), environ) == 0);
  posix_spawn_file_actions_destroy(&files);

  // Signal once the loop is running (its first metrics row is out, so the handler is installed) and
  // at least 2 s have passed; a sanitizer build is slower, so the wait is bounded by rows, not time.
  const auto start = std::chrono::steady_clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  int status = 0;
  bool exited_early = false;
  while ((line_count(metrics) < 1 || seconds() < 2.0) && seconds() < 120) {
    if (waitpid(pid, &status, WNOHANG) == pid) { exited_early = true; break; }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (!exited_early) {
    const int rows_at_signal = line_count(metrics);
    INFO("signal after " << seconds() << " s, " << rows_at_signal << " iterations");
    REQUIRE(rows_at_signal >= 1);
    REQUIRE(kill(pid, SIGINT) == 0);
    REQUIRE(waitpid(pid, &status, 0) == pid);
    WARN("SIGINT after " << rows_at_signal << " iterations; the run wrote its mesh " << seconds() << " s after start");
  }
  INFO(test::slurp(log));
  // A run that ended on its own proves nothing about the signal: that is a failure of this test.
  REQUIRE_FALSE(exited_early);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 3);

  const auto summary = nlohmann::json::parse(test::slurp(dir.file("blob.summary.json")));
  CHECK_FALSE(summary["converged"].get<bool>());
  CHECK(summary["stop_reason"].get<std::string>() != "converged");
  CHECK(summary["iterations"].get<int>() >= 1);

  // The written mesh is valid: invariants, no inverted or flat tet, an embedded boundary.
  const TetMesh mesh = read_tet_mesh(out);
  const InvariantReport inv = mesh.check_invariants();
  INFO((inv.problems.empty() ? std::string() : inv.problems.front()));
  CHECK(inv.ok);
  const MeshQuality q = mesh_quality(mesh);
  CHECK(q.inverted == 0);
  CHECK(q.degenerate == 0);
  CHECK(q.tets == summary["tets"].get<long>());
  const TriMesh boundary = mesh.boundary_surface();
  CHECK(find_self_intersections(boundary.vertices, boundary.faces, std::vector<char>(boundary.faces.size(), 1), 1).pairs == 0);
}
