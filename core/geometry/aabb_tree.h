#pragma once
// A static bounding-volume hierarchy over boxes (one per primitive, e.g. triangles of T).
// Built once top-down (median split on the longest axis); answers box-overlap and nearest queries.
// The primitive test is the caller's: the tree only prunes by boxes.
#include <functional>
#include <vector>

#include "core/geometry/vec3.h"

namespace advol {

class AabbTree {
 public:
  AabbTree() = default;
  explicit AabbTree(const std::vector<Box3>& boxes) { build(boxes); }
  void build(const std::vector<Box3>& boxes);
  bool empty() const { return nodes_.empty(); }
  const Box3& bounds() const { return nodes_.front().box; }

  // Calls visit(primitive) for every primitive whose box overlaps `query`; visit returns false to stop.
  // Returns false if stopped early.
  bool for_each_overlap(const Box3& query, const std::function<bool(int)>& visit) const;

  // Branch and bound nearest search. `distance2(primitive)` returns the squared distance from the
  // query point to that primitive. Primitives whose box is farther than the best so far (or than
  // max_distance2) are skipped. Returns the nearest primitive or -1; its squared distance in *best2.
  int nearest(const Vec3& p, const std::function<double(int)>& distance2, double* best2,
              double max_distance2 = std::numeric_limits<double>::infinity()) const;

 private:
  struct Node {
    Box3 box;
    int left = -1, right = -1;  // children, or -1 for a leaf
    int first = 0, count = 0;   // leaf range in order_
  };
  int build_node(const std::vector<Box3>& boxes, std::vector<Vec3>& centres, int first, int count);
  std::vector<Node> nodes_;
  std::vector<int> order_;
};

// Squared distance from p to the box (0 inside).
inline double box_distance2(const Box3& b, const Vec3& p) {
  const Vec3 d = (b.lo - p).cwiseMax(p - b.hi).cwiseMax(0.0);
  return d.squaredNorm();
}

}  // namespace advol
