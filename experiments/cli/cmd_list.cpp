// Placeholder until the subcommand is implemented.
#include <iostream>

#include "experiments/cli/commands.h"
#include "experiments/cli/exit_codes.h"

namespace advol {

int cmd_list(const CommandArgs&) {
  std::cerr << "advol list: not implemented yet\n";
  return kExitInternal;
}

}  // namespace advol
