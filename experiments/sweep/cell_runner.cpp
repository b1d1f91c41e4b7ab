#include "experiments/sweep/cell_runner.h"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <thread>

#include "core/io/input_error.h"
#include "experiments/cli/exit_codes.h"
#include "experiments/config/mesh_config.h"
#include "experiments/run/mesh_run.h"
#include "experiments/sweep/run_record.h"

namespace advol {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

// The run record, shared by the run and the SIGTERM watcher; whoever finalizes it first wins.
struct SharedRecord {
  std::mutex mutex;
  nlohmann::json record;
  bool finalized = false;
  std::string dir;
  Clock::time_point start = Clock::now();
  double timeout_seconds = 0;

  void finalize(const std::string& status, int exit_code, const nlohmann::json& extra) {
    std::lock_guard<std::mutex> lock(mutex);
    if (finalized) return;
    finalized = true;
    record["status"] = status;
    record["exit_code"] = exit_code;
    record["end"] = now_utc_iso8601();
    record["seconds"] = std::chrono::duration<double>(Clock::now() - start).count();
    for (auto it = extra.begin(); it != extra.end(); ++it) record[it.key()] = it.value();
    write_run_record(dir, record);
  }
};

// SIGTERM is blocked in every thread (set before TBB starts its workers) and taken here instead, so
// the record can be written with ordinary code rather than from a signal handler.
void start_sigterm_watcher(SharedRecord* shared) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread([shared, set] {
    int signal = 0;
    if (sigwait(&set, &signal) != 0) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - shared->start).count();
    // A SIGTERM before the time is up is an interruption: leave "running", so a re-run redoes it.
    if (shared->timeout_seconds > 0 && elapsed >= shared->timeout_seconds - 1.0) {
      try {
        shared->finalize("timeout", 128 + SIGTERM, {{"timeout_seconds", shared->timeout_seconds}});
      } catch (...) {
      }
    }
    std::cerr << "advol run-cell: terminated by SIGTERM after " << static_cast<long>(elapsed) << " s\n" << std::flush;
    ::_exit(128 + SIGTERM);
  }).detach();
}

}  // namespace

int run_cell(const std::string& cell_dir, std::ostream& progress) {
  static SharedRecord shared;  // outlives the watcher thread
  shared.dir = cell_dir;
  shared.start = Clock::now();
  start_sigterm_watcher(&shared);

  if (!fs::is_directory(cell_dir)) throw file_error(cell_dir, "not a cell folder");
  const nlohmann::json cell = read_json_if_exists(cell_file(cell_dir, cell_files::kCell));
  if (!cell.is_object() || !cell.contains("model_path") || !cell["model_path"].is_string())
    throw file_error(cell_file(cell_dir, cell_files::kCell), "missing or without \"model_path\"");
  const std::string model = cell["model_path"].get<std::string>();
  shared.timeout_seconds = cell.value("timeout_seconds", 0.0);
  const nlohmann::json config_json = read_json_if_exists(cell_file(cell_dir, cell_files::kConfig));
  if (config_json.is_null()) throw file_error(cell_file(cell_dir, cell_files::kConfig), "missing");
  MeshConfig config;
  try {
    config = parse_mesh_config(config_json);
  } catch (const InputError& e) {
    throw file_error(cell_file(cell_dir, cell_files::kConfig), e.what());
  }

  // A stale summary or mesh from an interrupted earlier attempt must not make this one look done.
  for (const char* name : {cell_files::kSummary, cell_files::kMesh, cell_files::kRunConfig}) {
    std::error_code ec;
    fs::remove(cell_file(cell_dir, name), ec);
  }
  {
    std::lock_guard<std::mutex> lock(shared.mutex);
    shared.record = {
        {"status", "running"},
        {"cell_id", cell.value("id", "")},
        {"model", cell.value("model", model)},
        {"advol_version", ADVOL_VERSION},
        {"build_type", build_type()},
        {"threads", config.threads > 0 ? config.threads : default_thread_count()},
        {"host", host_name()},
        {"pid", static_cast<long>(::getpid())},
        {"start", now_utc_iso8601()},
        {"end", nullptr},
        {"exit_code", nullptr},
    };
    write_run_record(cell_dir, shared.record);
  }

  MeshRunPaths paths;
  paths.surface = model;
  paths.output = cell_file(cell_dir, cell_files::kMesh);
  paths.metrics = cell_file(cell_dir, cell_files::kMetrics);
  paths.summary = cell_file(cell_dir, cell_files::kSummary);
  paths.config_out = cell_file(cell_dir, cell_files::kRunConfig);
  MeshRunOptions options;
  options.progress = &progress;
  try {
    const MeshRunOutcome outcome = run_mesh(paths, config, options);
    const int code = outcome.converged ? kExitOk : kExitNotConverged;
    shared.finalize(outcome.converged ? "converged" : "not_converged", code,
                    {{"stop_reason", outcome.summary.value("stop_reason", "")},
                     {"iterations", outcome.summary.value("iterations", 0)}});
    return code;
  } catch (const InputError& e) {
    shared.finalize("failed", kExitBadInput, {{"error", e.what()}});
    throw;
  } catch (const std::exception& e) {
    shared.finalize("failed", kExitInternal, {{"error", e.what()}});
    throw;
  }
}

}  // namespace advol
