// advol list: the strategies a config can name, per family.
#include <iostream>

#include "experiments/cli/args.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/exit_codes.h"
#include "strategies/registry.h"

namespace advol {

int cmd_list(const CommandArgs& argv) {
  Args args(argv, {}, {"--json"});
  if (args.flag("--help")) {
    std::cout << "advol list [--json]\nLists the strategies, by family, that configs can name.\n";
    return kExitOk;
  }
  args.expect_positionals(0, 0, "advol list [--json]");
  if (args.flag("--json")) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& s : known_strategies())
      out.push_back({{"family", s.family}, {"name", s.name}, {"description", s.description}});
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  }
  std::string family;
  for (const auto& s : known_strategies()) {
    if (s.family != family) { family = s.family; std::cout << family << ":\n"; }
    std::cout << "  " << s.name << "\t" << s.description << "\n";
  }
  return kExitOk;
}

}  // namespace advol
