#pragma once
// The names advol knows, per strategy family. Configs name strategies; a name not listed here is an
// error before a run starts.
#include <string>
#include <vector>

namespace advol {

struct StrategyInfo {
  std::string family;  // distance_field, ray_caster, closest_point, start_shape, smoother, refinement
  std::string name;
  std::string description;
};

const std::vector<StrategyInfo>& known_strategies();
bool is_known_strategy(const std::string& family, const std::string& name);
// "a, b, c": the names of one family, for error messages.
std::string strategy_names(const std::string& family);

}  // namespace advol
