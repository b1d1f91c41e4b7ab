#pragma once
// One function per subcommand of the advol tool, each in its own cmd_*.cpp. `args` excludes the
// program and subcommand names. Each returns an ExitCode and throws InputError for bad input.
#include <string>
#include <vector>

namespace advol {

using CommandArgs = std::vector<std::string>;

int cmd_check(const CommandArgs& args);
int cmd_quality(const CommandArgs& args);
int cmd_convert(const CommandArgs& args);
int cmd_mesh(const CommandArgs& args);
int cmd_list(const CommandArgs& args);
int cmd_sweep(const CommandArgs& args);
int cmd_run_cell(const CommandArgs& args);
int cmd_table(const CommandArgs& args);
int cmd_report(const CommandArgs& args);

struct Command {
  const char* name;
  int (*run)(const CommandArgs&);
  const char* summary;
};
const std::vector<Command>& all_commands();

}  // namespace advol
