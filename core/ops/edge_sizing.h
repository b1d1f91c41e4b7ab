#pragma once
// The target length of each edge: one global length, scaled down near chosen vertices. The scale
// lives in the vertex attribute "size_scale" (1 = the global length; splits interpolate it, so a
// locally refined region stays refined). An edge takes the smaller scale of its two ends; a missing
// attribute or a value outside (0, 1] counts as 1.
#include <algorithm>
#include <vector>

#include "core/mesh/tet_mesh.h"

namespace advol {

inline constexpr const char* kSizeScaleAttribute = "size_scale";

class EdgeSizing {
 public:
  explicit EdgeSizing(double length, const std::vector<double>* scale = nullptr)
      : length_(length), scale_(scale) {}
  // Uses the mesh's "size_scale" attribute if it has one.
  EdgeSizing(double length, const TetMesh& mesh)
      : EdgeSizing(length, mesh.vertex_attributes.find(kSizeScaleAttribute)) {}

  double at_vertex(int v) const {
    if (!scale_ || v >= static_cast<int>(scale_->size())) return length_;
    const double s = (*scale_)[v];
    return s > 0 && s < 1 ? s * length_ : length_;
  }
  double at(int a, int b) const { return std::min(at_vertex(a), at_vertex(b)); }
  double global() const { return length_; }

 private:
  double length_;
  const std::vector<double>* scale_;
};

}  // namespace advol
