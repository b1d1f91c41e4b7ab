#pragma once
// The target T as a run meshes it: read, checked, turned outward if it was inside-out, and brought to
// unit size by a power of two if it is far from it (core/geometry/exact_rescale.h), so that tiny and
// huge models mesh like unit ones and the mesh can be scaled back exactly.
#include <string>
#include <vector>

#include "core/mesh/tri_mesh.h"
#include "core/validate/surface_check.h"

namespace advol {

struct TargetSurface {
  TriMesh original;        // the file's surface in its own units (reversed if it was inside-out)
  TriMesh surface;         // what the run meshes: original * 2^scale_exponent
  SurfaceReport report;    // check_surface of `surface` after the reversal, lengths and volume in file units
  int scale_exponent = 0;  // 0 when the model is used at its own size
  double diagonal = 0;     // bbox diagonal of the referenced vertices of `surface` (run units)
  std::vector<std::string> warnings;  // the report's warnings, then the reversal / rescaling done

  double to_file_units(double length) const;  // a length of `surface` in the file's units
};

// Diagonals in this range are meshed as they are; others are rescaled to [1, 2). Every shared model
// (diagonal 1 to 254) is inside it, so their runs do not change.
inline constexpr double kMinUnscaledDiagonal = 1.0 / 1024;
inline constexpr double kMaxUnscaledDiagonal = 1024;

// Reads `path` and prepares it. InputError "path: not a valid input surface: reasons" if it is invalid
// for anything but its orientation; InputError too if its coordinates are too large for a double's
// arithmetic or cannot be rescaled exactly.
TargetSurface read_target_surface(const std::string& path);
// The same for a surface already read; `path` names it in messages.
TargetSurface prepare_target_surface(const std::string& path, TriMesh surface);

}  // namespace advol
