#pragma once
// Child processes for the sweep and the report: fork/exec with stdout+stderr sent to a log file
// (or inherited), in their own process group so that a timeout can stop all of it, and optionally
// tied to the parent's life (PR_SET_PDEATHSIG) so a killed sweep leaves no orphan cells behind.
#include <sys/types.h>

#include <string>
#include <vector>

namespace advol {

struct SpawnOptions {
  std::string log_path;          // empty: inherit stdout and stderr
  bool die_with_parent = false;  // SIGKILL the child when the parent dies
  bool own_process_group = true;
};

// Starts argv[0] (an absolute path) with argv. Throws std::runtime_error if fork or the log fails;
// an exec failure shows as exit code 127 with the reason in the log.
pid_t spawn_process(const std::vector<std::string>& argv, const SpawnOptions& options);

struct ChildExit {
  bool exited = false;  // normal exit: `code` is valid
  int code = 0;
  int signal = 0;       // killed by this signal
  // The shell's convention: the exit code, or 128 + signal.
  int shell_code() const { return exited ? code : 128 + signal; }
};

// Non-blocking: true (and *out filled) if the child has ended.
bool poll_child(pid_t pid, ChildExit* out);
// Blocking.
ChildExit wait_child(pid_t pid);
// Sends `signal` to the child's process group (or to the child alone if it has none).
void signal_child(pid_t pid, int signal);

}  // namespace advol
