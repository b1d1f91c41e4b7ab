#include "experiments/sweep/sweep_spec.h"

#include <fnmatch.h>
#include <glob.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>

#include "core/io/input_error.h"
#include "experiments/config/mesh_config.h"
#include "experiments/sweep/cell_id.h"

namespace advol {
namespace fs = std::filesystem;
namespace {

bool has_glob_characters(const std::string& s) { return s.find_first_of("*?[") != std::string::npos; }

std::string absolute_in(const std::string& folder, const std::string& path) {
  const fs::path p(path);
  return (p.is_absolute() ? p : fs::path(folder) / p).lexically_normal().string();
}

std::string file_name(const std::string& path) { return fs::path(path).filename().string(); }

bool excluded(const std::string& path, const std::vector<std::string>& patterns) {
  for (const auto& pattern : patterns)
    if (::fnmatch(pattern.c_str(), file_name(path).c_str(), 0) == 0) return true;
  return false;
}

// One model entry -> the paths as written (globs expanded, sorted) that exist and are not excluded.
std::vector<std::string> expand_model(const std::string& entry, const std::string& folder,
                                      const std::vector<std::string>& exclude, const std::string& source) {
  std::vector<std::string> out;
  if (!has_glob_characters(entry)) {
    const std::string abs = absolute_in(folder, entry);
    if (!fs::is_regular_file(abs)) throw file_error(source, "models: " + entry + ": no such file (looked for " + abs + ")");
    if (!excluded(entry, exclude)) out.push_back(entry);
    return out;
  }
  // glob() keeps the literal prefix it was given, so stripping "folder/" recovers the path as written.
  const bool relative = !fs::path(entry).is_absolute();
  const std::string prefix = relative ? (fs::path(folder) / "").string() : "";
  const std::string pattern = prefix + entry;
  glob_t matches{};
  const int rc = ::glob(pattern.c_str(), 0, nullptr, &matches);
  if (rc == 0) {
    for (size_t i = 0; i < matches.gl_pathc; ++i) {
      const std::string match = matches.gl_pathv[i];
      if (!fs::is_regular_file(match)) continue;
      const std::string as_written = relative ? match.substr(prefix.size()) : match;
      if (!excluded(as_written, exclude)) out.push_back(as_written);
    }
  }
  ::globfree(&matches);
  if (rc != 0 && rc != GLOB_NOMATCH) throw file_error(source, "models: " + entry + ": cannot expand the glob");
  if (out.empty()) throw file_error(source, "models: " + entry + ": matches no file (looked in " + pattern + ")");
  return out;
}

std::vector<std::string> string_list(const nlohmann::json& value, const std::string& key, const std::string& source) {
  if (!value.is_array()) throw file_error(source, key + ": expected a list of strings");
  std::vector<std::string> out;
  for (const auto& item : value) {
    if (!item.is_string()) throw file_error(source, key + ": expected a list of strings, found " + item.dump());
    out.push_back(item.get<std::string>());
  }
  return out;
}

nlohmann::json base_config(const nlohmann::json& spec, const std::string& folder, const std::string& source) {
  if (!spec.contains("base")) return nlohmann::json::object();
  const auto& base = spec["base"];
  if (base.is_object()) return base;
  if (base.is_string()) {
    const nlohmann::json loaded = load_json_file(absolute_in(folder, base.get<std::string>()));
    if (!loaded.is_object()) throw file_error(source, "base: " + base.get<std::string>() + " is not a JSON object");
    return loaded;
  }
  throw file_error(source, "base: expected a config object or the path of a config file");
}

}  // namespace

std::string overrides_label(const nlohmann::json& overrides) {
  if (!overrides.is_object() || overrides.empty()) return "(base)";
  std::string out;
  for (auto it = overrides.begin(); it != overrides.end(); ++it) {
    const std::string value = it.value().is_string() ? it.value().get<std::string>() : it.value().dump();
    out += (out.empty() ? "" : ", ") + it.key() + "=" + value;
  }
  return out;
}

std::string model_stem(const std::string& path) {
  std::string stem = fs::path(path).stem().string();
  for (char& c : stem)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) c = '_';
  return stem.empty() ? "model" : stem;
}

