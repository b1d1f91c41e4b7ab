#pragma once
// What a pass of local edits of M's boundary did: the needle collapse (core/advance/boundary_needles.h)
// and the boundary edge flips (core/advance/boundary_flips.h) judge each candidate by the same four
// tests, so they count the same way.

namespace advol {

struct BoundaryEditStats {
  long long candidates = 0;
  long long applied = 0;
  long long refused_topology = 0, refused_quality = 0, refused_distance = 0, refused_intersection = 0;
  BoundaryEditStats& operator+=(const BoundaryEditStats& o) {
    candidates += o.candidates; applied += o.applied; refused_topology += o.refused_topology;
    refused_quality += o.refused_quality; refused_distance += o.refused_distance;
    refused_intersection += o.refused_intersection;
    return *this;
  }
};

}  // namespace advol
