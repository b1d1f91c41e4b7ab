#pragma once
// Runs the cells of a sweep into a results folder:
//   RESULTS/sweep.json     the expanded cell list
//   RESULTS/index.jsonl    one row per cell: id, model, folder, overrides
//   RESULTS/cells/<model stem>-<id>/  config.json cell.json run.json metrics.jsonl summary.json log.txt mesh.mesh
// Each cell runs as a child process `advol run-cell CELLDIR` (stdout+stderr into log.txt), at most
// `jobs` at a time, each stopped after the sweep's timeout_seconds (SIGTERM, then SIGKILL). Done cells
// (final status in run.json and a summary.json) are skipped; failed, timed-out and interrupted cells
// run again. A cell whose run-cell is still alive on this host is left alone.
#include <iosfwd>
#include <string>
#include <vector>

#include "experiments/sweep/sweep_spec.h"

namespace advol {

struct SweepRunOptions {
  int jobs = 1;
  std::string advol_binary;         // default: this executable
  double kill_grace_seconds = 5;    // SIGTERM -> SIGKILL
  std::ostream* progress = nullptr; // one line per cell started or finished
};

struct SweepRunSummary {
  int cells = 0;
  int already_done = 0;
  int running_elsewhere = 0;
  int started = 0;
  int converged = 0, not_converged = 0, failed = 0, timeout = 0, interrupted = 0;
  bool complete() const { return already_done + converged + not_converged == cells; }
};

// Writes sweep.json and index.jsonl, and config.json + cell.json of every cell that is not done.
// Returns the folders (absolute) of the cells that still have to run (not done, not live).
std::vector<std::string> prepare_results(const Sweep& sweep, const std::string& results_dir, SweepRunSummary* summary);

SweepRunSummary run_sweep(const Sweep& sweep, const std::string& results_dir, const SweepRunOptions& options);

// Writes the job list for GNU parallel (one shell line per cell still to run) and FILE.slurm, an
// sbatch array script running line $((SLURM_ARRAY_TASK_ID+1)). Returns the number of jobs.
int emit_jobs(const Sweep& sweep, const std::string& results_dir, const std::string& jobs_file,
              const std::string& advol_binary, std::ostream* progress);

// Single-quotes a word for sh.
std::string shell_quote(const std::string& word);

}  // namespace advol
