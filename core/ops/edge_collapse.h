#pragma once
// Half-edge collapse: vertex `remove` merges into vertex `keep`, which stays where it is. Every tet
// around both disappears; every other tet around `remove` takes `keep` in its place. The inverse of
// an edge split, and the operator that lets a mesh get coarser where earlier splits made it too fine.
//
// Topology: accepted only if the link condition holds on M closed by a cone over its boundary (a
// virtual vertex joined to every boundary face), Lk(keep) ∩ Lk(remove) = Lk(keep remove) at the
// vertex, edge and triangle level (Dey, Edelsbrunner et al. 1999). On the closed complex this single
// test also rules out pinching the boundary: two boundary vertices joined by an interior edge, or a
// boundary edge whose collapse would fold two boundary faces onto each other.
// Geometry: every new tet must have orient3d > 0 (exact).
//
// A collapse that removes a boundary vertex re-triangulates M's boundary: only allowed when `keep`
// is on the boundary too (an interior `keep` would drag the boundary inwards), and checking the new
// boundary faces against the rest of the boundary and against T is the caller's job, as for a vertex
// move. Collapsing onto `keep` whose other tets are untouched, with the boundary unchanged, positive
// tets keep M an embedding.
//
// Attributes: `keep` keeps its own vertex values; each new tet copies the per-tet values of the tet it
// came from. `remove` is left without tets (TetMesh::compact() drops it).
// Cost: the stars of both vertices.
#include <vector>

#include "core/mesh/tet_mesh.h"
#include "core/ops/op_result.h"

namespace advol {

// The tets a collapse would replace and the ones it would put in their place; nothing is changed.
struct CollapsePlan {
  OpRefusal refusal = OpRefusal::kNone;
  std::vector<int> old_tets;  // the star of `remove`
  std::vector<Tet> new_tets;  // old tets without `keep`, with `remove` replaced by `keep`
  std::vector<int> parent;    // new_tets[k] comes from old_tets[parent[k]]
  bool feasible() const { return refusal == OpRefusal::kNone; }
};

CollapsePlan plan_edge_collapse(const TetMesh& mesh, int keep, int remove);

// Whether the two ends lie on M's boundary, for callers that know it already (a pass over many edges
// computes it once per vertex).
struct CollapseEnds {
  bool keep_on_boundary = false;
  bool remove_on_boundary = false;
};
// plan_edge_collapse without the link condition, its costly part: for callers that rank many
// candidates by geometry and then test only the winner with collapse_keeps_manifold(mesh, keep,
// remove, plan). A plan from here must not be applied before that test passes. `star_of_remove` is
// mesh.vertex_star(remove), which such callers have found already.
CollapsePlan plan_edge_collapse_geometry(const TetMesh& mesh, int keep, int remove, CollapseEnds ends,
                                         const std::vector<int>& star_of_remove);
// Applies a feasible plan made for this mesh as it is now.
OpResult apply_edge_collapse(TetMesh& mesh, const CollapsePlan& plan);
// plan + apply.
OpResult collapse_edge(TetMesh& mesh, int keep, int remove);

// The link condition alone (see above), for tests and for callers that plan their own tets.
bool collapse_keeps_manifold(const TetMesh& mesh, int keep, int remove);
// The same for a feasible plan_edge_collapse_geometry plan of this edge, reusing its star of `remove`.
bool collapse_keeps_manifold(const TetMesh& mesh, int keep, int remove, const CollapsePlan& plan);

}  // namespace advol
