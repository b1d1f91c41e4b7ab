// advol check SURFACE [--json] [--no-self-intersections]: is this surface a valid target?
#include <chrono>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "core/io/surface_reader.h"
#include "core/validate/surface_check.h"
#include "experiments/cli/args.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/exit_codes.h"

namespace advol {
namespace {

const char* const kUsage = "advol check SURFACE [--json] [--no-self-intersections]";

void print_help() {
  std::cout << "usage: " << kUsage << "\n\n"
            << "Reads a surface (" << surface_extensions() << ") and reports whether advol can mesh it:\n"
            << "closed, edge- and vertex-manifold, consistently oriented outward, one component of genus 0,\n"
            << "no degenerate faces and no self-intersection (exact predicates).\n\n"
            << "  --json                    one JSON object instead of the text report\n"
            << "  --no-self-intersections   skip the self-intersection test (faster, verdict ignores it)\n\n"
            << "exit codes: 0 valid, 2 invalid (the reasons are printed) or unreadable file\n";
}

std::string yes_no(bool b) { return b ? "yes" : "no"; }

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

void print_text(const std::string& path, const SurfaceReport& r, double seconds) {
  std::cout << "surface:          " << path << "\n"
            << "vertices:         " << r.vertices << " (referenced " << r.referenced_vertices << ", unreferenced "
            << r.unreferenced_vertices << ", duplicate " << r.duplicate_vertices << ")\n"
            << "faces:            " << r.faces << "\n"
            << "edges:            " << r.edges << " (length min " << number(r.edge_length_min) << ", mean "
            << number(r.edge_length_mean) << ", max " << number(r.edge_length_max) << ")\n"
            << "bbox diagonal:    " << number(r.bbox_diagonal) << "\n"
            << "closed:           " << yes_no(r.closed) << " (" << r.boundary_edges << " boundary edges)\n"
            << "edge-manifold:    " << yes_no(r.edge_manifold) << " (" << r.nonmanifold_edges << " non-manifold edges)\n"
            << "vertex-manifold:  " << yes_no(r.vertex_manifold) << " (" << r.nonmanifold_vertices
            << " non-manifold vertices)\n"
            << "oriented:         " << yes_no(r.oriented) << " (" << r.misoriented_edges << " misoriented edges)\n"
            << "outward:          " << (r.outward ? yes_no(*r.outward) : std::string("undefined (needs a closed, oriented surface)"))
            << " (signed volume " << number(r.signed_volume) << ")\n"
            << "components:       " << r.components << "\n"
            << "euler char.:      " << r.euler_characteristic << "\n"
            << "genus:            " << (r.genus ? number(*r.genus) : std::string("undefined (needs a closed, manifold surface)")) << "\n"
            << "degenerate faces: " << r.degenerate_faces << " (repeated index " << r.degenerate_index << ", zero area "
            << r.degenerate_area << ")\n"
            << "self-intersect.:  "
            << (r.self_intersections_tested ? std::to_string(r.self_intersecting_pairs) + " pairs" : std::string("not tested"));
  for (const auto& p : r.intersecting_pairs_sample) std::cout << (&p == &r.intersecting_pairs_sample.front() ? " (faces " : ", ") << p[0] << "-" << p[1];
  if (!r.intersecting_pairs_sample.empty()) std::cout << (static_cast<long long>(r.intersecting_pairs_sample.size()) < r.self_intersecting_pairs ? ", ...)" : ")");
  std::cout << "\n";
  for (const auto& w : r.warnings) std::cout << "warning:          " << w << "\n";
  std::cout << "check time:       " << number(seconds) << " s\n";
  if (r.valid) {
    std::cout << "verdict:          valid\n";
  } else {
    std::cout << "verdict:          invalid: ";
    for (size_t i = 0; i < r.reasons.size(); ++i) std::cout << (i ? "; " : "") << r.reasons[i];
    std::cout << "\n";
  }
}

}  // namespace

int cmd_check(const CommandArgs& argv) {
  const Args args(argv, {}, {"--json", "--no-self-intersections"});
  if (args.flag("--help")) { print_help(); return kExitOk; }
  args.expect_positionals(1, 1, kUsage);
  const std::string& path = args.positionals().front();

  const auto start = std::chrono::steady_clock::now();
  const TriMesh mesh = read_surface(path);  // InputError -> one line, exit 2 (main.cpp)
  SurfaceCheckOptions options;
  options.self_intersections = !args.flag("--no-self-intersections");
  const SurfaceReport report = check_surface(mesh, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (args.flag("--json")) {
    nlohmann::json j = to_json(report);
    j["file"] = path;
    j["seconds"] = seconds;
    std::cout << j.dump(2) << "\n";
  } else {
    print_text(path, report, seconds);
  }
  return report.valid ? kExitOk : kExitBadInput;
}

}  // namespace advol
