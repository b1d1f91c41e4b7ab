#pragma once
// Smoother "quality": optimises shapes instead of averaging positions. Each vertex takes a descent step
// on a barrier energy of its star, sum over its tets of (1 / mean_ratio)^p, which grows without bound as
// a tet flattens (so the worst tets dominate and none may degenerate). Boundary vertices move only within
// their tangent plane and are put back onto the pre-smoothing boundary, so the front cannot crumple or
// shrink; inactive boundary vertices (near T) are put back at their distance from T instead, since
// M's own boundary is a chordal surface inside T and sliding along it, pass after pass, shrinks M. Backtracking line search on the energy; every move guarded.
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/interfaces/mesh_strategies.h"
#include "core/io/json_options.h"
#include "core/mesh/change_snapshot.h"

namespace advol {

struct QualitySmootherOptions {
  double exponent = 2.0;         // p of the barrier energy
  int steps_per_vertex = 1;      // descent steps per vertex per pass
  double initial_step = 0.3;     // first trial step, as a fraction of the star's mean edge length
  int line_search_halvings = 6;
  bool smooth_boundary = true;
  // Active front vertices (vertex attribute "active" > 0) first move toward the mean of their boundary
  // neighbours, off the current surface but never backwards (the inward part of the pull is dropped),
  // which brings wrinkle valleys forward before they deepen; others stay on it.
  // The weight fades to 0 as the vertex nears T (vertex attribute "distance_to_target" below
  // fairing_fade_distance, in units of the star's mean edge length), so fairing cannot hold the front
  // back from T.
  double front_fairing = 0.5;
  double fairing_fade_distance = 2.0;
  // Vertices off the front whose every tet already has mean ratio >= skip_above are left alone (a
  // descent step there buys little and costs most of a pass); 1 smooths every vertex.
  double skip_above = 1.0;
  // A vertex off the front whose full first step would lower its star's energy by less than this
  // fraction (first-order estimate: gradient norm times step) counts as settled without a line search,
  // so its star stays unchanged to the bit and the next passes skip it and, once they settle too, its
  // neighbours: the interior stops being re-polished, by steps far below l, every pass. 0 never.
  double settle_gain = 0.0;
  static QualitySmootherOptions read(JsonOptions& in);
  nlohmann::json to_json() const {
    return {{"exponent", exponent}, {"steps_per_vertex", steps_per_vertex}, {"initial_step", initial_step},
            {"line_search_halvings", line_search_halvings}, {"smooth_boundary", smooth_boundary},
            {"front_fairing", front_fairing}, {"fairing_fade_distance", fairing_fade_distance},
            {"skip_above", skip_above}, {"settle_gain", settle_gain}};
  }
};

class QualitySmoother : public Smoother {
 public:
  explicit QualitySmoother(QualitySmootherOptions o) : options_(o) {}
  MoveStats smooth(TetMesh& mesh, MoveGuard& guard) override;
  void attach_target(const ClosestPointQuery* target) override { target_ = target; }
  // Visits skipped so far because the vertex had settled in a star unchanged since.
  long long skipped_settled() const { return skipped_settled_; }

 private:
  void follow_renumbering(const TetMesh& mesh);  // re-indexes settled_at_ and touched_at_ after compact()

  QualitySmootherOptions options_;
  const ClosestPointQuery* target_ = nullptr;
  // Per vertex off the front, when its line search last found no lower energy (kNeverSettled: not
  // since its last visit), and when its star was last touched: a vertex of it moved in a pass, or,
  // at the start of a pass, anything of it changed since the last pass ended (last_pass_end_). Times
  // count on clock_, which every touch advances.
  static constexpr std::uint64_t kNeverSettled = UINT64_MAX;
  std::vector<std::uint64_t> settled_at_, touched_at_;
  std::uint64_t clock_ = 0;
  std::uint64_t compactions_seen_ = 0;  // mesh.last_renumbering().count the arrays are indexed by
  ChangeSnapshot last_pass_end_;
  long long skipped_settled_ = 0;
};

// The barrier energy of v's star with v at p: sum of (1/mean_ratio)^exponent, +inf if any tet is not
// positive.
double star_energy(const TetMesh& mesh, const std::vector<int>& star, int v, const Vec3& p, double exponent);
// Its gradient with respect to v's position, at v's current position (NaN if a tet is not positive),
// and, if asked, star_energy there (the same value; +inf if a tet is not positive).
Vec3 star_energy_gradient(const TetMesh& mesh, const std::vector<int>& star, int v, double exponent,
                          double* energy = nullptr);

}  // namespace advol
