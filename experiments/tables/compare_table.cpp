#include "experiments/tables/compare_table.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "experiments/sweep/sweep_spec.h"

namespace advol {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
double mean(const std::vector<double>& v) {
  return v.empty() ? kNaN : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}
double min_of(const std::vector<double>& v) { return v.empty() ? kNaN : *std::min_element(v.begin(), v.end()); }
double max_of(const std::vector<double>& v) { return v.empty() ? kNaN : *std::max_element(v.begin(), v.end()); }

struct Group {
  std::string label;
  int cells = 0, converged = 0;
  std::vector<double> min_sj, mean_sj, min_dihedral, hausdorff, seconds;
};

}  // namespace

TextTable compare_table(const SweepResults& results) {
  std::vector<Group> groups;
  std::vector<std::string> keys;
  for (const auto& cell : results.cells) {
    const std::string key = cell.overrides.dump();
    auto it = std::find(keys.begin(), keys.end(), key);
    if (it == keys.end()) {
      keys.push_back(key);
      Group g;
      g.label = cell.label;
      groups.push_back(g);
      it = keys.end() - 1;
    }
    Group& g = groups[static_cast<size_t>(it - keys.begin())];
    ++g.cells;
    if (!cell.done()) continue;
    if (cell.status == "converged") ++g.converged;
    const auto& s = cell.summary;
    g.min_sj.push_back(json_number(s, {"scaled_jacobian", "min"}));
    g.mean_sj.push_back(json_number(s, {"scaled_jacobian", "mean"}));
    g.min_dihedral.push_back(json_number(s, {"min_dihedral_deg"}));
    g.hausdorff.push_back(json_number(s, {"distance_percent_of_diagonal", "hausdorff"}));
    g.seconds.push_back(json_number(s, {"seconds"}));
  }
  TextTable t{"Strategy comparison",
              {"strategies", "cells", "with result", "converged", "success %", "min SJ (min)", "min SJ (median)",
               "mean SJ", "min dihedral (deg)", "Hausdorff max %", "Hausdorff mean %", "median time (s)"},
              {},
              {"One row per combination of overridden values. success % = converged / cells. Quality and distance "
               "columns are over the cells with a result (converged or stopped by a limit); distances in % of the "
               "bounding-box diagonal of T."}};
  if (!results.varying_keys.empty() && !results.common_overrides.empty())
    t.notes.push_back("Same in every cell: " + overrides_label(results.common_overrides) + ".");
  for (const auto& g : groups)
    t.rows.push_back({g.label, std::to_string(g.cells), std::to_string(g.min_sj.size()), std::to_string(g.converged),
                      format_fixed(100.0 * g.converged / std::max(1, g.cells), 0), format_general(min_of(g.min_sj), 2),
                      format_general(median(g.min_sj), 2), format_fixed(mean(g.mean_sj), 3),
                      format_general(min_of(g.min_dihedral), 3), format_general(max_of(g.hausdorff), 3),
                      format_general(mean(g.hausdorff), 3), format_fixed(median(g.seconds), 2)});
  return t;
}

}  // namespace advol
