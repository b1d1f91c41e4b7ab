#include "core/geometry/aabb_tree.h"

#include <algorithm>
#include <cassert>

namespace advol {

namespace {

constexpr int kLeafSize = 4;

// How many nodes build_node makes for `count` boxes (it splits at the median until a leaf holds at
// most kLeafSize): reserved up front, so the node array is never regrown (it was reallocated once,
// doubling, for every tree).
int node_count(int count, int leaf_size) {
  if (count <= leaf_size) return 1;
  return 1 + node_count(count / 2, leaf_size) + node_count(count - count / 2, leaf_size);
}

}  // namespace

void AabbTree::build(const std::vector<Box3>& boxes) {
  nodes_.clear();
  order_.resize(boxes.size());
  for (size_t i = 0; i < boxes.size(); ++i) order_[i] = static_cast<int>(i);
  if (boxes.empty()) return;
  std::vector<Vec3> centres(boxes.size());
  for (size_t i = 0; i < boxes.size(); ++i) centres[i] = boxes[i].centre();
  const int reserved = node_count(static_cast<int>(boxes.size()), kLeafSize);
  nodes_.reserve(reserved);
  build_node(boxes, centres, 0, static_cast<int>(boxes.size()));
  assert(static_cast<int>(nodes_.size()) == reserved);  // the count mirrors build_node's splits
}

int AabbTree::build_node(const std::vector<Box3>& boxes, std::vector<Vec3>& centres, int first, int count) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Box3 box, centre_box;
  for (int i = first; i < first + count; ++i) {
    box.extend(boxes[order_[i]]);
    centre_box.extend(centres[order_[i]]);
  }
  nodes_[id].box = box;
  if (count <= kLeafSize) {
    nodes_[id].first = first;
    nodes_[id].count = count;
    return id;
  }
  int axis = 0;
  const Vec3 extent = centre_box.hi - centre_box.lo;
  if (extent.y() > extent[axis]) axis = 1;
  if (extent.z() > extent[axis]) axis = 2;
  const int mid = first + count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + first + count,
                   [&](int a, int b) { return centres[a][axis] < centres[b][axis]; });
  const int left = build_node(boxes, centres, first, mid - first);
  const int right = build_node(boxes, centres, mid, first + count - mid);
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}

bool AabbTree::for_each_overlap(const Box3& query, const std::function<bool(int)>& visit) const {
  if (nodes_.empty()) return true;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top) {
    const Node& n = nodes_[stack[--top]];
    if (!n.box.overlaps(query)) continue;
    if (n.left < 0) {
      for (int i = n.first; i < n.first + n.count; ++i)
        if (!visit(order_[i])) return false;
    } else {
      stack[top++] = n.left;
      stack[top++] = n.right;
    }
  }
  return true;
}

int AabbTree::nearest(const Vec3& p, const std::function<double(int)>& distance2, double* best2,
                      double max_distance2) const {
  int best = -1;
  double best_d2 = max_distance2;
  if (nodes_.empty()) { if (best2) *best2 = best_d2; return -1; }
  struct Item { int node; double d2; };
  Item stack[128];
  int top = 0;
  stack[top++] = {0, box_distance2(nodes_[0].box, p)};
  while (top) {
    const Item it = stack[--top];
    if (it.d2 > best_d2) continue;
    const Node& n = nodes_[it.node];
    if (n.left < 0) {
      for (int i = n.first; i < n.first + n.count; ++i) {
        const double d2 = distance2(order_[i]);
        if (d2 < best_d2 || (d2 == best_d2 && best >= 0 && order_[i] < best)) { best_d2 = d2; best = order_[i]; }
      }
      continue;
    }
    // Visit the nearer child first (pushed last).
    const double dl = box_distance2(nodes_[n.left].box, p), dr = box_distance2(nodes_[n.right].box, p);
    if (dl < dr) { stack[top++] = {n.right, dr}; stack[top++] = {n.left, dl}; }
    else { stack[top++] = {n.left, dl}; stack[top++] = {n.right, dr}; }
  }
  if (best2) *best2 = best_d2;
  return best;
}

}  // namespace advol
