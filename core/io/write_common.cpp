#include "core/io/write_common.h"

#include <cctype>
#include <charconv>
#include <filesystem>
#include <stdexcept>

#include "core/geometry/predicates.h"

namespace advol {

TetWriteView make_write_view(const TetMesh& mesh) {
  TetWriteView view;
  const int nv = mesh.num_vertices();
  std::vector<int> new_id(nv, -1);
  for (int t = 0; t < mesh.tet_slots(); ++t) {
    if (!mesh.alive(t)) continue;
    const Tet& v = mesh.tets[t];
    for (int x : v)
      if (x < 0 || x >= nv) throw std::logic_error("writer: tet " + std::to_string(t) + " refers to a missing vertex");
    if (orient3d(mesh.positions[v[0]], mesh.positions[v[1]], mesh.positions[v[2]], mesh.positions[v[3]]) <= 0)
      throw std::logic_error("writer: tet " + std::to_string(t) +
                             " is not positively oriented; refusing to write an inverted or flat tet");
    for (int x : v) new_id[x] = 0;
  }
  for (int v = 0; v < nv; ++v) {
    if (new_id[v] < 0) continue;
    new_id[v] = static_cast<int>(view.positions.size());
    view.positions.push_back(mesh.positions[v]);
    view.old_vertex.push_back(v);
  }
  for (int t = 0; t < mesh.tet_slots(); ++t) {
    if (!mesh.alive(t)) continue;
    const Tet& v = mesh.tets[t];
    view.tets.push_back({new_id[v[0]], new_id[v[1]], new_id[v[2]], new_id[v[3]]});
    view.tet_slot.push_back(t);
  }
  if (mesh.neighbours.size() != mesh.tets.size())
    throw std::logic_error("writer: the neighbour table is missing (call rebuild_adjacency)");
  for (const auto& f : mesh.boundary_faces()) {
    const auto tri = mesh.face_vertices(f.tet, f.local);
    view.boundary.push_back({new_id[tri[0]], new_id[tri[1]], new_id[tri[2]]});
  }
  return view;
}

std::vector<double> vertex_values(const TetWriteView& view, const std::vector<double>& by_vertex) {
  std::vector<double> out(view.old_vertex.size(), 0.0);
  for (size_t i = 0; i < out.size(); ++i)
    if (static_cast<size_t>(view.old_vertex[i]) < by_vertex.size()) out[i] = by_vertex[view.old_vertex[i]];
  return out;
}

std::vector<double> tet_values(const TetWriteView& view, const std::vector<double>& by_slot) {
  std::vector<double> out(view.tet_slot.size(), 0.0);
  for (size_t i = 0; i < out.size(); ++i)
    if (static_cast<size_t>(view.tet_slot[i]) < by_slot.size()) out[i] = by_slot[view.tet_slot[i]];
  return out;
}

void write_double(std::ostream& out, double x) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  out.write(buffer, result.ptr - buffer);
}

std::string format_double(double x) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

std::string lowercase_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

void write_point(std::ostream& out, const Vec3& p) {
  write_double(out, p.x());
  out << ' ';
  write_double(out, p.y());
  out << ' ';
  write_double(out, p.z());
}

}  // namespace advol
