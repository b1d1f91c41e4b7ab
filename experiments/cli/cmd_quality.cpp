// Placeholder until the subcommand is implemented.
#include <iostream>

#include "experiments/cli/commands.h"
#include "experiments/cli/exit_codes.h"

namespace advol {

int cmd_quality(const CommandArgs&) {
  std::cerr << "advol quality: not implemented yet\n";
  return kExitInternal;
}

}  // namespace advol
