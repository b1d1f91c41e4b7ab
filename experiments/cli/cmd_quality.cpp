// advol quality TETMESH [--surface SURFACE] [--json]: quality of a tet mesh and, against a
// surface, its fidelity (distances between the mesh boundary and the surface) and volume ratio.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "core/io/input_error.h"
#include "core/io/surface_reader.h"
#include "core/io/tet_mesh_reader.h"
#include "core/quality/mesh_quality.h"
#include "core/quality/quality_json.h"
#include "core/quality/surface_distance.h"
#include "experiments/cli/args.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/exit_codes.h"

namespace advol {
namespace {

const char* const kUsage =
    "advol quality TETMESH [--surface SURFACE] [--json] [--spacing H] [--samples-per-face N]";

void print_help() {
  std::cout << "usage: " << kUsage << "\n\n"
            << "Reads a tet mesh (.mesh, .vtu, .msh) and reports, over its tets:\n"
            << "  scaled Jacobian (Verdict's; regular tet 1, inverted < 0), min and max dihedral angle (degrees)\n"
            << "  and radius ratio 3*inradius/circumradius (regular tet 1, signed by the volume):\n"
            << "  min, percentiles 1/5/50/95/99, mean, max and a 20-bin histogram;\n"
            << "  inverted tets (exact orientation < 0), flat tets (== 0), near-degenerate tets\n"
            << "  (positive but scaled Jacobian < 1e-6) and the total volume.\n\n"
            << "  --surface SURFACE       also compare the mesh boundary with SURFACE (" << surface_extensions() << "):\n"
            << "                          one-sided distances mesh->surface and surface->mesh (max, mean), the\n"
            << "                          Hausdorff distance (absolute and in % of the surface's bbox diagonal)\n"
            << "                          and the volume ratio mesh / surface\n"
            << "  --spacing H             distance sampling: one sample per H^2 of area (default: automatic,\n"
            << "                          --samples-per-face samples per face of the coarser surface)\n"
            << "  --samples-per-face N    automatic sampling density (default 20)\n"
            << "  --json                  one JSON object instead of the text report\n\n"
            << "exit codes: 0 ok, 2 unreadable file or bad usage\n";
}

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

double parse_number(const Args& args, const std::string& name, double fallback, double min) {
  if (!args.has(name)) return fallback;
  const std::string text = args.value(name);
  size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(value >= min)) throw InputError("option " + name + ": expected a number >= " + number(min) + ", found '" + text + "'");
  return value;
}

void print_stats_row(const char* name, const ScalarStats& s) {
  char line[256];
  std::snprintf(line, sizeof line, "  %-18s %10.6g %10.6g %10.6g %10.6g %10.6g %10.6g %10.6g %10.6g\n", name, s.min, s.p1,
                s.p5, s.p50, s.mean, s.p95, s.p99, s.max);
  std::cout << line;
}

void print_histogram(const char* name, const ScalarStats& s) {
  std::cout << "  " << name << " [" << number(s.histogram.lo) << ", " << number(s.histogram.hi) << "] in "
            << kHistogramBins << " bins:";
  for (long c : s.histogram.counts) std::cout << ' ' << c;
  if (s.histogram.below || s.histogram.above)
    std::cout << "  (below " << s.histogram.below << ", above " << s.histogram.above << ")";
  std::cout << "\n";
}

void print_one_sided(const char* name, const OneSidedDistance& d, const SurfaceDistance& all) {
  std::cout << name << "max " << number(d.max) << " (" << number(all.percent(d.max)) << "% of diag), mean "
            << number(d.mean) << " (" << number(all.percent(d.mean)) << "%), " << d.samples << " samples\n";
}

}  // namespace

