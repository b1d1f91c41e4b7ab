// advol table RESULTS --kind thesis|compare [--format md|csv] [-o FILE] [--published FILE] [--no-min-distance]
#include <fstream>
#include <iostream>

#include "core/io/atomic_file.h"
#include "core/io/input_error.h"
#include "experiments/cli/args.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/exit_codes.h"
#include "experiments/tables/compare_table.h"
#include "experiments/tables/published_values.h"
#include "experiments/tables/results_reader.h"
#include "experiments/tables/thesis_tables.h"

namespace advol {
namespace {

const char* kUsage =
    "advol table RESULTS --kind thesis|compare [--format md|csv] [-o FILE] [--published FILE] [--no-min-distance]\n"
    "Builds tables from the run folders of a sweep (never re-runs anything).\n"
    "  thesis:  the thesis's Tables 4.1 (iterations, time, status), 4.2 (mean/min/max scaled Jacobian) and\n"
    "           4.3 (mean/min/max distance M-T in % of the diagonal), one row per cell, each value beside the\n"
    "           published one (--published, default experiments/data/thesis_tables.json). CSV puts the three\n"
    "           tables side by side in one. --no-min-distance skips reading the meshes for the min distance.\n"
    "  compare: one row per strategy combination (the sweep's \"vary\" values): success rate, min/median of\n"
    "           min SJ, mean SJ, min dihedral, Hausdorff max/mean, median time.\n"
    "Writes to stdout unless -o FILE. Exit: 0 ok, 2 bad usage or not a results folder.";

}  // namespace

int cmd_table(const CommandArgs& argv) {
  Args args(argv, {"--kind", "--format", "-o", "--output", "--published"}, {"--no-min-distance"});
  if (args.flag("--help")) { std::cout << kUsage << "\n"; return kExitOk; }
  args.expect_positionals(1, 1, kUsage);
  const std::string kind = args.value("--kind", "thesis");
  const std::string format = args.value("--format", "md");
  if (kind != "thesis" && kind != "compare") throw InputError("--kind " + kind + ": expected thesis or compare");
  if (format != "md" && format != "csv") throw InputError("--format " + format + ": expected md or csv");
  const SweepResults results = read_results(args.positionals()[0]);

  std::vector<TextTable> tables;
  if (kind == "thesis") {
    const PublishedTables published = load_published_tables(args.value("--published", default_published_tables_path()));
    ThesisTableOptions options;
    options.compute_min_distance = !args.flag("--no-min-distance");
    tables = thesis_tables(results, published, options);
  } else {
    tables = {compare_table(results)};
  }
  const std::string text = format == "md" ? to_markdown(tables) : to_csv(tables.size() == 1 ? tables[0] : merge_columns(tables, 1));
  const std::string out = args.value("-o", args.value("--output"));
  if (out.empty()) std::cout << text;
  else write_file_atomically(out, [&](std::ostream& s) { s << text; });
  return kExitOk;
}

}  // namespace advol
