#pragma once
// The names advol knows, per strategy family, and the factories that build a strategy from its JSON
// spec {"name": ..., options...}. Options are read strictly (unknown keys, wrong types and
// out-of-range values are InputErrors), so a config with a typo fails before a run starts. Each
// factory also returns the resolved spec (every option with its value) for the run folder.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/interfaces/mesh_strategies.h"
#include "core/interfaces/target_queries.h"
#include "core/mesh/tri_mesh.h"

namespace advol {

class TargetThickness;  // strategies/sizing/thickness_sizing.h

struct StrategyInfo {
  std::string family;  // distance_field, target_queries, start_shape, smoother, refinement, sizing
  std::string name;
  std::string description;
};

const std::vector<StrategyInfo>& known_strategies();
bool is_known_strategy(const std::string& family, const std::string& name);
// "a, b, c": the names of one family, for error messages.
std::string strategy_names(const std::string& family);

template <class T>
struct Made {
  std::unique_ptr<T> strategy;
  nlohmann::json resolved;
};

// Checks a spec without building anything heavy (for validating configs before a run).
void validate_strategy_spec(const std::string& family, const nlohmann::json& spec);

Made<StartShape> make_start_shape(const nlohmann::json& spec);
Made<Smoother> make_smoother(const nlohmann::json& spec);
Made<RefinementPolicy> make_refinement(const nlohmann::json& spec);
Made<DistanceField> make_distance_field(const nlohmann::json& spec, const TriMesh& target);
// The sizing spec with every option filled in (for the resolved config).
nlohmann::json resolved_sizing_spec(const nlohmann::json& spec);
// "uniform" gives no strategy (the global l everywhere); `l` is the absolute target edge length.
Made<SizingField> make_sizing(const nlohmann::json& spec, const TriMesh& target, const TargetThickness& thickness, double l);
// The sizing of a coarse-to-fine loop (advance.coarse_factor k > 1), relative to k l. `scaled`:
// k times the spec's lengths everywhere (ThicknessSizingOptions::scaled), so that halving every edge
// gives the lengths at l; else the spec's absolute lengths wherever they are below k l, so thin parts
// get the lengths they get at l and only the thick ones coarsen (ThicknessSizingOptions::coarsened).
// Null for uniform sizing.
Made<SizingField> make_coarse_sizing(const nlohmann::json& spec, const TriMesh& target, const TargetThickness& thickness,
                                     double l, double k, bool scaled);

// Exact closest points and raycasts on T (one object serves both).
struct ExactTargetQueries {
  std::shared_ptr<const ClosestPointQuery> closest;
  std::shared_ptr<const RayCaster> rays;
  nlohmann::json resolved;
};
ExactTargetQueries make_target_queries(const nlohmann::json& spec, const TriMesh& target);

}  // namespace advol
