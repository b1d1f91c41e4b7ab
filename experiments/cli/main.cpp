// The advol command-line tool: dispatches to one subcommand, maps errors to exit codes.
#include <exception>
#include <iostream>

#include "core/io/input_error.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/exit_codes.h"

namespace {

void print_usage() {
  std::cout << "advol " << ADVOL_VERSION << " - tetrahedral meshing by advancing volumes\n\n"
            << "usage: advol COMMAND [ARGS...]   (advol COMMAND --help for details)\n\ncommands:\n";
  for (const auto& c : advol::all_commands()) std::cout << "  " << c.name << "\t" << c.summary << "\n";
  std::cout << "\nexit codes: 0 ok, 1 internal error, 2 bad input or usage, 3 not converged (valid mesh written)\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  if (argc < 2) { print_usage(); return advol::kExitBadInput; }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") { print_usage(); return advol::kExitOk; }
  if (name == "--version") { std::cout << "advol " << ADVOL_VERSION << "\n"; return advol::kExitOk; }
  const advol::CommandArgs args(argv + 2, argv + argc);
  for (const auto& c : advol::all_commands()) {
    if (name != c.name) continue;
    try {
      return c.run(args);
    } catch (const advol::InputError& e) {
      std::cerr << "advol " << name << ": error: " << e.what() << "\n";
      return advol::kExitBadInput;
    } catch (const std::bad_alloc&) {
      std::cerr << "advol " << name << ": internal error: out of memory\n";
      return advol::kExitInternal;
    } catch (const std::exception& e) {
      std::cerr << "advol " << name << ": internal error: " << e.what() << "\n";
      return advol::kExitInternal;
    }
  }
  std::cerr << "advol: unknown command '" << name << "' (advol --help lists them)\n";
  return advol::kExitBadInput;
}
