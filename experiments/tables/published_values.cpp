#include "experiments/tables/published_values.h"

#include "core/io/input_error.h"
#include "experiments/config/mesh_config.h"
#include "experiments/tables/repo_files.h"

namespace advol {
namespace {

std::optional<double> number_at(const nlohmann::json& object, const char* key) {
  if (!object.is_object() || !object.contains(key)) return std::nullopt;
  if (!object[key].is_number()) throw InputError(std::string(key) + ": expected a number");
  return object[key].get<double>();
}

}  // namespace

const PublishedRow* PublishedTables::find(const std::string& model_name) const {
  const auto it = models.find(model_name);
  return it == models.end() ? nullptr : &it->second;
}

PublishedTables load_published_tables(const std::string& path) {
  const nlohmann::json j = load_json_file(path);
  if (!j.is_object() || !j.contains("models") || !j["models"].is_object())
    throw file_error(path, "expected {\"source\": ..., \"models\": {name: {...}}}");
  PublishedTables out;
  out.source = j.value("source", "");
  for (auto it = j["models"].begin(); it != j["models"].end(); ++it) {
    const auto& m = it.value();
    PublishedRow row;
    try {
      row.iterations = number_at(m, "iterations");
      row.seconds = number_at(m, "seconds");
      const nlohmann::json sj = m.value("scaled_jacobian", nlohmann::json::object());
      row.sj_mean = number_at(sj, "mean");
      row.sj_min = number_at(sj, "min");
      row.sj_max = number_at(sj, "max");
      const nlohmann::json d = m.value("distance", nlohmann::json::object());
      row.distance_mean = number_at(d, "mean");
      row.distance_min = number_at(d, "min");
      row.distance_max = number_at(d, "max");
    } catch (const InputError& e) {
      throw file_error(path, "models." + it.key() + "." + e.what());
    }
    out.models[it.key()] = row;
  }
  return out;
}

std::string default_published_tables_path() { return repo_file("experiments/data/thesis_tables.json"); }

}  // namespace advol
