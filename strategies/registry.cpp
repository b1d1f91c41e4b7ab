#include "strategies/registry.h"

namespace advol {

const std::vector<StrategyInfo>& known_strategies() {
  static const std::vector<StrategyInfo> list = {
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

}  // namespace advol
