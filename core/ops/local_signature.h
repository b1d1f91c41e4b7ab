#pragma once
// A 64-bit fingerprint of a vertex's star as it stands: for each tet in the order given, the exact bits
// of its four vertex positions, which of them is the centre vertex and which faces are on M's
// boundary. No ids enter it, so it survives compact()'s renumbering. Operators that try a local change
// and find none remember the fingerprint of what they looked at; while it is unchanged the answer is
// the same, so the next pass skips the work (bit-identical outcome; a 2^-64 collision could only skip
// a try, never make a change).
#include <cstdint>
#include <vector>

#include "core/mesh/tet_mesh.h"

namespace advol {

std::uint64_t star_signature(const TetMesh& mesh, int centre, const std::vector<int>& star, std::uint64_t seed);

}  // namespace advol
