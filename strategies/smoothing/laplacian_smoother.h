#pragma once
// Smoother "laplacian" (the thesis's, 3.5): boundary vertices to the mean of their boundary
// neighbours, then back onto the pre-smoothing boundary; interior vertices to the mean of all
// neighbours. Gauss-Seidel order by vertex id; every move guarded with bisection.
#include <nlohmann/json.hpp>

#include "core/interfaces/mesh_strategies.h"
#include "core/io/json_options.h"

namespace advol {

struct LaplacianOptions {
  double relaxation = 1.0;      // 1 = all the way to the mean
  bool smooth_boundary = true;
  bool smooth_interior = true;
  static LaplacianOptions read(JsonOptions& in);
  nlohmann::json to_json() const {
    return {{"relaxation", relaxation}, {"smooth_boundary", smooth_boundary}, {"smooth_interior", smooth_interior}};
  }
};

class LaplacianSmoother : public Smoother {
 public:
  explicit LaplacianSmoother(LaplacianOptions o) : options_(o) {}
  MoveStats smooth(TetMesh& mesh, MoveGuard& guard) override;

 private:
  LaplacianOptions options_;
};

// Vertices sharing a tet with v, sorted.
std::vector<int> vertex_neighbours(const TetMesh& mesh, int v);

}  // namespace advol
