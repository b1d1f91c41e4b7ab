#include "experiments/sweep/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace advol {
namespace {

void write_all(int fd, const char* text) {
  size_t left = std::strlen(text);
  while (left > 0) {
    const ssize_t n = ::write(fd, text, left);
    if (n <= 0) return;
    text += n;
    left -= static_cast<size_t>(n);
  }
}

ChildExit decode(int status) {
  ChildExit e;
  if (WIFEXITED(status)) { e.exited = true; e.code = WEXITSTATUS(status); }
  else if (WIFSIGNALED(status)) { e.signal = WTERMSIG(status); }
  return e;
}

}  // namespace

pid_t spawn_process(const std::vector<std::string>& argv, const SpawnOptions& options) {
  if (argv.empty()) throw std::logic_error("spawn_process: empty argv");
  // Everything the child needs is prepared before fork: after fork only async-signal-safe calls.
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  int log_fd = -1;
  if (!options.log_path.empty()) {
    log_fd = ::open(options.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log_fd < 0) throw std::runtime_error(options.log_path + ": cannot open log: " + std::strerror(errno));
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int err = errno;
    if (log_fd >= 0) ::close(log_fd);
    throw std::runtime_error(std::string("fork failed: ") + std::strerror(err));
  }
  if (pid == 0) {
    if (options.own_process_group) ::setpgid(0, 0);
    if (options.die_with_parent) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(128 + SIGKILL);  // the parent died before prctl
    }
    // Restore default dispositions and an empty mask: the sweep's own handlers must not leak in.
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    if (log_fd >= 0) {
      ::dup2(log_fd, STDOUT_FILENO);
      ::dup2(log_fd, STDERR_FILENO);
      const int null_fd = ::open("/dev/null", O_RDONLY);
      if (null_fd >= 0) ::dup2(null_fd, STDIN_FILENO);
    }
    ::execv(args[0], args.data());
    write_all(STDERR_FILENO, "cannot execute ");
    write_all(STDERR_FILENO, args[0]);
    write_all(STDERR_FILENO, ": ");
    write_all(STDERR_FILENO, std::strerror(errno));
    write_all(STDERR_FILENO, "\n");
    ::_exit(127);
  }
  if (options.own_process_group) ::setpgid(pid, pid);  // also here, so there is no race with kill
  if (log_fd >= 0) ::close(log_fd);
  return pid;
}

bool poll_child(pid_t pid, ChildExit* out) {
  int status = 0;
  pid_t r;
  do { r = ::waitpid(pid, &status, WNOHANG); } while (r < 0 && errno == EINTR);
  if (r == 0) return false;
  if (r < 0) { *out = ChildExit{}; out->signal = 0; out->exited = true; out->code = 127; return true; }  // already reaped
  *out = decode(status);
  return true;
}

ChildExit wait_child(pid_t pid) {
  int status = 0;
  pid_t r;
  do { r = ::waitpid(pid, &status, 0); } while (r < 0 && errno == EINTR);
  if (r < 0) { ChildExit e; e.exited = true; e.code = 127; return e; }
  return decode(status);
}

void signal_child(pid_t pid, int signal) {
  if (::kill(-pid, signal) != 0) ::kill(pid, signal);
}

}  // namespace advol
