#pragma once
// The thesis's published Tables 4.1-4.3 (experiments/data/thesis_tables.json), by model name.
#include <map>
#include <optional>
#include <string>

namespace advol {

struct PublishedRow {
  std::optional<double> iterations, seconds;
  std::optional<double> sj_mean, sj_min, sj_max;
  // Fractions of the bounding-box diagonal, as printed in Table 4.3.
  std::optional<double> distance_mean, distance_min, distance_max;
};

struct PublishedTables {
  std::string source;
  std::map<std::string, PublishedRow> models;
  const PublishedRow* find(const std::string& model_name) const;
};

// InputError naming the file if it is missing or malformed.
PublishedTables load_published_tables(const std::string& path);
std::string default_published_tables_path();

}  // namespace advol
