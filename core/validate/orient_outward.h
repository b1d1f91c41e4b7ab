#pragma once
// An inside-out surface (closed, manifold, consistently oriented, but of negative volume) is a valid
// target whose faces all point the wrong way. Reversing every face is exact and changes nothing else
// the check looks at, so such a surface is accepted with a warning instead of being refused.
#include "core/mesh/tri_mesh.h"
#include "core/validate/surface_check.h"

namespace advol {

inline constexpr const char* kReversedWarning = "faces are oriented inwards; reversed";

// If `report` (check_surface of `mesh`) refuses the surface for being inside-out and for nothing else,
// reverses every face of `mesh`, makes `report` describe the reversed surface (valid, positive volume,
// warning kReversedWarning) and returns true. Otherwise changes nothing and returns false.
bool reverse_if_inside_out(TriMesh& mesh, SurfaceReport& report);

}  // namespace advol
