#include "core/ops/ring_triangulation.h"

#include <algorithm>
#include <utility>

#include "core/quality/tet_quality.h"

namespace advol {

RingTriangulation best_ring_triangulation(const TetMesh& m, int a, int b, const std::vector<int>& ring) {
  const int n = static_cast<int>(ring.size());
  const double kOpen = std::numeric_limits<double>::infinity();  // a polygon side: no tet yet
  std::vector<std::vector<double>> best(n, std::vector<double>(n, kOpen));
  std::vector<std::vector<int>> apex(n, std::vector<int>(n, -1));
  for (int span = 2; span < n; ++span)
    for (int i = 0; i + span < n; ++i) {
      const int j = i + span;
      best[i][j] = -kOpen;
      for (int k = i + 1; k < j; ++k) {
        // Triangle (r_i, r_k, r_j) in ring order: tets (a, r_i, r_k, r_j) and (b, r_i, r_j, r_k).
        const Vec3 &pi = m.positions[ring[i]], &pk = m.positions[ring[k]], &pj = m.positions[ring[j]];
        const double here = std::min(tet_mean_ratio(m.positions[a], pi, pk, pj), tet_mean_ratio(m.positions[b], pi, pj, pk));
        const double q = std::min({best[i][k], best[k][j], here});
        if (q > best[i][j]) { best[i][j] = q; apex[i][j] = k; }
      }
    }
  RingTriangulation out;
  out.worst = best[0][n - 1];
  std::vector<std::pair<int, int>> todo = {{0, n - 1}};
  while (!todo.empty()) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    if (j - i < 2) continue;
    const int k = apex[i][j];
    out.triangles.push_back({i, k, j});
    todo.push_back({i, k});
    todo.push_back({k, j});
  }
  return out;
}

}  // namespace advol
