#include "core/ops/edge_collapse.h"

#include <algorithm>
#include <array>

#include "core/ops/local_topology.h"

namespace advol {
namespace {

// The cone vertex that closes M: it stands for "outside" in every link below.
constexpr int kCone = -2;

using Simplex2 = std::array<int, 2>;
using Simplex3 = std::array<int, 3>;

template <class T>
void sort_unique(std::vector<T>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

Simplex3 sorted3(int a, int b, int c) {
  Simplex3 s{a, b, c};
  std::sort(s.begin(), s.end());
  return s;
}

// Link of vertex v in the coned complex, as its triangles, edges and vertices (sorted, unique).
struct VertexLink {
  std::vector<Simplex3> triangles;
  std::vector<Simplex2> edges;
  std::vector<int> vertices;
};

VertexLink vertex_link(const TetMesh& mesh, int v, const std::vector<int>& star) {
  VertexLink link;
  for (int t : star) {
    const int iv = mesh.local_index(t, v);
    const auto opposite = mesh.face_vertices(t, iv);
    link.triangles.push_back(sorted3(opposite[0], opposite[1], opposite[2]));
    for (int i = 0; i < 4; ++i) {
      if (i == iv || !mesh.is_boundary_face(t, i)) continue;
      // Boundary face (v, x, y) is the base of the cone tet (cone, v, x, y): link triangle (cone, x, y).
      int xy[2], n = 0;
      for (int u : mesh.face_vertices(t, i)) if (u != v) xy[n++] = u;
      link.triangles.push_back(sorted3(kCone, xy[0], xy[1]));
    }
  }
  sort_unique(link.triangles);
  for (const Simplex3& s : link.triangles) {
    link.edges.push_back({s[0], s[1]});
    link.edges.push_back({s[0], s[2]});
    link.edges.push_back({s[1], s[2]});
    link.vertices.insert(link.vertices.end(), s.begin(), s.end());
  }
  sort_unique(link.edges);
  sort_unique(link.vertices);
  return link;
}

template <class T>
std::vector<T> intersection(const std::vector<T>& a, const std::vector<T>& b) {
  std::vector<T> out;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

bool link_condition(const TetMesh& mesh, int a, int b, const std::vector<int>& star_a,
                    const std::vector<int>& star_b, const std::vector<int>& shell) {
  const VertexLink la = vertex_link(mesh, a, star_a), lb = vertex_link(mesh, b, star_b);
  // Link of the edge ab: for each tet (a, b, x, y) the edge xy; for each boundary face (a, b, x) the
  // cone tet (cone, a, b, x) gives the edge (cone, x).
  std::vector<Simplex2> edge_link_edges;
  for (int t : shell) {
    int xy[2], n = 0;
    for (int u : mesh.tets[t]) if (u != a && u != b) xy[n++] = u;
    edge_link_edges.push_back({std::min(xy[0], xy[1]), std::max(xy[0], xy[1])});
    for (int i = 0; i < 4; ++i) {
      const int u = mesh.tets[t][i];
      if (u == a || u == b || !mesh.is_boundary_face(t, i)) continue;
      // Face opposite u contains a and b; its third vertex is the other non-ab vertex.
      const int x = u == xy[0] ? xy[1] : xy[0];
      edge_link_edges.push_back({kCone, x});  // kCone < every vertex id
    }
  }
  sort_unique(edge_link_edges);
  std::vector<int> edge_link_vertices;
  for (const Simplex2& e : edge_link_edges) edge_link_vertices.insert(edge_link_vertices.end(), e.begin(), e.end());
  sort_unique(edge_link_vertices);

  if (!intersection(la.triangles, lb.triangles).empty()) return false;
  if (intersection(la.edges, lb.edges) != edge_link_edges) return false;
  return intersection(la.vertices, lb.vertices) == edge_link_vertices;
}

// The tets of star(remove) that also hold `keep`: the shell, without walking keep's star.
std::vector<int> shell_in(const TetMesh& mesh, const std::vector<int>& star_remove, int keep) {
  std::vector<int> shell;
  for (int t : star_remove)
    if (mesh.local_index(t, keep) >= 0) shell.push_back(t);
  return shell;
}

// Every check of a plan but orientation, in order of cost; the link condition only if asked.
// `star_of_remove` is mesh.vertex_star(remove).
CollapsePlan plan_topology(const TetMesh& mesh, int keep, int remove, CollapseEnds ends, bool check_link,
                           std::vector<int> star_of_remove) {
  CollapsePlan plan;
  plan.old_tets = std::move(star_of_remove);
  const std::vector<int> shell = shell_in(mesh, plan.old_tets, keep);
  if (shell.empty()) {
    plan.refusal = OpRefusal::kNoSuchElement;
    return plan;
  }
  if ((ends.remove_on_boundary && !ends.keep_on_boundary) ||
      (check_link && !link_condition(mesh, keep, remove, mesh.vertex_star(keep), plan.old_tets, shell))) {
    plan.refusal = OpRefusal::kWrongConfiguration;
    return plan;
  }
  // A shell tet whose face opposite `keep` lies on the boundary would, on vanishing, expose its face
  // opposite `remove` as new boundary: legal, but not a replacement of the same region, so refused.
  for (int t : shell)
    if (mesh.is_boundary_face(t, mesh.local_index(t, keep))) {
      plan.refusal = OpRefusal::kWrongConfiguration;
      return plan;
    }
  for (size_t k = 0; k < plan.old_tets.size(); ++k) {
    Tet t = mesh.tets[plan.old_tets[k]];
    if (std::find(t.begin(), t.end(), keep) != t.end()) continue;  // in the shell: vanishes
    for (int& u : t) if (u == remove) u = keep;
    plan.new_tets.push_back(t);
    plan.parent.push_back(static_cast<int>(k));
  }
  return plan;
}

bool distinct_live_vertices(const TetMesh& mesh, int keep, int remove) {
  return valid_vertex(mesh, keep) && valid_vertex(mesh, remove) && keep != remove;
}

// `star_of_remove`: the caller's mesh.vertex_star(remove), or null to find it here (after the ids are
// checked).
CollapsePlan plan_collapse(const TetMesh& mesh, int keep, int remove, CollapseEnds ends, bool check_link,
                           const std::vector<int>* star_of_remove) {
  CollapsePlan plan;
  if (!distinct_live_vertices(mesh, keep, remove)) {
    plan.refusal = OpRefusal::kBadInput;
    return plan;
  }
  plan = plan_topology(mesh, keep, remove, ends, check_link,
                       star_of_remove ? *star_of_remove : mesh.vertex_star(remove));
  if (plan.feasible() && !all_positive(mesh, plan.new_tets)) plan.refusal = OpRefusal::kWouldInvert;
  return plan;
}

}  // namespace

bool collapse_keeps_manifold(const TetMesh& mesh, int keep, int remove) {
  if (!distinct_live_vertices(mesh, keep, remove)) return false;
  const std::vector<int> star_remove = mesh.vertex_star(remove);
  const std::vector<int> shell = shell_in(mesh, star_remove, keep);
  if (shell.empty()) return false;
  return link_condition(mesh, keep, remove, mesh.vertex_star(keep), star_remove, shell);
}

bool collapse_keeps_manifold(const TetMesh& mesh, int keep, int remove, const CollapsePlan& plan) {
  const std::vector<int> shell = shell_in(mesh, plan.old_tets, keep);
  return !shell.empty() && link_condition(mesh, keep, remove, mesh.vertex_star(keep), plan.old_tets, shell);
}

CollapsePlan plan_edge_collapse(const TetMesh& mesh, int keep, int remove) {
  const CollapseEnds ends = distinct_live_vertices(mesh, keep, remove)
                                ? CollapseEnds{mesh.is_boundary_vertex(keep), mesh.is_boundary_vertex(remove)}
                                : CollapseEnds{};
  return plan_collapse(mesh, keep, remove, ends, true, nullptr);
}

CollapsePlan plan_edge_collapse_geometry(const TetMesh& mesh, int keep, int remove, CollapseEnds ends,
                                         const std::vector<int>& star_of_remove) {
  return plan_collapse(mesh, keep, remove, ends, false, &star_of_remove);
}

OpResult apply_edge_collapse(TetMesh& mesh, const CollapsePlan& plan) {
  if (!plan.feasible()) return OpResult::refused(plan.refusal);
  OpResult r;
  r.applied = true;
  r.new_tets = replace_keeping_attributes(mesh, plan.old_tets, plan.new_tets, plan.parent);
  return r;
}

OpResult collapse_edge(TetMesh& mesh, int keep, int remove) {
  return apply_edge_collapse(mesh, plan_edge_collapse(mesh, keep, remove));
}

}  // namespace advol
