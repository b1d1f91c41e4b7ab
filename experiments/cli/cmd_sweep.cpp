// advol sweep SWEEP.json -o RESULTS [-j N] [--emit-jobs FILE] [--quiet]
#include <iostream>

#include "core/io/input_error.h"
#include "experiments/cli/args.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/exit_codes.h"
#include "experiments/sweep/run_record.h"
#include "experiments/sweep/sweep_runner.h"
#include "experiments/sweep/sweep_spec.h"

namespace advol {
namespace {

const char* kUsage =
    "advol sweep SWEEP.json -o RESULTS [-j N] [--emit-jobs FILE] [--quiet]\n"
    "Runs every cell (model x combination of \"vary\" values) of a sweep file into RESULTS/cells/, each as a\n"
    "child process `advol run-cell`, at most N at a time (default 1), each stopped after the sweep's\n"
    "timeout_seconds. Cells already done are skipped; failed, timed-out or interrupted ones run again.\n"
    "Every cell's config is validated before anything runs.\n"
    "--emit-jobs FILE: run nothing; write one shell line per cell still to run to FILE (for\n"
    "`parallel -j2 < FILE`) and FILE.slurm (an sbatch --array script running one line per task).\n"
    "Sweep file: {\"base\": {config} | \"config.json\", \"models\": [paths or globs, relative to the sweep file],\n"
    "             \"exclude\": [file-name globs], \"vary\": {\"key.path\": [values]}, \"timeout_seconds\": 600}\n"
    "Exit: 0 every cell done, 3 some cells failed, timed out or were interrupted, 2 bad sweep or usage.";

int parse_jobs(const std::string& text) {
  try {
    size_t used = 0;
    const int n = std::stoi(text, &used);
    if (used == text.size() && n >= 1 && n <= 256) return n;
  } catch (const std::exception&) {
  }
  throw InputError("-j " + text + ": expected a number of parallel cells between 1 and 256");
}

}  // namespace

int cmd_sweep(const CommandArgs& argv) {
  Args args(argv, {"-o", "--output", "-j", "--jobs", "--emit-jobs"}, {"--quiet"});
  if (args.flag("--help")) { std::cout << kUsage << "\n"; return kExitOk; }
  args.expect_positionals(1, 1, kUsage);
  const std::string results = args.value("-o", args.value("--output"));
  if (results.empty()) throw InputError("missing -o RESULTS (see advol sweep --help)");
  const Sweep sweep = load_sweep(args.positionals()[0]);  // validates every cell before anything runs
  std::ostream* progress = args.flag("--quiet") ? nullptr : &std::cout;

  if (args.has("--emit-jobs")) {
    emit_jobs(sweep, results, args.value("--emit-jobs"), self_executable(), progress);
    return kExitOk;
  }
  SweepRunOptions options;
  options.jobs = parse_jobs(args.value("-j", args.value("--jobs", "1")));
  options.progress = progress;
  const SweepRunSummary s = run_sweep(sweep, results, options);
  if (progress)
    *progress << "advol sweep: " << s.cells << " cells: " << s.already_done << " already done, " << s.converged
              << " converged, " << s.not_converged << " not converged, " << s.failed << " failed, " << s.timeout
              << " timed out, " << s.interrupted << " interrupted"
              << (s.running_elsewhere ? ", " + std::to_string(s.running_elsewhere) + " still running elsewhere" : "")
              << "\n";
  return s.complete() ? kExitOk : kExitNotConverged;
}

}  // namespace advol
