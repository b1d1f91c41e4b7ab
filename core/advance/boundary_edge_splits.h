#pragma once
// Splits of M's boundary edges at a chosen point off the edge (onto T, onto a crease of T): the
// shape of the boundary changes, so each split must keep the quality floors and M's boundary
// embedded, which the plain edge split (core/ops/edge_split.h) leaves to its caller.
#include <functional>
#include <optional>
#include <set>
#include <utility>

#include "core/advance/boundary_projection.h"
#include "core/advance/move_guard.h"
#include "core/mesh/tet_mesh.h"

namespace advol {

// Whether every tet the split of ab at p would make (each tet of ab's shell with b, then a, replaced
// by p) keeps the floors (absolute here: the new tets replace tets that may be better).
bool split_keeps_floor(const TetMesh& mesh, int a, int b, const Vec3& p, const BoundaryProjection& floors);

// Splits each boundary edge (a, b) of `edges` at position(a, b) (none: left alone) where the new tets
// keep the floors and M's boundary stays embedded; returns how many it split. The guard's index is
// not updated between splits, so a split whose new faces come near faces an earlier split of this
// call changed is left for the caller's next round. Leaves one unused vertex behind (the probe that
// stands for the new vertex in the checks): compact the mesh afterwards.
long long split_boundary_edges(TetMesh& mesh, const MoveGuard& guard, const std::set<std::pair<int, int>>& edges,
                               const BoundaryProjection& floors,
                               const std::function<std::optional<Vec3>(int, int)>& position);

}  // namespace advol
