#include "experiments/sweep/sweep_runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <deque>
#include <filesystem>
#include <iomanip>
#include <cstring>
#include <ostream>
#include <sstream>
#include <thread>

#include "core/io/atomic_file.h"
#include "core/io/input_error.h"
#include "experiments/sweep/child_process.h"
#include "experiments/sweep/run_record.h"

namespace advol {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

std::atomic<bool> g_stop{false};
void on_stop_signal(int) { g_stop = true; }

std::string absolute_dir(const std::string& dir) { return fs::absolute(dir).lexically_normal().string(); }

std::string cell_dir_of(const std::string& results_dir, const SweepCell& cell) {
  return (fs::path(results_dir) / "cells" / cell.folder_name).string();
}

void write_json(const std::string& path, const nlohmann::json& j) {
  write_file_atomically(path, [&](std::ostream& s) { s << j.dump(2) << "\n"; });
}

// Holds an exclusive flock on RESULTS/.sweep.lock: two sweeps on one folder would run cells twice.
class ResultsLock {
 public:
  explicit ResultsLock(const std::string& results_dir) {
    const std::string path = (fs::path(results_dir) / ".sweep.lock").string();
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw file_error(path, "cannot create the lock file");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw file_error(results_dir, "another advol sweep is running on this results folder");
    }
  }
  ~ResultsLock() { ::close(fd_); }
  ResultsLock(const ResultsLock&) = delete;
  ResultsLock& operator=(const ResultsLock&) = delete;

 private:
  int fd_ = -1;
};

struct RunningCell {
  pid_t pid = 0;
  std::string dir;
  std::string name;
  Clock::time_point start;
  bool timed_out = false;
  Clock::time_point term_sent;
  bool killed = false;
};

// After the child is gone: make run.json tell what happened when run-cell could not say it itself.
std::string settle_record(const RunningCell& c, const ChildExit& exit, bool stopping, double timeout_seconds) {
  nlohmann::json record = read_run_record(c.dir);
  const std::string status = record.is_object() ? record.value("status", "") : "";
  if (c.timed_out) {
    if (!record.is_object()) record = nlohmann::json::object();
    record["status"] = "timeout";
    record["timeout_seconds"] = timeout_seconds;
    record["exit_code"] = exit.shell_code();
    record["end"] = now_utc_iso8601();
    write_run_record(c.dir, record);
    return "timeout";
  }
  if (stopping && status == "running") return "interrupted";  // left as is: a re-run redoes it
  if (exit.exited && (is_final_status(status) || status == "failed")) return status;
  // A crash, or run-cell died before it could write its record.
  if (!record.is_object()) record = nlohmann::json::object();
  record["status"] = "failed";
  record["exit_code"] = exit.shell_code();
  if (!exit.exited) record["signal"] = ::strsignal(exit.signal);
  record["end"] = now_utc_iso8601();
  write_run_record(c.dir, record);
  return "failed";
}

std::string finished_line(const std::string& dir, const std::string& status) {
  std::ostringstream s;
  s << status;
  if (is_final_status(status)) {
    const nlohmann::json summary = read_json_if_exists(cell_file(dir, cell_files::kSummary));
    if (summary.is_object())
      s << " (" << summary.value("iterations", 0) << " iterations, " << std::fixed << std::setprecision(1)
        << summary.value("seconds", 0.0) << " s, min SJ " << std::setprecision(3)
        << summary.value(nlohmann::json::json_pointer("/scaled_jacobian/min"), 0.0) << ")";
  }
  return s.str();
}

}  // namespace

