// VTK XML .vtu writer (declared in tet_writers.h).
#include <algorithm>

#include "core/io/atomic_file.h"
#include "core/io/tet_writers.h"
#include "core/io/write_common.h"
#include "core/quality/tet_quality.h"

namespace advol {
namespace {

constexpr int kVtkTetra = 10;

std::string xml_escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

void write_array(std::ostream& out, const std::string& name, const std::vector<double>& values) {
  out << "        <DataArray type=\"Float64\" Name=\"" << xml_escaped(name) << "\" format=\"ascii\">\n";
  for (size_t i = 0; i < values.size(); ++i) {
    out << (i % 6 == 0 ? "          " : " ");
    write_double(out, values[i]);
    if (i % 6 == 5 || i + 1 == values.size()) out << '\n';
  }
  out << "        </DataArray>\n";
}

}  // namespace

const std::vector<std::string>& vtu_quality_field_names() {
  static const std::vector<std::string> names = {"scaled_jacobian", "min_dihedral", "radius_ratio", "volume"};
  return names;
}

void write_vtu(const TetMesh& mesh, const std::string& path) {
  const TetWriteView view = make_write_view(mesh);
  const size_t nt = view.tets.size();
  std::vector<double> sj(nt), min_dihedral(nt), radius(nt), volume(nt);
  for (size_t i = 0; i < nt; ++i) {
    const Tet& t = view.tets[i];
    const TetQuality q = tet_quality(view.positions[t[0]], view.positions[t[1]], view.positions[t[2]], view.positions[t[3]]);
    sj[i] = q.scaled_jacobian;
    min_dihedral[i] = q.min_dihedral_deg;
    radius[i] = q.radius_ratio;
    volume[i] = q.volume;
  }
  const auto& derived = vtu_quality_field_names();
  write_file_atomically(path, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
        << "  <UnstructuredGrid>\n"
        << "    <Piece NumberOfPoints=\"" << view.positions.size() << "\" NumberOfCells=\"" << nt << "\">\n";
    out << "      <PointData>\n";
    for (const auto& [name, values] : mesh.vertex_attributes.all()) write_array(out, name, vertex_values(view, values));
    out << "      </PointData>\n      <CellData Scalars=\"scaled_jacobian\">\n";
    write_array(out, derived[0], sj);
    write_array(out, derived[1], min_dihedral);
    write_array(out, derived[2], radius);
    write_array(out, derived[3], volume);
    for (const auto& [name, values] : mesh.tet_attributes.all()) {
      if (std::find(derived.begin(), derived.end(), name) != derived.end()) continue;
      write_array(out, name, tet_values(view, values));
    }
    out << "      </CellData>\n      <Points>\n"
        << "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const Vec3& p : view.positions) {
      out << "          ";
      write_point(out, p);
      out << '\n';
    }
    out << "        </DataArray>\n      </Points>\n      <Cells>\n"
        << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (const Tet& t : view.tets) out << "          " << t[0] << ' ' << t[1] << ' ' << t[2] << ' ' << t[3] << '\n';
    out << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (size_t i = 0; i < nt; ++i) out << (i % 10 == 0 ? "          " : " ") << 4 * (i + 1) << (i % 10 == 9 || i + 1 == nt ? "\n" : "");
    out << "        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
    for (size_t i = 0; i < nt; ++i) out << (i % 20 == 0 ? "          " : " ") << kVtkTetra << (i % 20 == 19 || i + 1 == nt ? "\n" : "");
    out << "        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  });
}

}  // namespace advol
