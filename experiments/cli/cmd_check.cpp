// Placeholder until the subcommand is implemented.
#include <iostream>

#include "experiments/cli/commands.h"
#include "experiments/cli/exit_codes.h"

namespace advol {

int cmd_check(const CommandArgs&) {
  std::cerr << "advol check: not implemented yet\n";
  return kExitInternal;
}

}  // namespace advol
