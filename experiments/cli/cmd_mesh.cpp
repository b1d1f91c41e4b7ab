// advol mesh SURFACE -o OUT [--config FILE.json] [--set key=value ...] [--metrics FILE] [--quiet]
#include <iomanip>
#include <iostream>

#include "core/io/input_error.h"
#include "experiments/cli/args.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/exit_codes.h"
#include "experiments/config/default_config.h"
#include "experiments/config/mesh_config.h"
#include "experiments/run/mesh_run.h"

namespace advol {
namespace {

const char* kUsage =
    "advol mesh SURFACE -o OUT.{mesh,vtu,msh} [--config FILE.json] [--set key=value ...]\n"
    "           [--metrics FILE.jsonl] [--summary FILE.json] [--quiet]\n"
    "Tet-meshes the closed genus-0 SURFACE by advancing volumes. Writes OUT, OUT-stem.config.json (the\n"
    "resolved config), OUT-stem.metrics.jsonl (one row per iteration) and OUT-stem.summary.json.\n"
    "Without --config it runs advol's default, configs/default.json (built in).\n"
    "--set overrides one config key, e.g. --set limits.max_iterations=50, or a whole\n"
    "strategy: --set 'smoother={\"name\": \"laplacian\"}' (one strategy's options are unknown keys to another).\n"
    "Exit: 0 converged, 3 stopped by a limit (a valid mesh is still written), 2 bad input, 1 internal error.";

void print_summary(const nlohmann::json& s) {
  const auto& dist = s["distance_percent_of_diagonal"];
  std::cout << std::setprecision(4)
            << "converged:        " << (s["converged"].get<bool>() ? "true" : "false") << " (" << s["stop_reason"].get<std::string>() << ")\n"
            << "iterations:       " << s["iterations"] << "\n"
            << "time:             " << s["seconds"].get<double>() << " s\n"
            << "vertices / tets:  " << s["vertices"] << " / " << s["tets"] << "\n"
            << "inverted tets:    " << s["inverted_tets"] << "\n"
            << "scaled Jacobian:  min " << s["scaled_jacobian"]["min"].get<double>() << "  mean "
            << s["scaled_jacobian"]["mean"].get<double>() << "\n"
            << "min dihedral:     " << s["min_dihedral_deg"].get<double>() << " deg\n"
            << "volume filled:    " << 100.0 * s["fill_fraction"].get<double>() << " %\n"
            << "Hausdorff:        " << dist["hausdorff"].get<double>() << " % of diagonal (mean M->T "
            << dist["mesh_to_target_mean"].get<double>() << " %, T->M " << dist["target_to_mesh_mean"].get<double>() << " %)\n"
            << "output:           " << s["output"].get<std::string>() << "\n";
}

}  // namespace

int cmd_mesh(const CommandArgs& argv) {
  Args args(argv, {"-o", "--output", "--config", "--set", "--metrics", "--summary"}, {"--quiet"});
  if (args.flag("--help")) { std::cout << kUsage << "\n"; return kExitOk; }
  args.expect_positionals(1, 1, kUsage);
  MeshRunPaths paths;
  paths.surface = args.positionals()[0];
  paths.output = args.value("-o", args.value("--output"));
  if (paths.output.empty()) throw InputError("missing -o OUT (see advol mesh --help)");
  paths.metrics = args.value("--metrics");
  paths.summary = args.value("--summary");
  paths.complete();

  nlohmann::json config_json = args.has("--config") ? load_json_file(args.value("--config")) : default_mesh_config_json();
  for (const auto& s : args.values("--set")) apply_override(config_json, s);
  const MeshConfig config = parse_mesh_config(config_json);

  MeshRunOptions options;
  options.quiet = args.flag("--quiet");
  options.progress = &std::cerr;
  install_interrupt_handler();
  const MeshRunOutcome outcome = run_mesh(paths, config, options);
  if (!options.quiet) print_summary(outcome.summary);
  return outcome.converged ? kExitOk : kExitNotConverged;
}

}  // namespace advol
