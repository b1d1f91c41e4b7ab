#include "experiments/tables/thesis_tables.h"

#include <cmath>
#include <limits>
#include <map>

#include "experiments/sweep/run_record.h"
#include "experiments/sweep/sweep_spec.h"
#include "experiments/tables/min_distance.h"

namespace advol {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double number(const nlohmann::json& j, std::initializer_list<const char*> path) { return json_number(j, path); }

std::string published(const std::optional<double>& v, double scale, int significant) {
  return v ? format_general(*v * scale, significant) : kMissing;
}

}  // namespace

std::vector<TextTable> thesis_tables(const SweepResults& results, const PublishedTables& published_tables,
                                     const ThesisTableOptions& options) {
  std::map<std::string, int> cells_per_model;
  for (const auto& c : results.cells) ++cells_per_model[c.model_name];

  TextTable t41{"Table 4.1: iterations and time",
                {"model", "status", "iterations", "iterations (thesis)", "time (s)", "time (s, thesis)"}, {}, {}};
  TextTable t42{"Table 4.2: scaled Jacobian",
                {"model", "mean SJ", "mean SJ (thesis)", "min SJ", "min SJ (thesis)", "max SJ", "max SJ (thesis)"}, {}, {}};
  TextTable t43{"Table 4.3: distance between M and T, in % of the bounding-box diagonal of T",
                {"model", "mean dist. %", "mean dist. % (thesis)", "min dist. %", "min dist. % (thesis)", "max dist. %",
                 "max dist. % (thesis)", "Hausdorff %"}, {}, {}};
  for (const auto& cell : results.cells) {
    std::string label = cell.model_name;
    if (cells_per_model[cell.model_name] > 1) label += " [" + cell.label + "]";
    const PublishedRow* pub = published_tables.find(cell.model_name);
    const PublishedRow none;
    const PublishedRow& p = pub ? *pub : none;
    const nlohmann::json& s = cell.done() ? cell.summary : nlohmann::json();

    const double iterations = number(s, {"iterations"});
    t41.rows.push_back({label, status_text(cell), std::isfinite(iterations) ? format_fixed(iterations, 0) : kMissing,
                        published(p.iterations, 1, 6), format_fixed(number(s, {"seconds"}), 2),
                        p.seconds ? format_fixed(*p.seconds, 2) : kMissing});
    t42.rows.push_back({label, format_fixed(number(s, {"scaled_jacobian", "mean"}), 2),
                        p.sj_mean ? format_fixed(*p.sj_mean, 2) : kMissing,
                        format_general(number(s, {"scaled_jacobian", "min"}), 2), published(p.sj_min, 1, 2),
                        format_fixed(number(s, {"scaled_jacobian", "max"}), 2),
                        p.sj_max ? format_fixed(*p.sj_max, 2) : kMissing});
    double min_percent = kNaN;
    if (options.compute_min_distance && cell.done()) {
      const double diagonal = number(s, {"target", "diagonal"});
      const double d = min_boundary_vertex_distance(cell_file(cell.dir, cell_files::kMesh), cell.model_path);
      if (std::isfinite(d) && diagonal > 0) min_percent = 100.0 * d / diagonal;
    }
    // The thesis prints fractions of the diagonal; x100 puts them in the same unit as ours.
    t43.rows.push_back({label, format_general(number(s, {"distance_percent_of_diagonal", "mesh_to_target_mean"}), 2),
                        published(p.distance_mean, 100, 2), format_general(min_percent, 2), published(p.distance_min, 100, 2),
                        format_general(number(s, {"distance_percent_of_diagonal", "mesh_to_target_max"}), 2),
                        published(p.distance_max, 100, 2),
                        format_general(number(s, {"distance_percent_of_diagonal", "hausdorff"}), 2)});
  }
  t41.text_columns = 2;
  t41.notes = {"Status: converged, or stopped by the named limit (a valid mesh was still written), failed, timeout, "
               "interrupted (no result yet) or not run. Published values: " + published_tables.source,
               "The thesis timed a different machine and implementation (Intel i9-7920X, CinoLib); times compare "
               "orders of magnitude only."};
  t42.notes = {"Scaled Jacobian (Verdict's definition) over all tets of the final mesh."};
  t43.notes = {"mean / max: distance from the boundary of M to T, densely sampled (summary.json "
               "distance_percent_of_diagonal.mesh_to_target_*). min: the smallest exact distance from a boundary "
               "vertex of M to T, read from mesh.mesh. Hausdorff: symmetric. The thesis's Table 4.3 values are "
               "fractions of the diagonal, shown here x100 as percentages."};
  return {t41, t42, t43};
}

}  // namespace advol