nlohmann::json Sweep::to_json() const {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& c : cells)
    list.push_back({{"id", c.id}, {"model", c.model}, {"model_path", c.model_path}, {"folder", "cells/" + c.folder_name},
                    {"overrides", c.overrides}});
  return {{"sweep_file", file}, {"base", base}, {"timeout_seconds", timeout_seconds}, {"cells", list}};
}

Sweep expand_sweep(const nlohmann::json& spec, const std::string& folder, const std::string& source) {
  if (!spec.is_object()) throw file_error(source, "a sweep must be a JSON object");
  static const std::set<std::string> known = {"$schema", "comment", "base", "models", "exclude", "vary", "timeout_seconds"};
  for (auto it = spec.begin(); it != spec.end(); ++it)
    if (!known.count(it.key()))
      throw file_error(source, "unknown key '" + it.key() + "' (known: base, models, exclude, vary, timeout_seconds, comment)");

  Sweep sweep;
  sweep.base = base_config(spec, folder, source);
  if (spec.contains("timeout_seconds")) {
    const auto& t = spec["timeout_seconds"];
    if (!t.is_number() || t.get<double>() < 0) throw file_error(source, "timeout_seconds: expected a number >= 0");
    sweep.timeout_seconds = t.get<double>();
  }
  if (!spec.contains("models")) throw file_error(source, "models: missing (a list of surface files or globs)");
  const auto model_entries = string_list(spec["models"], "models", source);
  const auto exclude = spec.contains("exclude") ? string_list(spec["exclude"], "exclude", source) : std::vector<std::string>{};
  std::vector<std::string> models;
  std::set<std::string> seen_models;
  for (const auto& entry : model_entries)
    for (const auto& m : expand_model(entry, folder, exclude, source))
      if (seen_models.insert(m).second) models.push_back(m);
  if (models.empty()) throw file_error(source, "models: every model is excluded");

  // The vary axes, in sorted key order (nlohmann keeps object keys sorted).
  std::vector<std::pair<std::string, std::vector<nlohmann::json>>> axes;
  if (spec.contains("vary")) {
    const auto& vary = spec["vary"];
    if (!vary.is_object()) throw file_error(source, "vary: expected an object {\"key.path\": [values...]}");
    for (auto it = vary.begin(); it != vary.end(); ++it) {
      if (!it.value().is_array() || it.value().empty())
        throw file_error(source, "vary." + it.key() + ": expected a non-empty list of values");
      std::vector<nlohmann::json> values;
      for (const auto& v : it.value())
        if (std::find(values.begin(), values.end(), v) == values.end()) values.push_back(v);
      axes.push_back({it.key(), values});
    }
  }
  // Every combination of the axes (one empty combination without "vary").
  std::vector<nlohmann::json> combinations = {nlohmann::json::object()};
  for (const auto& [key, values] : axes) {
    std::vector<nlohmann::json> next;
    for (const auto& partial : combinations)
      for (const auto& v : values) {
        nlohmann::json c = partial;
        c[key] = v;
        next.push_back(c);
      }
    combinations = std::move(next);
  }

  std::set<std::string> ids;
  for (const auto& model : models) {
    for (const auto& overrides : combinations) {
      nlohmann::json config = sweep.base;
      MeshConfig parsed;
      try {
        for (auto it = overrides.begin(); it != overrides.end(); ++it) apply_override(config, it.key() + "=" + it.value().dump());
        parsed = parse_mesh_config(config);
      } catch (const InputError& e) {
        throw file_error(source, "cell (" + model + ", " + overrides_label(overrides) + "): " + e.what());
      }
      SweepCell cell;
      cell.model = model;
      cell.model_path = absolute_in(folder, model);
      cell.overrides = overrides;
      cell.config = parsed.resolved();
      cell.id = cell_id(model, cell.config);
      cell.folder_name = model_stem(model) + "-" + cell.id;
      if (ids.insert(cell.id).second) sweep.cells.push_back(std::move(cell));  // equal cells run once
    }
  }
  return sweep;
}

Sweep load_sweep(const std::string& path) {
  if (!fs::is_regular_file(path)) throw file_error(path, "cannot open the sweep file");
  const nlohmann::json spec = load_json_file(path);
  const std::string abs = fs::absolute(path).lexically_normal().string();
  Sweep sweep = expand_sweep(spec, fs::path(abs).parent_path().string(), path);
  sweep.file = abs;
  return sweep;
}

}  // namespace advol
