#include "experiments/cli/commands.h"

namespace advol {

const std::vector<Command>& all_commands() {
  static const std::vector<Command> commands = {
      {"check", cmd_check, "validate a surface (closed, manifold, oriented, genus 0, no self-intersection)"},
      {"quality", cmd_quality, "quality and fidelity metrics of a tet mesh"},
      {"convert", cmd_convert, "convert between surface and tet mesh formats"},
      {"mesh", cmd_mesh, "tet-mesh a surface by advancing volumes"},
      {"list", cmd_list, "list the strategies advol knows"},
  };
  return commands;
}

}  // namespace advol