int cmd_quality(const CommandArgs& argv) {
  const Args args(argv, {"--surface", "--spacing", "--samples-per-face"}, {"--json"});
  if (args.flag("--help")) { print_help(); return kExitOk; }
  args.expect_positionals(1, 1, kUsage);
  const std::string& path = args.positionals().front();
  SurfaceSampling sampling;
  sampling.spacing = parse_number(args, "--spacing", 0.0, 0.0);
  const double per_face = parse_number(args, "--samples-per-face", 20, 1);
  if (per_face != std::floor(per_face) || per_face > 1e6)
    throw InputError("option --samples-per-face: expected an integer between 1 and 1000000");
  sampling.samples_per_face = static_cast<int>(per_face);

  using Clock = std::chrono::steady_clock;
  auto seconds_since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  auto t0 = Clock::now();
  const TetMesh mesh = read_tet_mesh(path);
  const double read_seconds = seconds_since(t0);
  t0 = Clock::now();
  const MeshQuality quality = mesh_quality(mesh);
  const double quality_seconds = seconds_since(t0);

  nlohmann::json out = {{"mesh", path}};
  out.update(to_json(quality));
  nlohmann::json timing = {{"read_mesh", read_seconds}, {"quality", quality_seconds}};

  const bool with_surface = args.has("--surface");
  SurfaceDistance distance;
  VolumeComparison volume;
  std::string surface_path;
  if (with_surface) {
    surface_path = args.value("--surface");
    t0 = Clock::now();
    const TriMesh surface = read_surface(surface_path);
    timing["read_surface"] = seconds_since(t0);
    t0 = Clock::now();
    distance = surface_distance(mesh.boundary_surface(), surface, sampling);
    timing["distance"] = seconds_since(t0);
    volume = compare_volume(quality, surface);
    out["surface"] = {{"path", surface_path}, {"volume", to_json(volume)}, {"distance", to_json(distance)}};
  }
  out["seconds"] = timing;

  if (args.flag("--json")) {
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  }
  std::cout << "mesh:             " << path << "\n"
            << "tets:             " << quality.tets << "\n"
            << "vertices:         " << quality.vertices << "\n"
            << "volume:           " << number(quality.total_volume) << "\n"
            << "inverted:         " << quality.inverted << " (exact orientation < 0)\n"
            << "degenerate:       " << quality.degenerate << " (exact orientation == 0)\n"
            << "near-degenerate:  " << quality.near_degenerate << " (positive, scaled Jacobian < "
            << number(kNearDegenerateJacobian) << ")\n\n";
  std::cout << "                            min         p1         p5        p50       mean        p95        p99        max\n";
  print_stats_row("scaled Jacobian", quality.scaled_jacobian);
  print_stats_row("min dihedral (deg)", quality.min_dihedral_deg);
  print_stats_row("max dihedral (deg)", quality.max_dihedral_deg);
  print_stats_row("radius ratio", quality.radius_ratio);
  std::cout << "\nhistograms:\n";
  print_histogram("scaled Jacobian", quality.scaled_jacobian);
  print_histogram("min dihedral", quality.min_dihedral_deg);
  print_histogram("max dihedral", quality.max_dihedral_deg);
  print_histogram("radius ratio", quality.radius_ratio);
  if (with_surface) {
    std::cout << "\nsurface:          " << surface_path << " (bbox diagonal " << number(distance.target_diagonal)
              << ", sample spacing " << number(std::sqrt(distance.area_per_sample)) << ")\n";
    print_one_sided("mesh -> surface:  ", distance.mesh_to_target, distance);
    print_one_sided("surface -> mesh:  ", distance.target_to_mesh, distance);
    std::cout << "Hausdorff:        " << number(distance.hausdorff) << " (" << number(distance.percent(distance.hausdorff))
              << "% of diag)\n"
              << "volume ratio:     " << number(volume.ratio) << " (mesh " << number(volume.mesh_volume) << ", surface "
              << number(volume.surface_volume) << ")\n";
  }
  std::cout << "time:             read " << number(read_seconds) << " s, quality " << number(quality_seconds) << " s";
  if (with_surface) std::cout << ", distance " << number(timing["distance"].get<double>()) << " s";
  std::cout << "\n";
  return kExitOk;
}

}  // namespace advol
