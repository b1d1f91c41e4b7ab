#pragma once
// Catch2 checks shared by the operator tests (core/ops): a mesh still valid after an operator, and
// its tets as a comparable set.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "core/geometry/predicates.h"
#include "core/mesh/tet_mesh.h"
#include "core/quality/tet_quality.h"

namespace advol::test {

// Invariants, exact positivity of every live tet and the volume the mesh must still have.
inline void require_valid(const TetMesh& m, double volume) {
  const InvariantReport r = m.check_invariants();
  INFO((r.problems.empty() ? std::string() : r.problems.front()));
  REQUIRE(r.ok);
  for (int t = 0; t < m.tet_slots(); ++t) {
    if (!m.alive(t)) continue;
    const Tet& v = m.tets[t];
    REQUIRE(orient3d(m.positions[v[0]], m.positions[v[1]], m.positions[v[2]], m.positions[v[3]]) > 0);
  }
  REQUIRE(m.total_volume() == Approx(volume).epsilon(1e-12));
}

// The worst mean ratio over the live tets (1 for an empty mesh).
inline double min_mean_ratio(const TetMesh& m) {
  double q = 1;
  for (int t = 0; t < m.tet_slots(); ++t)
    if (m.alive(t)) {
      const Tet& v = m.tets[t];
      q = std::min(q, tet_mean_ratio(m.positions[v[0]], m.positions[v[1]], m.positions[v[2]], m.positions[v[3]]));
    }
  return q;
}

// Live tets as sorted vertex sets (all are positive, so the set says everything).
inline std::vector<Tet> tet_set(const TetMesh& m) {
  std::vector<Tet> out;
  for (int t = 0; t < m.tet_slots(); ++t) {
    if (!m.alive(t)) continue;
    Tet v = m.tets[t];
    std::sort(v.begin(), v.end());
    out.push_back(v);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace advol::test
