// advol report RESULTS -o DIR [--python PATH] [--script PATH]
#include <filesystem>
#include <iostream>

#include "core/io/input_error.h"
#include "experiments/cli/args.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/exit_codes.h"
#include "experiments/sweep/child_process.h"
#include "experiments/tables/repo_files.h"

namespace advol {
namespace {

const char* kUsage =
    "advol report RESULTS -o DIR [--python /usr/bin/python3] [--script make_report.py]\n"
    "Draws PNG plots and DIR/index.html from the run folders of a sweep (never re-runs anything): per run,\n"
    "active vertices, fill %, min/mean scaled Jacobian and time per phase against the iteration; per model,\n"
    "those curves overlaid across strategies; per final mesh, histograms of scaled Jacobian and min dihedral\n"
    "angle and a cut-away view coloured by quality. Needs Python 3 with numpy and matplotlib (Debian:\n"
    "python3-matplotlib); the script is experiments/report/make_report.py of the source tree.\n"
    "Exit: 0 ok, 2 bad usage or not a results folder, 1 the script failed (e.g. matplotlib missing).";

}  // namespace

int cmd_report(const CommandArgs& argv) {
  Args args(argv, {"-o", "--output", "--python", "--script"}, {});
  if (args.flag("--help")) { std::cout << kUsage << "\n"; return kExitOk; }
  args.expect_positionals(1, 1, kUsage);
  const std::string results = args.positionals()[0];
  const std::string out = args.value("-o", args.value("--output"));
  if (out.empty()) throw InputError("missing -o DIR (see advol report --help)");
  if (!std::filesystem::is_regular_file(std::filesystem::path(results) / "sweep.json"))
    throw file_error(results, "not a sweep results folder (no sweep.json; run advol sweep first)");
  const std::string python = args.value("--python", "/usr/bin/python3");
  const std::string script = args.value("--script", repo_file("experiments/report/make_report.py"));
  if (!std::filesystem::is_regular_file(python))
    throw file_error(python, "no Python interpreter here (install python3 and python3-matplotlib, or pass --python)");
  if (!std::filesystem::is_regular_file(script))
    throw file_error(script, "report script not found (set ADVOL_SOURCE_DIR to the source tree, or pass --script)");

  SpawnOptions spawn;
  spawn.own_process_group = false;  // Ctrl-C reaches the script too
  const ChildExit exit = wait_child(spawn_process({python, script, results, "-o", out}, spawn));
  if (exit.exited && exit.code == 0) return kExitOk;
  if (exit.exited && exit.code == 2) return kExitBadInput;
  std::cerr << "advol report: " << script << " failed (exit " << exit.shell_code() << ")\n";
  return kExitInternal;
}

}  // namespace advol
