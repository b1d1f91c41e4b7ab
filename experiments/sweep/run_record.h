#pragma once
// The files of one cell folder and its run.json, the record of where a cell stands:
//   {"status": "running" | "converged" | "not_converged" | "failed" | "timeout",
//    "cell_id", "model", "advol_version", "build_type", "threads", "host", "pid",
//    "start", "end", "exit_code", ...}
// run.json is always replaced atomically, so a reader sees either the old record or the new one.
#include <nlohmann/json.hpp>
#include <string>

namespace advol {

namespace cell_files {
inline constexpr const char* kConfig = "config.json";     // the cell's config (written by the sweep)
inline constexpr const char* kCell = "cell.json";         // id, model, overrides, timeout
inline constexpr const char* kRun = "run.json";
inline constexpr const char* kMetrics = "metrics.jsonl";
inline constexpr const char* kSummary = "summary.json";
inline constexpr const char* kLog = "log.txt";
inline constexpr const char* kMesh = "mesh.mesh";
inline constexpr const char* kRunConfig = "config.resolved.json";  // run_mesh's resolved config
}  // namespace cell_files

std::string cell_file(const std::string& cell_dir, const char* name);

// Final statuses are the ones a finished run writes; a cell is done iff run.json holds one of them
// and summary.json exists.
bool is_final_status(const std::string& status);
bool cell_is_done(const std::string& cell_dir);

// run.json's content, or null when it is missing or unreadable.
nlohmann::json read_run_record(const std::string& cell_dir);
void write_run_record(const std::string& cell_dir, const nlohmann::json& record);

// True if a "running" record names a process on this host that is alive and is an advol run-cell of
// this folder (so a re-run must not start the cell twice). A record from another host counts as dead.
bool run_is_live(const nlohmann::json& record, const std::string& cell_dir);

// Facts about this process for run.json.
std::string now_utc_iso8601();
std::string host_name();
std::string build_type();   // "release" (NDEBUG) or "debug"
int default_thread_count();

// The absolute path of the running executable (/proc/self/exe).
std::string self_executable();

// Reads a whole JSON file; null if missing; InputError naming the file if it is not valid JSON.
nlohmann::json read_json_if_exists(const std::string& path);

}  // namespace advol
