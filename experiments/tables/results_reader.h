#pragma once
// Reads a sweep's results folder (RESULTS/sweep.json and the cell folders it lists) without running
// anything: the input of `advol table` and the same layout `advol report` reads in Python.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace advol {

struct CellResult {
  std::string id;
  std::string model;        // as in the sweep file
  std::string model_path;   // absolute
  std::string model_name;   // file stem, e.g. "sphere"
  std::string dir;          // absolute cell folder
  nlohmann::json overrides; // {} without "vary"
  std::string label;        // the overrides that differ between cells, e.g. "smoother.name=quality"
  nlohmann::json run;       // run.json, null if the cell never started
  nlohmann::json summary;   // summary.json, null if the cell has no result
  // "converged", "not_converged", "failed", "timeout", "running" (or interrupted), "not run".
  std::string status;
  bool done() const { return (status == "converged" || status == "not_converged") && summary.is_object(); }
};

struct SweepResults {
  std::string dir;
  std::vector<CellResult> cells;  // in sweep order
  // Override keys whose value differs between cells, and the ones that every cell shares.
  std::vector<std::string> varying_keys;
  nlohmann::json common_overrides = nlohmann::json::object();
};

// InputError if `dir` has no sweep.json.
SweepResults read_results(const std::string& dir);

// The number at a key path, e.g. json_number(summary, {"scaled_jacobian", "min"}); NaN if absent.
double json_number(const nlohmann::json& j, std::initializer_list<const char*> path);

// "converged", "stopped: iteration cap", "failed (exit 2): ...", "timeout", "interrupted", "not run".
std::string status_text(const CellResult& cell);

}  // namespace advol