std::string shell_quote(const std::string& word) {
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::vector<std::string> prepare_results(const Sweep& sweep, const std::string& results_dir, SweepRunSummary* summary) {
  const std::string root = absolute_dir(results_dir);
  std::error_code ec;
  fs::create_directories(fs::path(root) / "cells", ec);
  if (ec) throw file_error(root, "cannot create the results folder: " + ec.message());
  write_json((fs::path(root) / "sweep.json").string(), sweep.to_json());
  write_file_atomically((fs::path(root) / "index.jsonl").string(), [&](std::ostream& s) {
    for (const auto& c : sweep.cells)
      s << nlohmann::json{{"id", c.id}, {"model", c.model}, {"folder", "cells/" + c.folder_name}, {"overrides", c.overrides}}.dump()
        << "\n";
  });
  SweepRunSummary local;
  SweepRunSummary& sum = summary ? *summary : local;
  sum.cells = static_cast<int>(sweep.cells.size());
  std::vector<std::string> todo;
  for (const auto& cell : sweep.cells) {
    const std::string dir = cell_dir_of(root, cell);
    if (cell_is_done(dir)) { ++sum.already_done; continue; }  // never touched again: results stay byte-identical
    if (run_is_live(read_run_record(dir), dir)) { ++sum.running_elsewhere; continue; }
    fs::create_directories(dir, ec);
    if (ec) throw file_error(dir, "cannot create the cell folder: " + ec.message());
    write_json(cell_file(dir, cell_files::kConfig), cell.config);
    write_json(cell_file(dir, cell_files::kCell), {{"id", cell.id}, {"model", cell.model}, {"model_path", cell.model_path},
                                                   {"overrides", cell.overrides}, {"timeout_seconds", sweep.timeout_seconds},
                                                   {"sweep_file", sweep.file}});
    todo.push_back(dir);
  }
  return todo;
}

SweepRunSummary run_sweep(const Sweep& sweep, const std::string& results_dir, const SweepRunOptions& options) {
  const std::string root = absolute_dir(results_dir);
  std::error_code ec;
  fs::create_directories(root, ec);
  ResultsLock lock(root);
  SweepRunSummary sum;
  const std::vector<std::string> todo_dirs = prepare_results(sweep, root, &sum);
  const std::string binary = options.advol_binary.empty() ? self_executable() : options.advol_binary;
  const int jobs = std::max(1, options.jobs);
  auto say = [&](const std::string& line) {
    if (options.progress) *options.progress << line << "\n" << std::flush;
  };
  say("advol sweep: " + std::to_string(sum.cells) + " cells, " + std::to_string(sum.already_done) + " done, " +
      std::to_string(todo_dirs.size()) + " to run" +
      (sum.running_elsewhere ? ", " + std::to_string(sum.running_elsewhere) + " running in another process" : "") +
      " (-j " + std::to_string(jobs) + ")");

  g_stop = false;
  struct sigaction action {}, old_int{}, old_term{};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGINT, &action, &old_int);
  ::sigaction(SIGTERM, &action, &old_term);

  std::deque<std::string> queue(todo_dirs.begin(), todo_dirs.end());
  std::vector<RunningCell> running;
  const int total = static_cast<int>(todo_dirs.size());
  int finished = 0;
  bool stop_sent = false;
  while (!queue.empty() || !running.empty()) {
    const bool stopping = g_stop.load();
    if (stopping && !queue.empty()) {
      sum.interrupted += static_cast<int>(queue.size());
      queue.clear();
    }
    while (!stopping && static_cast<int>(running.size()) < jobs && !queue.empty()) {
      RunningCell c;
      c.dir = queue.front();
      queue.pop_front();
      c.name = fs::path(c.dir).filename().string();
      SpawnOptions spawn;
      spawn.log_path = cell_file(c.dir, cell_files::kLog);
      spawn.die_with_parent = true;
      c.pid = spawn_process({binary, "run-cell", c.dir}, spawn);
      c.start = Clock::now();
      ++sum.started;
      running.push_back(c);
      say("[start] " + c.name);
    }
    const auto now = Clock::now();
    for (auto it = running.begin(); it != running.end();) {
      ChildExit exit;
      if (poll_child(it->pid, &exit)) {
        const std::string status = settle_record(*it, exit, stopping, sweep.timeout_seconds);
        if (status == "converged") ++sum.converged;
        else if (status == "not_converged") ++sum.not_converged;
        else if (status == "timeout") ++sum.timeout;
        else if (status == "interrupted") ++sum.interrupted;
        else ++sum.failed;
        ++finished;
        say("[" + std::to_string(finished) + "/" + std::to_string(total) + "] " + it->name + " " +
            finished_line(it->dir, status));
        it = running.erase(it);
        continue;
      }
      const double age = std::chrono::duration<double>(now - it->start).count();
      if (!it->timed_out && sweep.timeout_seconds > 0 && age > sweep.timeout_seconds) {
        it->timed_out = true;
        it->term_sent = now;
        signal_child(it->pid, SIGTERM);
      } else if (stopping && !stop_sent) {
        it->term_sent = now;
        signal_child(it->pid, SIGTERM);
      }
      if ((it->timed_out || stopping) && !it->killed &&
          std::chrono::duration<double>(now - it->term_sent).count() > options.kill_grace_seconds) {
        it->killed = true;
        signal_child(it->pid, SIGKILL);
      }
      ++it;
    }
    if (stopping) stop_sent = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::sigaction(SIGINT, &old_int, nullptr);
  ::sigaction(SIGTERM, &old_term, nullptr);
  return sum;
}

int emit_jobs(const Sweep& sweep, const std::string& results_dir, const std::string& jobs_file,
              const std::string& advol_binary, std::ostream* progress) {
  const std::string root = absolute_dir(results_dir);
  SweepRunSummary sum;
  const std::vector<std::string> todo = prepare_results(sweep, root, &sum);
  // Each line is run by a shell (GNU parallel, or bash in the Slurm script); coreutils `timeout`
  // applies the sweep's per-cell limit, and run-cell records a SIGTERM at the limit as "timeout".
  // Exit 3 (stopped by a limit, a valid result) counts as success, so parallel and Slurm report only
  // the cells that really failed.
  std::string timeout_prefix;
  if (sweep.timeout_seconds > 0) {
    std::ostringstream t;
    t << "timeout -k 10 " << sweep.timeout_seconds << " ";
    timeout_prefix = t.str();
  }
  write_file_atomically(jobs_file, [&](std::ostream& s) {
    for (const auto& dir : todo)
      s << timeout_prefix << shell_quote(advol_binary) << " run-cell " << shell_quote(dir) << " > "
        << shell_quote(cell_file(dir, cell_files::kLog)) << " 2>&1 || [ $? -eq 3 ]\n";
  });
  const std::string jobs_abs = fs::absolute(jobs_file).lexically_normal().string();
  write_file_atomically(jobs_file + ".slurm", [&](std::ostream& s) {
    s << "#!/bin/bash\n"
      << "# Slurm array over the " << todo.size() << " cells of " << jobs_abs << " (written by advol sweep --emit-jobs).\n"
      << "#SBATCH --job-name=advol-sweep\n";
    if (todo.empty()) {
      s << "# Nothing left to run: every cell is done.\nexit 0\n";
      return;
    }
    s << "#SBATCH --array=0-" << todo.size() - 1 << "\n"
      << "#SBATCH --output=" << (fs::path(root) / "slurm-%A_%a.out").string() << "\n"
      << "set -euo pipefail\n"
      << "line=$(sed -n \"$((SLURM_ARRAY_TASK_ID+1))p\" " << shell_quote(jobs_abs) << ")\n"
      << "exec bash -c \"$line\"\n";
  });
  if (progress)
    *progress << "advol sweep: " << sum.cells << " cells, " << sum.already_done << " done, " << todo.size()
              << " jobs written to " << jobs_file << " (and " << jobs_file << ".slurm)\n";
  return static_cast<int>(todo.size());
}

}  // namespace advol
