#pragma once
// The exit codes of the advol tool (documented in README.md).
namespace advol {
enum ExitCode : int {
  kExitOk = 0,
  kExitInternal = 1,      // a bug: an exception that is not the user's fault, an invalid result
  kExitBadInput = 2,      // bad input file, config or usage; or `check` found the surface invalid
  kExitNotConverged = 3,  // ran, hit a limit (iterations, time, tets, SIGINT); a valid mesh was written
};
}  // namespace advol
