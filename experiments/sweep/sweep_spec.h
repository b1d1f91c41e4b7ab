#pragma once
// A sweep file and its expansion into cells.
//
//   {"base": {config} or "path/to/config.json" (relative to the sweep file),
//    "models": ["../meshes/duck.obj", "/abs/sphere.obj", "../meshes/*.obj", ...],
//    "exclude": ["bad_*", "angel2.obj"],            (optional; globs on the file name)
//    "vary": {"smoother.name": ["laplacian"], "target_edge_length": [0.02, 0.04]},   (optional)
//    "timeout_seconds": 600}                         (optional; per cell, 0 = none)
//
// Cells are the cartesian product models x vary (vary keys in sorted order). Every cell's config is
// base + its overrides (apply_override), validated by parse_mesh_config, so a bad sweep is an
// InputError before any cell runs. Relative model paths and globs are resolved against the sweep
// file's folder; the id hashes the path as written (after glob expansion), so ids do not depend on
// where the repository is checked out.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace advol {

struct SweepCell {
  std::string id;            // short hex hash of {model, config}
  std::string model;         // as the sweep file spells it (a glob replaced by the matched path)
  std::string model_path;    // absolute
  nlohmann::json overrides;  // {"smoother.name": "laplacian", ...}; {} without "vary"
  nlohmann::json config;     // MeshConfig::resolved() of base + overrides
  std::string folder_name;   // "<model stem>-<id>", under RESULTS/cells/
};

struct Sweep {
  std::string file;           // absolute path of the sweep file ("" when expanded from JSON)
  nlohmann::json base;        // the base config object, before overrides
  double timeout_seconds = 0; // per-cell wall limit, 0 = none
  std::vector<SweepCell> cells;
  // The expanded cell list, as written to RESULTS/sweep.json.
  nlohmann::json to_json() const;
};

// Reads and expands a sweep file.
Sweep load_sweep(const std::string& path);

// Expands a sweep given as JSON; relative paths are relative to `folder`; `source` names the sweep in
// error messages.
Sweep expand_sweep(const nlohmann::json& spec, const std::string& folder, const std::string& source);

// "a=1, b=x" for {"a": 1, "b": "x"}; "(base)" for {}.
std::string overrides_label(const nlohmann::json& overrides);

// File name without folder and extension, with characters unsafe in folder names replaced by '_'.
std::string model_stem(const std::string& path);

}  // namespace advol
