#pragma once
// Sizing "thickness": the target edge length shrinks where T is thin, so the front can enter legs,
// ears and fins narrower than a few l instead of closing over their mouths. T's local thickness at
// each of its vertices is the median length of a few rays cast inward (a shape-diameter estimate);
// the local length is thickness / cells_across, at least min_scale * l and at most l, splatted onto a
// grid over T's box around each vertex and then graded (it grows by at most `gradation` per unit of
// distance) so sizes change gently. Looked up trilinearly.
//
// With max_chord_deviation > 0 the length also shrinks where T curves too tightly for chords of
// length l: a chord of length L strays from T by about h (L / l)^2, where h is how far T leaves its
// tangent plane within l/2 of the vertex (on a sphere of radius R both are the sagitta l^2 / 8R), so
// the local length there is l sqrt(max_chord_deviation * l / h), within [min_scale * l, l]. At a
// crease h is large and the length drops to min_scale * l along it.
#include <nlohmann/json.hpp>
#include <vector>

#include "core/interfaces/mesh_strategies.h"
#include "core/interfaces/target_queries.h"
#include "core/io/json_options.h"
#include "core/mesh/tri_mesh.h"

namespace advol {

struct ThicknessSizingOptions {
  double cells_across = 2.0;  // edges across the thickness of a thin part
  double min_scale = 0.25;    // floor of the local length, as a fraction of l
  double gradation = 0.3;     // the local length grows by at most this much per unit of distance
  double max_chord_deviation = 0;  // fraction of l a boundary chord may stray from T (0: curvature ignored)
  static ThicknessSizingOptions read(JsonOptions& in);
  // The options that give the same absolute lengths below k l when the field is built for k l (a
  // coarse-to-fine loop, advance.coarse_factor k): the floor min_scale l becomes (min_scale / k) k l,
  // and the curvature term's length l sqrt(c l / h) stays put with c / k^3 at k l.
  ThicknessSizingOptions coarsened(double k) const {
    ThicknessSizingOptions o = *this;
    o.min_scale /= k;
    o.max_chord_deviation /= k * k * k;
    return o;
  }
  // The options that give k times the lengths at l everywhere when the field is built for k l: the
  // same relative scale (thickness / (cells_across l) with cells_across / k at k l), graded as
  // steeply in absolute terms (gradation k: the lengths are k times larger), the curvature term's
  // l sqrt(c l / h) times k with c k (h, measured within k l / 2, grows as its square).
  ThicknessSizingOptions scaled(double k) const {
    ThicknessSizingOptions o = *this;
    o.cells_across /= k;
    o.gradation *= k;
    o.max_chord_deviation *= k;
    return o;
  }
  nlohmann::json to_json() const {
    return {{"cells_across", cells_across}, {"min_scale", min_scale}, {"gradation", gradation},
            {"max_chord_deviation", max_chord_deviation}};
  }
};

// T's thickness at each of its vertices: the median distance along rays cast inward from the vertex
// (its normal and a cone of 30 degrees around it) to where they leave T; +inf where no ray hits.
std::vector<double> vertex_thickness(const TriMesh& target, const RayCaster& rays);
// vertex_thickness, cast on first use and kept: the sizings one run builds (at l, at each coarse
// loop's length, for the coarse gates) share one set of rays, the bulk of building one.
class TargetThickness {
 public:
  TargetThickness(const TriMesh& target, const RayCaster& rays) : target_(target), rays_(rays) {}
  const std::vector<double>& at_vertices() const {
    if (!cast_) {
      values_ = vertex_thickness(target_, rays_);
      cast_ = true;
    }
    return values_;
  }

 private:
  const TriMesh& target_;
  const RayCaster& rays_;
  mutable bool cast_ = false;
  mutable std::vector<double> values_;
};
// How far T leaves the tangent plane of each of its vertices within `radius` of it: the largest
// |(q - p) . n| over the points q of T that near (its vertices, and where its edges leave the ball).
std::vector<double> vertex_flatness_deviation(const TriMesh& target, double radius);

class ThicknessSizing : public SizingField {
 public:
  // `l` is the global target edge length (absolute).
  ThicknessSizing(const TriMesh& target, const TargetThickness& thickness, double l, ThicknessSizingOptions options);
  double scale_at(const Vec3& p) const override;
  // Fraction of grid nodes with a scale below 1 (how much of the box the field refines).
  double refined_fraction() const;

 private:
  float& node(int i, int j, int k) { return scale_[(static_cast<size_t>(k) * dims_[1] + j) * dims_[0] + i]; }
  float node(int i, int j, int k) const { return scale_[(static_cast<size_t>(k) * dims_[1] + j) * dims_[0] + i]; }
  void grade(double per_cell);
  void splat_curvature(const TriMesh& target, double l, const ThicknessSizingOptions& o);

  Vec3 origin_;
  double cell_ = 1;
  int dims_[3] = {1, 1, 1};
  std::vector<float> scale_;  // float: the grid is the run's largest fixed allocation
};

}  // namespace advol
