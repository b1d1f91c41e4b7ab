#include "experiments/tables/results_reader.h"

#include <filesystem>
#include <limits>
#include <set>

#include "core/io/input_error.h"
#include "experiments/sweep/run_record.h"
#include "experiments/sweep/sweep_spec.h"
#include "experiments/tables/text_table.h"

namespace advol {
namespace fs = std::filesystem;

SweepResults read_results(const std::string& dir) {
  SweepResults out;
  out.dir = fs::absolute(dir).lexically_normal().string();
  const std::string sweep_path = (fs::path(out.dir) / "sweep.json").string();
  const nlohmann::json sweep = read_json_if_exists(sweep_path);
  if (!sweep.is_object() || !sweep.contains("cells") || !sweep["cells"].is_array())
    throw file_error(dir, "not a sweep results folder (no valid sweep.json; run advol sweep first)");
  for (const auto& c : sweep["cells"]) {
    CellResult cell;
    cell.id = c.value("id", "");
    cell.model = c.value("model", "");
    cell.model_path = c.value("model_path", cell.model);
    cell.model_name = model_stem(cell.model);
    cell.dir = (fs::path(out.dir) / c.value("folder", "")).string();
    cell.overrides = c.value("overrides", nlohmann::json::object());
    cell.run = read_run_record(cell.dir);
    cell.summary = read_json_if_exists(cell_file(cell.dir, cell_files::kSummary));
    cell.status = cell.run.is_object() ? cell.run.value("status", "not run") : "not run";
    // A summary left from an attempt that did not finish is not a result.
    if (!is_final_status(cell.status)) cell.summary = nullptr;
    out.cells.push_back(std::move(cell));
  }
  // Labels name only what tells cells apart; with a single combination, all of its overrides.
  std::set<std::string> keys;
  for (const auto& c : out.cells)
    for (auto it = c.overrides.begin(); it != c.overrides.end(); ++it) keys.insert(it.key());
  for (const auto& key : keys) {
    const nlohmann::json first = out.cells.front().overrides.value(key, nlohmann::json());
    bool same = true;
    for (const auto& c : out.cells) same = same && c.overrides.value(key, nlohmann::json()) == first;
    if (same) out.common_overrides[key] = first;
    else out.varying_keys.push_back(key);
  }
  for (auto& c : out.cells) {
    nlohmann::json shown = nlohmann::json::object();
    for (const auto& key : out.varying_keys)
      if (c.overrides.contains(key)) shown[key] = c.overrides[key];
    c.label = overrides_label(out.varying_keys.empty() ? c.overrides : shown);
  }
  return out;
}

double json_number(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* node = &j;
  for (const char* key : path) {
    if (!node->is_object() || !node->contains(key)) return std::numeric_limits<double>::quiet_NaN();
    node = &(*node)[key];
  }
  return node->is_number() ? node->get<double>() : std::numeric_limits<double>::quiet_NaN();
}

std::string status_text(const CellResult& cell) {
  if (cell.status == "converged") return "converged";
  if (cell.status == "not_converged") {
    const std::string reason = cell.summary.is_object() ? cell.summary.value("stop_reason", "") : "";
    return "stopped: " + (reason.empty() ? std::string("limit") : reason);
  }
  if (cell.status == "failed") {
    std::string text = "failed";
    if (cell.run.contains("exit_code") && cell.run["exit_code"].is_number())
      text += " (exit " + std::to_string(cell.run["exit_code"].get<int>()) + ")";
    if (cell.run.contains("signal")) text += " " + cell.run["signal"].get<std::string>();
    return text;
  }
  if (cell.status == "running") return "interrupted";
  if (cell.status == "timeout" && cell.run.contains("timeout_seconds") && cell.run["timeout_seconds"].is_number())
    return "timeout (" + format_fixed(cell.run["timeout_seconds"].get<double>(), 0) + " s)";
  return cell.status;
}

}  // namespace advol
