#include "core/validate/orient_outward.h"

#include <utility>

namespace advol {

bool reverse_if_inside_out(TriMesh& mesh, SurfaceReport& report) {
  // outward == false is defined only for closed, oriented, non-empty surfaces, and then always comes
  // with kInsideOutReason; any other reason means the surface is bad for more than its orientation.
  if (!report.outward.has_value() || *report.outward) return false;
  if (report.reasons.size() != 1 || report.reasons.front() != kInsideOutReason) return false;
  for (Tri& f : mesh.faces) std::swap(f[1], f[2]);
  // Reversal flips the sign of the volume and of every edge's direction; counts, components, genus,
  // degeneracy and intersections are unchanged.
  report.signed_volume = -report.signed_volume;
  report.outward = true;
  report.reasons.clear();
  report.warnings.push_back(kReversedWarning);
  report.valid = true;
  return true;
}

}  // namespace advol
