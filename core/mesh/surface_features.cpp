#include "core/mesh/surface_features.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace advol {

SurfaceFeatures find_surface_features(const TriMesh& surface, double crease_angle_deg) {
  SurfaceFeatures out;
  std::map<std::array<int, 2>, std::vector<int>> faces_of_edge;
  for (int f = 0; f < static_cast<int>(surface.faces.size()); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = surface.faces[f][k], b = surface.faces[f][(k + 1) % 3];
      faces_of_edge[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  auto normal = [&](int f) {
    const Tri& t = surface.faces[f];
    const Vec3& a = surface.vertices[t[0]];
    return (surface.vertices[t[1]] - a).cross(surface.vertices[t[2]] - a).normalized();
  };
  const double min_cosine = std::cos(crease_angle_deg * M_PI / 180.0);
  std::vector<int> crease_degree(surface.vertices.size(), 0);
  for (const auto& [edge, faces] : faces_of_edge) {
    if (faces.size() != 2) continue;
    const Vec3 n0 = normal(faces[0]), n1 = normal(faces[1]);
    const double c = n0.dot(n1);
    if (!(c < min_cosine)) continue;  // NaN normals (degenerate faces) make no crease
    out.creases.push_back(edge);
    const Tri& far_face = surface.faces[faces[1]];
    int far = far_face[0];
    for (int k = 0; k < 3; ++k)
      if (far_face[k] != edge[0] && far_face[k] != edge[1]) far = far_face[k];
    out.reflex.push_back(n0.dot(surface.vertices[far] - surface.vertices[edge[0]]) > 0);
    out.inward.push_back(-(n0 + n1) / (1 + c));  // the inward normals are -n0, -n1
    ++crease_degree[edge[0]];
    ++crease_degree[edge[1]];
  }
  for (int v = 0; v < static_cast<int>(crease_degree.size()); ++v)
    if (crease_degree[v] >= 3) out.corners.push_back(v);
  return out;
}

namespace {

Vec3 nearest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

}  // namespace

std::vector<char> long_reflex_lines(const TriMesh& surface, const SurfaceFeatures& features, double min_length) {
  // Lines = connected components of the reflex creases over their shared vertices (union-find).
  std::vector<int> parent(surface.vertices.size());
  for (size_t v = 0; v < parent.size(); ++v) parent[v] = static_cast<int>(v);
  auto root = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  const size_t n = features.creases.size();
  for (size_t i = 0; i < n; ++i)
    if (features.reflex[i]) parent[root(features.creases[i][0])] = root(features.creases[i][1]);
  std::vector<double> length(surface.vertices.size(), 0.0);  // per root
  for (size_t i = 0; i < n; ++i)
    if (features.reflex[i]) {
      const auto& e = features.creases[i];
      length[root(e[0])] += (surface.vertices[e[1]] - surface.vertices[e[0]]).norm();
    }
  std::vector<char> keep(n, 0);
  for (size_t i = 0; i < n; ++i) keep[i] = features.reflex[i] && length[root(features.creases[i][0])] >= min_length;
  return keep;
}

CreaseQuery::CreaseQuery(const TriMesh& surface, const SurfaceFeatures& features, const std::vector<char>* keep) {
  std::vector<Box3> boxes;
  for (int i = 0; i < static_cast<int>(features.creases.size()); ++i) {
    if (keep && !(*keep)[i]) continue;
    const auto& e = features.creases[i];
    crease_.push_back(i);
    from_.push_back(surface.vertices[e[0]]);
    to_.push_back(surface.vertices[e[1]]);
    Box3 b;
    b.extend(from_.back());
    b.extend(to_.back());
    boxes.push_back(b);
  }
  if (!boxes.empty()) tree_.build(boxes);
}

bool CreaseQuery::nearest(const Vec3& p, double max_distance, Vec3* point, int* crease) const {
  if (tree_.empty()) return false;
  double best2 = 0;
  const int s = tree_.nearest(
      p, [&](int i) { return (nearest_on_segment(p, from_[i], to_[i]) - p).squaredNorm(); }, &best2,
      max_distance * max_distance);
  if (s < 0) return false;
  *point = nearest_on_segment(p, from_[s], to_[s]);
  if (crease) *crease = crease_[s];
  return true;
}

}  // namespace advol
