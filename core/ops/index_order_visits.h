#pragma once
// A Gauss-Seidel pass on several threads with the result of the sequential one. A pass that visits
// vertices in ascending index order, each visit reading the positions of the vertex's neighbours
// (vertices sharing a tet with it) and moving only the vertex itself, ends the same in any order
// that keeps every pair of neighbours in index order: each visit still sees its earlier neighbours
// moved and its later ones not yet. visit_in_index_order runs such a pass on TBB's threads as fast
// as that partial order lets it. Vertices flagged `chained` share state beyond their stars (the move
// guard's boundary index): they also keep index order among themselves, one after another.
#include <functional>
#include <vector>

#include "core/mesh/tet_mesh.h"

namespace advol {

// `vertices`: the vertices to visit, ascending (the rest are neither visited nor moved).
// `chained`: by vertex id (empty: none). Any thread count, including 1, gives the same result.
void visit_in_index_order(const TetMesh& mesh, const std::vector<int>& vertices, const std::vector<char>& chained,
                          const std::function<void(int)>& visit);

}  // namespace advol
