#pragma once
// Refinement policy "none": leaves M as it is (for experiments that isolate advancing and smoothing).
#include "core/interfaces/mesh_strategies.h"

namespace advol {

class NoRefinement : public RefinementPolicy {
 public:
  RefineStats refine(TetMesh&, double) override { return {}; }
};

}  // namespace advol
