// Medit .mesh writer (declared in tet_writers.h).
#include "core/io/atomic_file.h"
#include "core/io/tet_writers.h"
#include "core/io/write_common.h"

namespace advol {

void write_medit_mesh(const TetMesh& mesh, const std::string& path) {
  const TetWriteView view = make_write_view(mesh);
  write_file_atomically(path, [&](std::ostream& out) {
    out << "MeshVersionFormatted 2\n\nDimension 3\n\nVertices\n" << view.positions.size() << "\n";
    for (const Vec3& p : view.positions) {
      write_point(out, p);
      out << " 0\n";
    }
    out << "\nTetrahedra\n" << view.tets.size() << "\n";
    for (const Tet& t : view.tets) out << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << ' ' << t[3] + 1 << " 1\n";
    out << "\nTriangles\n" << view.boundary.size() << "\n";
    for (const Tri& f : view.boundary) out << f[0] + 1 << ' ' << f[1] + 1 << ' ' << f[2] + 1 << " 1\n";
    out << "\nEnd\n";
  });
}

}  // namespace advol
