#include "strategies/registry.h"

#include "core/io/json_options.h"
#include "strategies/refinement/longest_edge_refinement.h"
#include "strategies/refinement/split_collapse_refinement.h"
#include "strategies/refinement/no_refinement.h"
#include "strategies/refinement/thesis_red_refinement.h"
#include "strategies/sizing/thickness_sizing.h"
#include "strategies/smoothing/laplacian_smoother.h"
#include "strategies/smoothing/quality_smoother.h"
#include "strategies/start/icosphere_start.h"
#include "strategies/start/single_tet_start.h"
#include "strategies/target/embree_target.h"
#include "strategies/target/openvdb_distance_field.h"

namespace advol {
namespace {

// Reads "name" from a spec and checks it is known in `family`.
std::string spec_name(const std::string& family, const nlohmann::json& spec, JsonOptions& in) {
  const std::string name = in.string("name", "");
  if (name.empty()) throw InputError(family + ".name: missing (one of: " + strategy_names(family) + ")");
  if (!is_known_strategy(family, name))
    throw InputError(family + ".name: unknown " + family + " '" + name + "' (known: " + strategy_names(family) + ")");
  return name;
}

nlohmann::json with_name(const std::string& name, nlohmann::json options) {
  options["name"] = name;
  return options;
}

OpenVdbFieldOptions read_field_options(JsonOptions& in) {
  OpenVdbFieldOptions o;
  o.voxel_size_rel = in.number("voxel_size", o.voxel_size_rel, 1e-4, 0.1);
  o.exterior_band_voxels = in.number("exterior_band", o.exterior_band_voxels, 1.0, 100.0);
  o.refine_deepest = in.boolean("refine_deepest", o.refine_deepest);
  o.validate();
  return o;
}

nlohmann::json field_options_json(const OpenVdbFieldOptions& o) {
  return {{"voxel_size", o.voxel_size_rel}, {"exterior_band", o.exterior_band_voxels},
          {"refine_deepest", o.refine_deepest}};
}

}  // namespace

const std::vector<StrategyInfo>& known_strategies() {
  static const std::vector<StrategyInfo> list = {
      {"distance_field", "openvdb_level_set",
       "OpenVDB signed distance grid, interior filled; voxel_size relative to the bbox diagonal"},
      {"target_queries", "embree", "Embree BVH; exact double-precision closest points and confirmed raycasts"},
      {"start_shape", "icosphere", "ball of tets around a subdivided icosahedron (level, scale)"},
      {"start_shape", "single_tet", "one regular tet (scale)"},
      {"smoother", "laplacian", "the thesis's: boundary to boundary-neighbour mean + reprojection, interior to neighbour mean"},
      {"smoother", "quality", "barrier-energy descent on mean ratio; boundary moves tangentially (front fairing)"},
      {"refinement", "thesis_red", "the thesis's: red refinement around edges > l, repaired with 2-2/4-4 flips"},
      {"refinement", "longest_edge", "longest-edge bisection of every tet with an edge > l"},
      {"refinement", "split_collapse", "edges > 4/3 l bisected, edges < 4/5 l collapsed, quality flips"},
      {"refinement", "none", "no refinement"},
      {"sizing", "uniform", "the target edge length l everywhere"},
      {"sizing", "thickness", "l shrunk where T is thin: inward-ray thickness / cells_across, graded"},
  };
  return list;
}

bool is_known_strategy(const std::string& family, const std::string& name) {
  for (const auto& s : known_strategies())
    if (s.family == family && s.name == name) return true;
  return false;
}

std::string strategy_names(const std::string& family) {
  std::string out;
  for (const auto& s : known_strategies())
    if (s.family == family) out += (out.empty() ? "" : ", ") + s.name;
  return out;
}

Made<StartShape> make_start_shape(const nlohmann::json& spec) {
  JsonOptions in(spec, "start_shape");
  const std::string name = spec_name("start_shape", spec, in);
  Made<StartShape> made;
  if (name == "icosphere") {
    const auto o = IcosphereOptions::read(in);
    made = {std::make_unique<IcosphereStart>(o), with_name(name, o.to_json())};
  } else {
    const auto o = SingleTetOptions::read(in);
    made = {std::make_unique<SingleTetStart>(o), with_name(name, o.to_json())};
  }
  in.finish();
  return made;
}

Made<Smoother> make_smoother(const nlohmann::json& spec) {
  JsonOptions in(spec, "smoother");
  const std::string name = spec_name("smoother", spec, in);
  Made<Smoother> made;
  if (name == "quality") {
    const auto o = QualitySmootherOptions::read(in);
    made = {std::make_unique<QualitySmoother>(o), with_name(name, o.to_json())};
  } else {
    const auto o = LaplacianOptions::read(in);
    made = {std::make_unique<LaplacianSmoother>(o), with_name(name, o.to_json())};
  }
  in.finish();
  return made;
}

Made<RefinementPolicy> make_refinement(const nlohmann::json& spec) {
  JsonOptions in(spec, "refinement");
  const std::string name = spec_name("refinement", spec, in);
  Made<RefinementPolicy> made;
  if (name == "thesis_red") {
    const auto o = ThesisRedOptions::read(in);
    made = {std::make_unique<ThesisRedRefinement>(o), with_name(name, o.to_json())};
  } else if (name == "longest_edge") {
    const auto o = LongestEdgeRefinementOptions::read(in);
    made = {std::make_unique<LongestEdgeRefinement>(o), with_name(name, o.to_json())};
  } else if (name == "split_collapse") {
    const auto o = SplitCollapseOptions::read(in);
    made = {std::make_unique<SplitCollapseRefinement>(o), with_name(name, o.to_json())};
  } else {
    made = {std::make_unique<NoRefinement>(), with_name(name, nlohmann::json::object())};
  }
  in.finish();
  return made;
}

Made<DistanceField> make_distance_field(const nlohmann::json& spec, const TriMesh& target) {
  JsonOptions in(spec, "distance_field");
  const std::string name = spec_name("distance_field", spec, in);
  const auto o = read_field_options(in);
  in.finish();
  return {std::make_unique<OpenVdbDistanceField>(target, o), with_name(name, field_options_json(o))};
}

namespace {

// One strict read of a sizing spec: its name, the thickness options when it names "thickness", and
// the spec with every option filled in.
struct SizingSpec {
  std::string name;
  ThicknessSizingOptions thickness;
  nlohmann::json resolved;
};

SizingSpec read_sizing_spec(const nlohmann::json& spec) {
  JsonOptions in(spec, "sizing");
  SizingSpec out;
  out.name = spec_name("sizing", spec, in);
  nlohmann::json options = nlohmann::json::object();
  if (out.name == "thickness") {
    out.thickness = ThicknessSizingOptions::read(in);
    options = out.thickness.to_json();
  }
  in.finish();
  out.resolved = with_name(out.name, options);
  return out;
}

}  // namespace

nlohmann::json resolved_sizing_spec(const nlohmann::json& spec) { return read_sizing_spec(spec).resolved; }

Made<SizingField> make_sizing(const nlohmann::json& spec, const TriMesh& target, const TargetThickness& thickness, double l) {
  const SizingSpec s = read_sizing_spec(spec);
  if (s.name != "thickness") return {nullptr, s.resolved};
  return {std::make_unique<ThicknessSizing>(target, thickness, l, s.thickness), s.resolved};
}

Made<SizingField> make_coarse_sizing(const nlohmann::json& spec, const TriMesh& target, const TargetThickness& thickness,
                                     double l, double k, bool scaled) {
  const SizingSpec s = read_sizing_spec(spec);
  if (s.name != "thickness") return {nullptr, s.resolved};
  return {std::make_unique<ThicknessSizing>(target, thickness, k * l, scaled ? s.thickness.scaled(k) : s.thickness.coarsened(k)),
          s.resolved};
}

ExactTargetQueries make_target_queries(const nlohmann::json& spec, const TriMesh& target) {
  JsonOptions in(spec, "target_queries");
  const std::string name = spec_name("target_queries", spec, in);
  in.finish();
  auto embree = std::make_shared<EmbreeTarget>(target);
  return {embree, embree, with_name(name, nlohmann::json::object())};
}

void validate_strategy_spec(const std::string& family, const nlohmann::json& spec) {
  if (family == "sizing") { resolved_sizing_spec(spec); return; }
  if (family == "start_shape") { make_start_shape(spec); return; }
  if (family == "smoother") { make_smoother(spec); return; }
  if (family == "refinement") { make_refinement(spec); return; }
  JsonOptions in(spec, family);
  spec_name(family, spec, in);
  if (family == "distance_field") read_field_options(in);
  in.finish();
}

}  // namespace advol
