#pragma once
// One row per strategy combination (cells grouped by their overrides), over the models of a sweep:
// success rate, min and median of the per-run min SJ, mean SJ, worst min dihedral, Hausdorff max and
// mean, median time. Statistics are over the cells with a result; success counts converged cells.
#include "experiments/tables/results_reader.h"
#include "experiments/tables/text_table.h"

namespace advol {

TextTable compare_table(const SweepResults& results);

}  // namespace advol
