#include "experiments/cli/commands.h"

namespace advol {

const std::vector<Command>& all_commands() {
  static const std::vector<Command> commands = {
      {"check", cmd_check, "validate a surface (closed, manifold, oriented, genus 0, no self-intersection)"},
      {"quality", cmd_quality, "quality and fidelity metrics of a tet mesh"},
      {"convert", cmd_convert, "convert between surface and tet mesh formats"},
      {"mesh", cmd_mesh, "tet-mesh a surface by advancing volumes"},
      {"list", cmd_list, "list the strategies advol knows"},
      {"sweep", cmd_sweep, "run every cell of a sweep (models x config variations) into a results folder"},
      {"run-cell", cmd_run_cell, "run one prepared cell folder of a sweep (for GNU parallel / Slurm)"},
      {"table", cmd_table, "thesis Tables 4.1-4.3 or a strategy comparison from a sweep's results"},
      {"report", cmd_report, "plots (PNG) and index.html from a sweep's results"},
  };
  return commands;
}

}  // namespace advol
