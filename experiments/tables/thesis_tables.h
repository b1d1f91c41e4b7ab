#pragma once
// The thesis's Tables 4.1 (iterations, time), 4.2 (scaled Jacobian) and 4.3 (distance M-T) for the
// cells of a results folder, each measured value beside the published one where the thesis has it.
// One row per cell (the model name, plus the overrides when a model has several cells).
#include <vector>

#include "experiments/tables/published_values.h"
#include "experiments/tables/results_reader.h"
#include "experiments/tables/text_table.h"

namespace advol {

struct ThesisTableOptions {
  // Min distance is read from each cell's mesh.mesh and model (a few seconds for big meshes);
  // false leaves that column "-".
  bool compute_min_distance = true;
};

// Tables 4.1, 4.2, 4.3 (in this order, same rows).
std::vector<TextTable> thesis_tables(const SweepResults& results, const PublishedTables& published,
                                     const ThesisTableOptions& options = {});

}  // namespace advol
