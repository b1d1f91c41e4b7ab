#include "experiments/sweep/run_record.h"

#include "experiments/config/mesh_config.h"

#include <signal.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <chrono>
#include <cerrno>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/io/atomic_file.h"
#include "core/io/input_error.h"

namespace advol {
namespace fs = std::filesystem;

std::string cell_file(const std::string& cell_dir, const char* name) { return (fs::path(cell_dir) / name).string(); }

bool is_final_status(const std::string& status) { return status == "converged" || status == "not_converged"; }

nlohmann::json read_json_if_exists(const std::string& path) {
  if (!std::ifstream(path, std::ios::binary)) return nullptr;
  return load_json_file(path);
}

nlohmann::json read_run_record(const std::string& cell_dir) {
  try {
    nlohmann::json record = read_json_if_exists(cell_file(cell_dir, cell_files::kRun));
    return record.is_object() ? record : nlohmann::json();
  } catch (const InputError&) {
    return nullptr;  // atomic writes make this impossible short of disk damage; treat as never run
  }
}

bool cell_is_done(const std::string& cell_dir) {
  const nlohmann::json record = read_run_record(cell_dir);
  return !record.is_null() && is_final_status(record.value("status", "")) &&
         fs::is_regular_file(cell_file(cell_dir, cell_files::kSummary));
}

void write_run_record(const std::string& cell_dir, const nlohmann::json& record) {
  write_file_atomically(cell_file(cell_dir, cell_files::kRun), [&](std::ostream& s) { s << record.dump(2) << "\n"; });
}

bool run_is_live(const nlohmann::json& record, const std::string& cell_dir) {
  if (!record.is_object() || record.value("status", "") != "running") return false;
  if (record.value("host", "") != host_name()) return false;
  const long pid = record.value("pid", 0L);
  if (pid <= 0 || pid == static_cast<long>(::getpid())) return false;
  if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno != EPERM) return false;
  // The pid may have been reused: require its command line to be a run-cell of this very folder.
  std::ifstream in("/proc/" + std::to_string(pid) + "/cmdline", std::ios::binary);
  std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string folder = fs::path(cell_dir).filename().string();
  return cmdline.find("run-cell") != std::string::npos && cmdline.find(folder) != std::string::npos;
}

std::string now_utc_iso8601() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const long ms = static_cast<long>(std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000);
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char seconds[32];  // strftime bounds the date's fields, which snprintf's %d could not promise
  std::strftime(seconds, sizeof seconds, "%Y-%m-%dT%H:%M:%S", &tm);
  const char millis[] = {'.', char('0' + ms / 100), char('0' + ms / 10 % 10), char('0' + ms % 10), 'Z', '\0'};
  return std::string(seconds) + millis;
}

std::string host_name() {
  char buffer[256] = {0};
  if (::gethostname(buffer, sizeof buffer - 1) != 0) return "unknown";
  return buffer;
}

std::string build_type() {
#ifdef NDEBUG
  return "release";
#else
  return "debug";
#endif
}

int default_thread_count() { return tbb::this_task_arena::max_concurrency(); }

std::string self_executable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot read /proc/self/exe: " + ec.message());
  return p.string();
}

}  // namespace advol
