#pragma once
// The step after the worst-tet relaxation (core/advance/worst_tet_relaxation.h) for the tets it left
// under the floors: moving their vertices cannot lift a tet whose four vertices all lie on M's
// boundary where the boundary is nearly flat (measured on bone at l = 0.5%: scaled Jacobian 0.090,
// four vertices on T, one face on the boundary), since each vertex may only slide along T. Such a
// tet has an edge through the interior; splitting it there adds an interior vertex, which then moves
// freely.
//
// For each tet under the floors, in slot order: its interior edges (not on M's boundary), longest
// first, are split at the midpoint and the new vertex and the tets around it relaxed (max-min, the
// relaxation's compass search); the split is kept if the worst tet of the neighbourhood (every tet
// sharing a vertex with a tet that shares a vertex with the edge's shell) is better against the
// floors than before and no more of its tets are under them; otherwise the mesh is put back and the
// next edge tried. M's boundary never changes. Deterministic. Nothing is tried where more than
// `max_tets` tets are under the floors: each try copies the mesh to put it back, and such a mesh is
// not a few stragglers (the Laplacian smoother's speck of bone at l = 4% has 1254 of its 1657 tets
// under them; trying them all took over 15 minutes, the worst 32 alone 41 s, for 2 kept splits).
#include "core/advance/move_guard.h"
#include "core/advance/worst_tet_relaxation.h"
#include "core/interfaces/target_queries.h"
#include "core/mesh/tet_mesh.h"

namespace advol {

struct WorstTetSplitStats {
  long long tets_under_floors_before = 0, tets_under_floors_after = 0;
  long long splits = 0;  // kept
  long long put_back = 0;  // splits tried and undone
  bool skipped = false;     // too many tets under the floors: none tried
};

WorstTetSplitStats split_worst_tets(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest,
                                    const WorstTetRelaxation& relaxation, int max_tets = 32);

}  // namespace advol
