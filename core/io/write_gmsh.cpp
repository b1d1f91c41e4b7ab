// Gmsh MSH 4.1 ASCII writer (declared in tet_writers.h).
#include "core/io/atomic_file.h"
#include "core/io/tet_writers.h"
#include "core/io/write_common.h"

namespace advol {
namespace {

constexpr int kGmshTriangle = 2;
constexpr int kGmshTetrahedron = 4;
constexpr int kBoundaryPhysical = 1;
constexpr int kVolumePhysical = 2;

void write_box(std::ostream& out, const Box3& b) {
  for (int k = 0; k < 3; ++k) { write_double(out, b.lo[k]); out << ' '; }
  for (int k = 0; k < 3; ++k) { write_double(out, b.hi[k]); out << ' '; }
}

}  // namespace

void write_gmsh_msh(const TetMesh& mesh, const std::string& path) {
  const TetWriteView view = make_write_view(mesh);
  Box3 box;
  for (const Vec3& p : view.positions) box.extend(p);
  if (box.empty()) box.lo = box.hi = Vec3::Zero();
  const size_t nn = view.positions.size(), nb = view.boundary.size(), nt = view.tets.size();
  write_file_atomically(path, [&](std::ostream& out) {
    out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
    out << "$PhysicalNames\n2\n2 " << kBoundaryPhysical << " \"boundary\"\n3 " << kVolumePhysical
        << " \"volume\"\n$EndPhysicalNames\n";
    // One surface (tag 1) bounding one volume (tag 1); no points or curves.
    out << "$Entities\n0 0 1 1\n1 ";
    write_box(out, box);
    out << "1 " << kBoundaryPhysical << " 0\n1 ";
    write_box(out, box);
    out << "1 " << kVolumePhysical << " 1 1\n$EndEntities\n";
    // All nodes in one block on the volume entity; tags are 1-based positions.
    out << "$Nodes\n" << (nn ? 1 : 0) << ' ' << nn << ' ' << (nn ? 1 : 0) << ' ' << nn << '\n';
    if (nn) {
      out << "3 1 0 " << nn << '\n';
      for (size_t i = 0; i < nn; ++i) out << i + 1 << '\n';
      for (const Vec3& p : view.positions) {
        write_point(out, p);
        out << '\n';
      }
    }
    out << "$EndNodes\n";
    // Boundary triangles get tags 1..nb, tets nb+1..nb+nt.
    const int blocks = (nb ? 1 : 0) + (nt ? 1 : 0);
    out << "$Elements\n" << blocks << ' ' << nb + nt << ' ' << (nb + nt ? 1 : 0) << ' ' << nb + nt << '\n';
    if (nb) {
      out << "2 1 " << kGmshTriangle << ' ' << nb << '\n';
      for (size_t i = 0; i < nb; ++i) {
        const Tri& f = view.boundary[i];
        out << i + 1 << ' ' << f[0] + 1 << ' ' << f[1] + 1 << ' ' << f[2] + 1 << '\n';
      }
    }
    if (nt) {
      out << "3 1 " << kGmshTetrahedron << ' ' << nt << '\n';
      for (size_t i = 0; i < nt; ++i) {
        const Tet& t = view.tets[i];
        out << nb + i + 1 << ' ' << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << ' ' << t[3] + 1 << '\n';
      }
    }
    out << "$EndElements\n";
  });
}

}  // namespace advol
