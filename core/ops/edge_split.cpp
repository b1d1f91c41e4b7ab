#include "core/ops/edge_split.h"

#include "core/ops/local_topology.h"

namespace advol {

OpResult split_edge(TetMesh& mesh, int a, int b) {
  if (!valid_vertex(mesh, a) || !valid_vertex(mesh, b)) return OpResult::refused(OpRefusal::kBadInput);
  return split_edge(mesh, a, b, 0.5 * (mesh.positions[a] + mesh.positions[b]));
}

OpResult split_edge(TetMesh& mesh, int a, int b, const Vec3& new_position) {
  if (!valid_vertex(mesh, a) || !valid_vertex(mesh, b) || a == b)
    return OpResult::refused(OpRefusal::kBadInput);
  if (!new_position.allFinite()) return OpResult::refused(OpRefusal::kBadInput);
  const std::vector<int> shell = mesh.edge_shell(a, b);
  if (shell.empty()) return OpResult::refused(OpRefusal::kNoSuchElement);

  // The new vertex id is known before it exists, so the checks run on an untouched mesh.
  const int m = mesh.num_vertices();
  std::vector<Tet> fresh;
  std::vector<int> parent;
  fresh.reserve(2 * shell.size());
  for (size_t k = 0; k < shell.size(); ++k) {
    Tet keep_b = mesh.tets[shell[k]], keep_a = mesh.tets[shell[k]];
    for (int i = 0; i < 4; ++i) {
      if (keep_b[i] == a) keep_b[i] = m;
      if (keep_a[i] == b) keep_a[i] = m;
    }
    fresh.push_back(keep_b);
    fresh.push_back(keep_a);
    parent.push_back(static_cast<int>(k));
    parent.push_back(static_cast<int>(k));
  }
  if (!all_positive(mesh, fresh, m, &new_position)) return OpResult::refused(OpRefusal::kWouldInvert);

  mesh.add_vertex(new_position);
  for (const auto& entry : mesh.vertex_attributes.all()) {
    std::vector<double>& values = mesh.vertex_attributes.get_or_add(entry.first);
    values[m] = 0.5 * (values[a] + values[b]);
  }
  OpResult r;
  r.applied = true;
  r.new_vertex = m;
  r.new_tets = replace_keeping_attributes(mesh, shell, fresh, parent);
  return r;
}

}  // namespace advol
