// cgal_mesh3: the CGAL Mesh_3 peer of bench/peers. Reads a closed triangle surface (OFF or OBJ),
// meshes its interior with Mesh_3's classic defaults at a target edge length L and writes Medit .mesh.
//
//   cgal_mesh3 IN.{off,obj} OUT.mesh L [--no-features] [--feature-angle DEG]
//
// Criteria, all derived from the one length L so that every peer gets the same size request:
//   edge_size = facet_size = cell_size = L, facet_distance = L/10, facet_angle = 25 deg,
//   cell_radius_edge_ratio = 3; lloyd and odt off, perturb and exude on (make_mesh_3's defaults).
// Sharp edges (dihedral angle sharper than --feature-angle, default 60 deg, CGAL's default) are
// detected and protected, so CAD models keep their creases; --no-features meshes with the plain
// Polyhedral_mesh_domain_3 instead. Sequential_tag: one thread, like every peer in the benchmark.
// Compiled by run_peers.sh with g++ (not part of advol's CMake build).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_polyhedron_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polyhedral_mesh_domain_3.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
#include <CGAL/make_mesh_3.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iomanip>
#include <map>
#include <vector>
#include <string>

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Polyhedron = CGAL::Mesh_polyhedron_3<K>::type;
namespace params = CGAL::parameters;

struct Options {
  std::string input, output;
  double edge_length = 0;
  bool features = true;
  double feature_angle = 60;
};

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "cgal_mesh3: " << why << "\nusage: cgal_mesh3 IN.{off,obj} OUT.mesh L [--no-features] [--feature-angle DEG]\n";
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  int positional = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--no-features") o.features = false;
    else if (a == "--feature-angle" && i + 1 < argc) o.feature_angle = std::atof(argv[++i]);
    else if (positional == 0) { o.input = a; ++positional; }
    else if (positional == 1) { o.output = a; ++positional; }
    else if (positional == 2) { o.edge_length = std::atof(a.c_str()); ++positional; }
    else usage("unexpected argument '" + a + "'");
  }
  if (positional != 3) usage("expected IN OUT L");
  if (!(o.edge_length > 0)) usage("L must be a positive number");
  return o;
}

// Medit .mesh with the cells of the complex and only the vertices they use (CGAL's own writer
// also lists triangulation vertices outside the domain). Cells are written as CGAL orders them,
// which is positively oriented; `advol quality` counts any that are not.
template <class C3t3>
bool write_medit(const C3t3& c3t3, const std::string& path) {
  using Vertex = typename C3t3::Triangulation::Vertex_handle;
  std::map<Vertex, long> index;
  std::vector<Vertex> order;
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
    for (int i = 0; i < 4; ++i)
      if (index.emplace(c->vertex(i), static_cast<long>(order.size()) + 1).second) order.push_back(c->vertex(i));
  std::ofstream out(path);
  out << std::setprecision(17) << "MeshVersionFormatted 2\nDimension 3\nVertices\n" << order.size() << "\n";
  for (const Vertex& v : order) {
    const auto p = v->point().point();
    out << p.x() << ' ' << p.y() << ' ' << p.z() << " 0\n";
  }
  out << "Tetrahedra\n" << c3t3.number_of_cells_in_complex() << "\n";
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
    out << index[c->vertex(0)] << ' ' << index[c->vertex(1)] << ' ' << index[c->vertex(2)] << ' '
        << index[c->vertex(3)] << " 1\n";
  out << "End\n";
  out.close();
  return static_cast<bool>(out);
}

// The complex records protected corners and curves only when the domain has features.
template <class Tr, class Domain, bool kFeatures>
struct ComplexOf { using type = CGAL::Mesh_complex_3_in_triangulation_3<Tr>; };
template <class Tr, class Domain>
struct ComplexOf<Tr, Domain, true> {
  using type = CGAL::Mesh_complex_3_in_triangulation_3<Tr, typename Domain::Corner_index, typename Domain::Curve_index>;
};

// The criteria are the same for both domain types; only the triangulation type differs.
template <class Domain, bool kFeatures>
int mesh_and_write(const Domain& domain, const Options& o, double edge_size) {
  using Tr = typename CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
  using C3t3 = typename ComplexOf<Tr, Domain, kFeatures>::type;
  using Criteria = CGAL::Mesh_criteria_3<Tr>;
  const double l = o.edge_length;
  const Criteria criteria(params::edge_size = edge_size, params::facet_angle = 25, params::facet_size = l,
                          params::facet_distance = l / 10, params::cell_radius_edge_ratio = 3,
                          params::cell_size = l);
  const auto t0 = std::chrono::steady_clock::now();
  const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, params::no_lloyd(), params::no_odt(),
                                            params::perturb(), params::exude());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!write_medit(c3t3, o.output)) { std::cerr << "cgal_mesh3: " << o.output << ": cannot write\n"; return 2; }
  std::cerr << "cgal_mesh3: " << c3t3.number_of_cells_in_complex() << " tets, "
            << c3t3.triangulation().number_of_vertices() << " vertices, meshing " << seconds << " s\n";
  return c3t3.number_of_cells_in_complex() > 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  Polyhedron polyhedron;
  if (!CGAL::IO::read_polygon_mesh(o.input, polyhedron) || polyhedron.empty() || !CGAL::is_triangle_mesh(polyhedron) ||
      !CGAL::is_closed(polyhedron)) {
    std::cerr << "cgal_mesh3: " << o.input << ": not a readable closed triangle surface\n";
    return 2;
  }
  if (o.features) {
    CGAL::Polyhedral_mesh_domain_with_features_3<K> domain(polyhedron);
    domain.detect_features(o.feature_angle);
    return mesh_and_write<decltype(domain), true>(domain, o, o.edge_length);
  }
  // Without protected features, edge_size is unused; pass L anyway so the criteria read the same.
  CGAL::Polyhedral_mesh_domain_3<Polyhedron, K> domain(polyhedron);
  return mesh_and_write<decltype(domain), false>(domain, o, o.edge_length);
}
