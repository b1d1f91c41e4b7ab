#pragma once
// Quality-driven flips: around every tet whose mean ratio is below a threshold, try the 3-2 flip of
// each of its edges that has three tets, the 4-4 flips (both diagonals) of edges with four, with
// edge_removal the removal of edges with 5 to 7 (their link polygon triangulated for the best worst
// tet, flip_edge_removal in core/ops/flips.h), and the 2-3 flip of each interior face; apply the
// first whose new tets have a better minimum mean ratio than the tets they replace. Boundary faces are never touched, so M's boundary keeps its shape.
// Deterministic: tets in slot order, edges and faces in local order.
#include <vector>

#include "core/mesh/tet_mesh.h"
#include "core/mesh/change_snapshot.h"

namespace advol {

struct QualityFlipOptions {
  double threshold = 0.3;   // tets with mean ratio below this are worked on
  int max_passes = 3;       // a pass that flips nothing ends the loop early
  double min_gain = 1e-3;   // required improvement of the minimum mean ratio
  bool edge_removal = false;  // also remove edges with 5 to 7 tets
  // Floors every new tet of a flip must reach (0: none): a flip that lifts its worst mean ratio may
  // still leave a tet with a smaller scaled Jacobian or dihedral angle than any in the mesh.
  double min_scaled_jacobian = 0;
  double min_dihedral_deg = 0;
};

struct QualityFlipStats {
  long long passes = 0, flips_32 = 0, flips_23 = 0, flips_44 = 0, edge_removals = 0;
  long long remembered = 0;  // fruitless tries of the last call taken as standing (QualityFlipMemory)
  long long total() const { return flips_32 + flips_23 + flips_44 + edge_removals; }
};

// What a call leaves for the next one on the same mesh (the loop flips after every advance): the tets
// whose try found no flip and still stood so when it ended, and a snapshot of the mesh then. The next
// call does not try such a tet again while the stars of its four vertices are unchanged (a try looks
// at nothing else), so its outcome is the same as without the memory.
struct QualityFlipMemory {
  ChangeSnapshot snapshot;  // flips depend on positions and topology alone
  double threshold = -1, min_gain = -1;  // what the tries were made with
  bool edge_removal = false;
  double min_scaled_jacobian = 0, min_dihedral_deg = 0;
  std::vector<int> fruitless;  // tet slots
};

QualityFlipStats improve_by_flips(TetMesh& mesh, const QualityFlipOptions& options = {},
                                  QualityFlipMemory* memory = nullptr);

}  // namespace advol
