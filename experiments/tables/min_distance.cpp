#include "experiments/tables/min_distance.h"

#include <algorithm>
#include <filesystem>
#include <limits>

#include "core/io/input_error.h"
#include "core/io/surface_reader.h"
#include "core/io/tet_mesh_reader.h"
#include "core/quality/surface_distance.h"

namespace advol {

double min_boundary_vertex_distance(const std::string& tet_mesh_path, const std::string& surface_path) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!std::filesystem::is_regular_file(tet_mesh_path) || !std::filesystem::is_regular_file(surface_path)) return nan;
  try {
    const TetMesh mesh = read_tet_mesh(tet_mesh_path);
    const TriMesh boundary = mesh.boundary_surface();
    std::vector<char> used(boundary.vertices.size(), 0);
    for (const auto& f : boundary.faces)
      for (int v : f) used[v] = 1;
    std::vector<Vec3> points;
    for (size_t v = 0; v < used.size(); ++v)
      if (used[v]) points.push_back(boundary.vertices[v]);
    if (points.empty()) return nan;
    const TriMesh target = read_surface(surface_path);
    const std::vector<double> d = distances_to_surface(points, target);
    return *std::min_element(d.begin(), d.end());
  } catch (const InputError&) {
    return nan;
  }
}

}  // namespace advol
