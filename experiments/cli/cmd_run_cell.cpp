// advol run-cell CELLDIR: one cell of a sweep (see experiments/sweep/cell_runner.h).
#include <iostream>

#include "experiments/cli/args.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/exit_codes.h"
#include "experiments/sweep/cell_runner.h"

namespace advol {
namespace {

const char* kUsage =
    "advol run-cell CELLDIR\n"
    "Runs the cell described by CELLDIR/cell.json (model) and CELLDIR/config.json (config), as prepared by\n"
    "advol sweep, writing mesh.mesh, metrics.jsonl, summary.json and run.json into CELLDIR. Progress goes to\n"
    "stderr (the sweep sends it to CELLDIR/log.txt).\n"
    "Exit: 0 converged, 3 stopped by a limit (a valid mesh is still written), 2 bad input, 1 internal error.";

}  // namespace

int cmd_run_cell(const CommandArgs& argv) {
  Args args(argv, {}, {});
  if (args.flag("--help")) { std::cout << kUsage << "\n"; return kExitOk; }
  args.expect_positionals(1, 1, kUsage);
  return run_cell(args.positionals()[0], std::cerr);
}

}  // namespace advol
