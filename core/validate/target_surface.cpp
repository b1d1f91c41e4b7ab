#include "core/validate/target_surface.h"

#include <cmath>
#include <cstdio>

#include "core/geometry/exact_rescale.h"
#include "core/io/input_error.h"
#include "core/io/surface_reader.h"
#include "core/validate/orient_outward.h"

namespace advol {
namespace {

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : sep) + p;
  return out;
}

// Bounding box of the vertices that faces use: a stray unreferenced vertex must not set the scale.
Box3 referenced_box(const TriMesh& mesh) {
  std::vector<char> used(mesh.vertices.size(), 0);
  for (const Tri& f : mesh.faces)
    for (int v : f)
      if (v >= 0 && v < static_cast<int>(used.size())) used[v] = 1;
  Box3 box;
  for (size_t v = 0; v < used.size(); ++v)
    if (used[v] && mesh.vertices[v].allFinite()) box.extend(mesh.vertices[v]);
  return box;
}

}  // namespace

double TargetSurface::to_file_units(double length) const { return std::ldexp(length, -scale_exponent); }

TargetSurface prepare_target_surface(const std::string& path, TriMesh surface) {
  TargetSurface t;
  // Rescale before checking: at 1e200 or 1e-200 the check's own products (areas, volumes) would
  // overflow or underflow and call good faces degenerate.
  const Box3 box = referenced_box(surface);
  const double file_diagonal = box.empty() ? 0.0 : (box.hi - box.lo).stableNorm();
  if (!std::isfinite(file_diagonal))
    throw file_error(path, "coordinates too large: the bounding box diagonal overflows a double");
  t.original = surface;
  if (file_diagonal > 0 && (file_diagonal < kMinUnscaledDiagonal || file_diagonal > kMaxUnscaledDiagonal)) {
    const int exponent = unit_scale_exponent(file_diagonal);
    if (!scale_exactly(surface.vertices, exponent))
      throw file_error(path, "coordinates span too many orders of magnitude to rescale the surface exactly");
    t.scale_exponent = exponent;
  }

  t.report = check_surface(surface);
  reverse_if_inside_out(surface, t.report);
  if (!t.report.valid) throw file_error(path, "not a valid input surface: " + join(t.report.reasons, "; "));
  t.warnings = t.report.warnings;  // includes kReversedWarning after a reversal
  if (t.scale_exponent != 0) {
    char text[160];
    std::snprintf(text, sizeof text, "the surface is %.3g across; meshed at 2^%d times its size and scaled back (exact)",
                  file_diagonal, t.scale_exponent);
    t.warnings.push_back(text);
  }
  t.diagonal = t.report.bbox_diagonal;
  // The report speaks in the file's units (2^k scales lengths by 2^k and volumes by 2^3k, exactly).
  t.report.bbox_diagonal = std::ldexp(t.report.bbox_diagonal, -t.scale_exponent);
  t.report.edge_length_min = std::ldexp(t.report.edge_length_min, -t.scale_exponent);
  t.report.edge_length_mean = std::ldexp(t.report.edge_length_mean, -t.scale_exponent);
  t.report.edge_length_max = std::ldexp(t.report.edge_length_max, -t.scale_exponent);
  t.report.signed_volume = std::ldexp(t.report.signed_volume, -3 * t.scale_exponent);
  t.original.faces = surface.faces;  // reversed with `surface` if it was inside-out
  t.surface = std::move(surface);
  return t;
}

TargetSurface read_target_surface(const std::string& path) { return prepare_target_surface(path, read_surface(path)); }

}  // namespace advol
