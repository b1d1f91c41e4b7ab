#pragma once
// One meshing run, end to end: read and validate T, build the target queries and strategies from the
// config, run advancing volumes with per-iteration metrics and progress, validate the result, and write
// the mesh, the resolved config, the metrics and the summary (all atomically).
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>

#include "experiments/config/mesh_config.h"

namespace advol {

struct MeshRunPaths {
  std::string surface;
  std::string output;        // .mesh, .vtu or .msh
  std::string metrics;       // JSON Lines; default OUTPUT-stem.metrics.jsonl
  std::string summary;       // default OUTPUT-stem.summary.json
  std::string config_out;    // default OUTPUT-stem.config.json
  // Fills the defaults from `output`.
  void complete();
};

struct MeshRunOptions {
  bool quiet = false;
  std::ostream* progress = nullptr;  // progress lines (stderr by default)
};

struct MeshRunOutcome {
  bool converged = false;
  nlohmann::json summary;
};

// Throws InputError for a bad surface or config; std::runtime_error / logic_error for internal errors
// (an invalid final mesh is one, and nothing is written then).
MeshRunOutcome run_mesh(const MeshRunPaths& paths, const MeshConfig& config, const MeshRunOptions& options);

// Set by SIGINT: the running loop stops after the current iteration and writes what it has.
void install_interrupt_handler();
bool interrupt_requested();

}  // namespace advol
