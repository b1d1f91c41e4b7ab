// OBJ writers for surfaces and tet-mesh boundaries (declared in tet_writers.h).
#include "core/io/atomic_file.h"
#include "core/io/tet_writers.h"
#include "core/io/write_common.h"

namespace advol {

void write_surface_obj(const TriMesh& surface, const std::string& path) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "# advol " << ADVOL_VERSION << ": " << surface.vertices.size() << " vertices, " << surface.faces.size()
        << " triangles\n";
    for (const Vec3& p : surface.vertices) {
      out << "v ";
      write_point(out, p);
      out << '\n';
    }
    for (const Tri& f : surface.faces) out << "f " << f[0] + 1 << ' ' << f[1] + 1 << ' ' << f[2] + 1 << '\n';
  });
}

void write_boundary_obj(const TetMesh& mesh, const std::string& path) {
  const TetWriteView view = make_write_view(mesh);
  // Keep only the vertices the boundary uses, in order, so the OBJ has no isolated vertices.
  std::vector<int> new_id(view.positions.size(), -1);
  for (const Tri& f : view.boundary) for (int v : f) new_id[v] = 0;
  TriMesh surface;
  for (size_t v = 0; v < new_id.size(); ++v) {
    if (new_id[v] < 0) continue;
    new_id[v] = static_cast<int>(surface.vertices.size());
    surface.vertices.push_back(view.positions[v]);
  }
  for (const Tri& f : view.boundary) surface.faces.push_back({new_id[f[0]], new_id[f[1]], new_id[f[2]]});
  write_surface_obj(surface, path);
}

}  // namespace advol
