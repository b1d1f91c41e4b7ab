#pragma once
// `advol run-cell CELLDIR`: runs the one meshing run a cell folder describes (cell.json: model and
// timeout; config.json: the resolved config) with run_mesh, writing its outputs into the folder and
// run.json before (status "running") and after (the final status). A SIGTERM (timeout of the sweep,
// of `timeout`, or of Slurm) is recorded as status "timeout" when the cell's time is up.
#include <iosfwd>
#include <string>

namespace advol {

// Returns the exit code of `advol mesh` (0 converged, 3 not converged). A bad folder or a bad run
// throws (InputError -> 2, else 1) after recording status "failed" when the folder allows it.
int run_cell(const std::string& cell_dir, std::ostream& progress);

}  // namespace advol
